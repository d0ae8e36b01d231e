#!/usr/bin/env python3
"""The look-ahead forms' pipelined datapath (docs/exploration.md, "Look-ahead forms"): the Verilog of
model/rtl/lookahead_verilog.cpp (through tb/tests/rtl/lookahead_vectors), checked code for code under
Icarus against explore::LookaheadForm on whole lines (--check), and synthesised by Yosys with
tools/synth.py's flow (ABC onto 2-input gates and 2:1 multiplexers; `ltp -noff` gate levels, area in
gate equivalents) next to the model's depth_levels and cost_ge, which are read from `normgen sweep`
so that neither is copied here. One CSV row per configuration; --max-depth-error fails the run when
a synthesised depth is further than that fraction from the model's."""
import argparse
import csv
import io
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import synth  # noqa: E402  (the Yosys flow and the gate-equivalent prices)


def parse_config(text):
    """W,C,K[,rounding[,carry_in]]."""
    parts = text.split(",")
    if len(parts) < 3 or len(parts) > 5:
        raise argparse.ArgumentTypeError(f"--config {text}: W,C,K[,truncate|nearest[,0|1]]")
    w, c, k = (int(x) for x in parts[:3])
    rounding = parts[3] if len(parts) > 3 else "nearest"
    carry_in = int(parts[4]) if len(parts) > 4 else 1
    return w, c, k, rounding, carry_in


def args_of(config):
    w, c, k, rounding, carry_in = config
    return [str(w), str(c), str(k), rounding, str(carry_in)]


def tag_of(config):
    w, c, k, rounding, carry_in = config
    return f"w{w}_c{c}_k{k}_{rounding}_cin{carry_in}"


def verilog(args, config, path):
    text = subprocess.run([args.vectors, "verilog"] + args_of(config), check=True, capture_output=True, text=True).stdout
    with open(path, "w") as fh:
        fh.write(text)


def check(args, config):
    """Icarus on whole lines: the loads through `load`, then the recurrence; every code compared."""
    w, c, k, _, _ = config
    base = os.path.join(args.work, tag_of(config))
    verilog(args, config, base + ".v")
    with open(base + "_vectors.txt", "w") as fh:
        subprocess.run([args.vectors, "vectors"] + args_of(config) + [str(args.pixels), str(args.lines), str(args.seed)],
                       check=True, stdout=fh)
    n = args.pixels
    tb = f"""module check;
    reg clk = 0, load = 0;
    reg [{c - 1}:0] cos_in;
    reg signed [{w - 1}:0] load_x, load_y, load_z;
    wire signed [{w - 1}:0] n_x, n_y, n_z;
    reg [{w - 1}:0] ex [0:{n - 1}], ey [0:{n - 1}], ez [0:{n - 1}];
    integer fd, line, t, loads, bad, codes;
    reg [8*4:1] word;
    lookahead_datapath dut (.clk(clk), .load(load), .cos_in(cos_in), .load_x(load_x), .load_y(load_y), .load_z(load_z),
                            .n_x(n_x), .n_y(n_y), .n_z(n_z));
    initial begin
        fd = $fopen("{base}_vectors.txt", "r");
        bad = 0;
        codes = 0;
        for (line = 0; line < {args.lines}; line = line + 1) begin
            if ($fscanf(fd, "%s %d %h", word, loads, cos_in) != 3) $fatal(1, "line %0d header", line);
            for (t = 0; t < {n}; t = t + 1)
                if ($fscanf(fd, "%h %h %h", ex[t], ey[t], ez[t]) != 3) $fatal(1, "line %0d pixel %0d", line, t);
            for (t = 0; t < {n}; t = t + 1) begin
                load = t < loads;
                load_x = ex[t]; load_y = ey[t]; load_z = ez[t];
                #1 clk = 1; #1 clk = 0;
                codes = codes + 3;
                if ({{n_x, n_y, n_z}} !== {{ex[t], ey[t], ez[t]}}) begin
                    if (bad < 5) $display("line %0d pixel %0d: got %h %h %h, expected %h %h %h", line, t, n_x, n_y, n_z,
                                          ex[t], ey[t], ez[t]);
                    bad = bad + 1;
                end
            end
        end
        $display("checked %0d lines, %0d codes, %0d pixels differ", {args.lines}, codes, bad);
        $finish;
    end
endmodule
"""
    with open(base + "_check.v", "w") as fh:
        fh.write(tb)
    subprocess.run(["iverilog", "-g2005", "-o", base + ".vvp", base + ".v", base + "_check.v"], check=True)
    result = subprocess.run(["vvp", "-n", base + ".vvp"], check=True, capture_output=True, text=True).stdout
    summary = result.strip().splitlines()[-1]
    print(f"{tag_of(config)}: {summary}", file=sys.stderr)
    if not summary.endswith(" 0 pixels differ"):
        sys.exit(f"lookahead_rtl: the Verilog of {tag_of(config)} differs from explore::LookaheadForm:\n{result}")


