#include <normgen/rtl/verilog_blocks.hpp>

#include <map>

namespace normgen::rtl {

namespace {
const std::map<std::string, std::string> sources = {
    {"adder", R"(// Adder 1, 5, 9: A (inverted N(t-1)) + B (product) + carry-in, modulo 2^W.
module adder #(parameter W = 24) (
    input  wire [W-1:0] in_a,
    input  wire [W-1:0] in_b,
    input  wire         carry_in,
    output wire [W-1:0] out
);
    assign out = in_a + in_b + {{(W - 1){1'b0}}, carry_in};
endmodule
)"},
    {"multiplier", R"(// Multiplier 2, 6, 10: unsigned C-bit cos phi (UQ1.(C-1)) times the signed (W+1)-bit shifted
// N(t); the W product bits from bit C-1 reach the adder, after half an LSB when NEAREST.
module multiplier #(parameter W = 24, parameter C = 24, parameter NEAREST = 1) (
    input  wire [C-1:0] in_1,
    input  wire [W:0]   in_2,
    output wire [W-1:0] out
);
    localparam [C+W-1:0] HALF = NEAREST ? {{(W + 1){1'b0}}, 1'b1, {(C - 2){1'b0}}} : {(C + W){1'b0}};
    // The bits below the cut and above the W kept ones reach no block: they are the cut.
    /* verilator lint_off UNUSEDSIGNAL */
    wire signed [C+W+1:0] product = $signed({1'b0, in_1}) * $signed(in_2);
    wire        [C+W-1:0] rounded = product[C+W-1:0] + HALF;
    /* verilator lint_on UNUSEDSIGNAL */
    assign out = rounded[C+W-2:C-1];
endmodule
)"},
    {"shift_wiring",
     R"(// The x2 wiring in front of multipliers 2, 6, 10: bit i to bit i+1, bit 0 from the grounded net.
module shift_wiring #(parameter W = 24) (
    input  wire [W-1:0] in,
    input  wire         bit_0,
    output wire [W:0]   out
);
    assign out = {in, bit_0};
endmodule
)"},
    {"multiplexer", R"(// Multiplexer 44, 47 (74157 style); which input select = 0 passes is open point 5.
module multiplexer #(parameter W = 24, parameter ZERO_SELECTS_IN_1 = 1) (
    input  wire [W-1:0] in_1,
    input  wire [W-1:0] in_2,
    input  wire         select,
    output wire [W-1:0] out
);
    localparam [0:0] PASS_IN_1_ON = ZERO_SELECTS_IN_1 ? 1'b0 : 1'b1;
    assign out = select == PASS_IN_1_ON ? in_1 : in_2;
endmodule
)"},
    {"and_gate", R"(// Two-input AND gate (38, 42, 45, 48).
module and_gate (
    input  wire in_1,
    input  wire in_2,
    output wire out
);
    assign out = in_1 & in_2;
endmodule
)"},
    {"inverter", R"(// Inverter (40, 43).
module inverter (
    input  wire in,
    output wire out
);
    assign out = ~in;
endmodule
)"},
    {"data_register", R"(// Register 49, 13: the rising edge of write stores data; power-up contents 0.
module data_register #(parameter W = 24) (
    input  wire [W-1:0] data,
    input  wire         write,
    output wire [W-1:0] out
);
    reg [W-1:0] stored = {W{1'b0}};
    always @(posedge write) stored <= data;
    assign out = stored;
endmodule
)"},
    {"data_register_inverted",
     R"(// Register 46 (Fig. 3): as data_register, with the inverted output ~N(t-1) into the adder.
module data_register_inverted #(parameter W = 24) (
    input  wire [W-1:0] data,
    input  wire         write,
    output wire [W-1:0] out_n
);
    reg [W-1:0] stored = {W{1'b0}};
    always @(posedge write) stored <= data;
    assign out_n = ~stored;
endmodule
)"},
    {"down_counter",
     R"(// Counter 14 as cascaded 74193s counting down: parallel load while load_n is low (asynchronous),
// decrement on the rising edge of count_down (net 36), borrow low while the count is 0 and
// count_down is low.
module down_counter #(parameter K = 16) (
    input  wire [K-1:0] data,
    input  wire         load_n,
    input  wire         count_down,
    output wire         borrow_n
);
    localparam [K-1:0] ONE = {{(K - 1){1'b0}}, 1'b1};
    reg [K-1:0] count = {K{1'b0}};
    always @(posedge count_down or negedge load_n)
        if (!load_n) count <= data;
        else count <= count - ONE;
    assign borrow_n = ~(~|count & ~count_down);
endmodule
)"},
    {"d_flip_flop", R"(// D flip-flop 39, 41 (one half of a 7474): active-low asynchronous S and R, S = R = 0 drives
// both outputs high. RISING = 0 clocks on the falling edge (open point 6, flip-flop 39).
module d_flip_flop #(parameter RISING = 1) (
    input  wire d,
    input  wire c,
    input  wire s_n,
    input  wire r_n,
    output wire q,
    output wire q_n
);
    wire clock = RISING ? c : ~c;
    reg state = 1'b0;
    always @(posedge clock or negedge s_n or negedge r_n)
        if (!s_n) state <= 1'b1;
        else if (!r_n) state <= 1'b0;
        else state <= d;
    // S tied low from power-up (open point 3, grounded) has no falling edge: the outputs say it.
    assign q = state | ~s_n;
    assign q_n = s_n ? ~state : ~r_n;
endmodule
)"},
};
}  // namespace

const std::string& leaf_module_source(const std::string& name) { return sources.at(name); }

}  // namespace normgen::rtl
