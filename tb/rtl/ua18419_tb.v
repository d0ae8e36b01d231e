// Fig. 5 sequence on the pins of the generated ua18419_device, as tb/sim/line_driver.cpp drives
// the pin model: clock 32 at 100 ns (low first), 10 ns set-up, low pulses and hold, a reset pulse
// at power-up, then per line of +stim the loads on 16-23 by 27, 28, 29 and 30, Start on 31, and
// every strobe on 34 until 35 falls. +out gets one "S line x y z" (hex codes) per strobe and one
// "E line strobes" per line, or "T line" when 35 does not fall in time.
`timescale 1ns / 1ps
module ua18419_tb;
    parameter W = 24;
    parameter C = 24;
    parameter K = 16;

    reg  [W-1:0] n0_x = 0, n1_x = 0, n0_y = 0, n1_y = 0, n0_z = 0, n1_z = 0;
    reg  [C-1:0] cos_code = 0;
    reg  [K-1:0] count = 0;
    reg          write_n0 = 1, write_n1 = 1, write_cos = 1, load_n = 1, start_n = 1, reset_n = 1;
    reg          clock = 0;
    wire [W-1:0] out_x, out_y, out_z;
    wire         valid, busy;

    ua18419_device device (
        .pin_16_x_n0(n0_x), .pin_17_x_n1(n1_x), .pin_18_y_n0(n0_y), .pin_19_y_n1(n1_y),
        .pin_20_z_n0(n0_z), .pin_21_z_n1(n1_z), .pin_22_cos(cos_code), .pin_23_count(count),
        .pin_24_x(out_x), .pin_25_y(out_y), .pin_26_z(out_z),
        .pin_27_write_n0(write_n0), .pin_28_write_n1(write_n1), .pin_29_write_cos(write_cos),
        .pin_30_load_n(load_n), .pin_31_start_n(start_n), .pin_32_clock(clock), .pin_33_reset_n(reset_n),
        .pin_34_valid(valid), .pin_35_busy(busy));

    always #50 clock = ~clock;

    integer stim, out, fields, line = 0, strobes = 0, expected = 0, cycles = 0;
    reg [8*1024-1:0] stim_path, out_path;

    always @(posedge valid) begin
        $fwrite(out, "S %0d %h %h %h\n", line, out_x, out_y, out_z);
        strobes = strobes + 1;
    end

    initial begin
        if (!$value$plusargs("stim=%s", stim_path) || !$value$plusargs("out=%s", out_path)) begin
            $display("usage: +stim=FILE +out=FILE");
            $finish;
        end
        stim = $fopen(stim_path, "r");
        out = $fopen(out_path, "w");
        #10 reset_n = 0;
        #10 reset_n = 1;
        #10;
        fields = $fscanf(stim, "%h %h %h %h %h %h %h %h %d\n", n0_x, n0_y, n0_z, n1_x, n1_y, n1_z, cos_code, count, expected);
        while (fields == 9) begin
            #10 write_n0 = 0; #10 write_n0 = 1; #10;
            write_n1 = 0; #10 write_n1 = 1; #10;
            write_cos = 0; #10 write_cos = 1; #10;
            load_n = 0; #10 load_n = 1; #10;
            strobes = 0;
            start_n = 0; #10 start_n = 1; #10;
            cycles = 0;
            while (!busy && cycles < 4) begin #100 cycles = cycles + 1; end
            cycles = 0;
            while (busy && cycles < expected + 8) begin @(negedge clock) cycles = cycles + 1; end
            if (busy) begin
                $fwrite(out, "T %0d\n", line);
                $fclose(out);
                $finish;
            end
            $fwrite(out, "E %0d %0d\n", line, strobes);
            line = line + 1;
            #10;
            fields = $fscanf(stim, "%h %h %h %h %h %h %h %h %d\n", n0_x, n0_y, n0_z, n1_x, n1_y, n1_z, cos_code, count, expected);
        end
        $fclose(out);
        $finish;
    end
endmodule