def model(args, config):
    """depth_levels, cost_ge and register_bits of `normgen sweep` for the configuration."""
    w, c, k, rounding, carry_in = config
    out = subprocess.run([args.normgen, "sweep", "--forms", f"lookahead:{k}", "--widths", str(w), "--cos-widths", str(c),
                          "--rounding", rounding, "--carry-in", str(carry_in), "--pixels", "64", "--no-progress"],
                         check=True, capture_output=True, text=True).stdout
    row = next(csv.DictReader(io.StringIO("\n".join(line for line in out.splitlines() if not line.startswith("#")))))
    return float(row["depth_levels"]), float(row["cost_ge"]), int(row["register_bits"])


def synthesise(args, config):
    base = os.path.join(args.work, tag_of(config))
    verilog(args, config, base + ".v")
    # One slice, as tools/synth.py synthesises slice_x: the three slices and register 13 are the datapath.
    script = f"synth -flatten -top lookahead_component; abc -g {synth.GATES}; opt_clean"
    cells, depth = synth.yosys([base + ".v"], script, base + "_yosys.log")
    w, c, k, rounding, carry_in = config
    ge = 3 * sum(n * synth.cell_ge(kind) for kind, n in cells.items()) + c * synth.GE["$_DFF_P_"]
    ffs = 3 * sum(n for kind, n in cells.items() if synth.is_ff(kind)) + c
    model_depth, model_ge, model_registers = model(args, config)
    return dict(width=w, cos_width=c, k=k, rounding=rounding, carry_in=carry_in, depth=depth,
                model_depth=round(model_depth, 2), depth_error=round(model_depth / depth - 1, 4),
                ge=round(ge), model_ge=round(model_ge), ge_error=round(model_ge / ge - 1, 4),
                flip_flops=ffs, model_register_bits=model_registers)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--normgen", required=True, help="the normgen binary (the model's depth and cost)")
    p.add_argument("--vectors", required=True, help="the lookahead_vectors binary (build/tb/tests/rtl/lookahead_vectors)")
    p.add_argument("--config", type=parse_config, action="append", required=True,
                   help="W,C,K[,truncate|nearest[,0|1]] (default nearest, carry-in 1); repeat for several")
    p.add_argument("--pixels", type=int, default=300, help="pixels per checked line (default 300)")
    p.add_argument("--lines", type=int, default=20, help="lines per --check (default 20)")
    p.add_argument("--seed", type=int, default=1, help="seed of the random pairs (default 1)")
    p.add_argument("--check", action="store_true", help="first check each configuration's Verilog under Icarus")
    p.add_argument("--no-synth", action="store_true", help="check only, no Yosys")
    p.add_argument("--max-depth-error", type=float, help="fail when |model / Yosys - 1| exceeds this (e.g. 0.15)")
    p.add_argument("--work", required=True, help="directory for the Verilog, vectors and Yosys logs")
    p.add_argument("--csv", help="the CSV (default: standard output)")
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    if args.check:
        for config in args.config:
            check(args, config)
    if args.no_synth:
        return 0
    rows = []
    for config in args.config:
        rows.append(synthesise(args, config))
        print(rows[-1], file=sys.stderr)
    synth.write_rows(rows, args.csv)
    if args.max_depth_error is not None:
        worst = max(rows, key=lambda r: abs(r["depth_error"]))
        if abs(worst["depth_error"]) > args.max_depth_error:
            sys.exit(f"lookahead_rtl: the model's depth is {100 * worst['depth_error']:+.1f} % off Yosys at "
                     f"W {worst['width']} C {worst['cos_width']} K {worst['k']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
