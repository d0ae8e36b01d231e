#!/usr/bin/env python3
"""Claim 4 ("higher speed"): logic depth of the patent's datapath against Lyon's and Deering's, at
equal accuracy, from Yosys.

The patent's datapath is slice_x of `normgen verilog` (register 46/49 -> multiplier 2 -> adder 1 ->
multiplexer -> register). Lyon's and Deering's per-pixel datapaths (model/explore/lyon_form.*,
deering_form.*: the linear interpolator's accumulators, the output cut, N.N, then (3 - N.N)/2 or the
1/sqrt table, and the scaling) are written here as Verilog-2005, unpipelined (accumulator registers to
output registers, one normal per clock) and pipelined (a register after every arithmetic stage).
--check first runs the Verilog under Icarus against the C++ forms (tb/tests/rtl/prior_art_vectors)
and fails on any differing code. Depth is Yosys `ltp -noff` after ABC maps onto 2-input gates
(tools/synth.py's flow): gate levels on the longest register-to-register path. Area is the same gate
equivalents as tools/synth.py. One CSV row per datapath."""
import argparse
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import synth  # noqa: E402  (the Yosys flow and the gate-equivalent prices)


def guard_bits(pixels):
    """model/explore/linear_interpolator.cpp: G = ceil(log2(n - 1)) + 1."""
    bits = 0
    while (1 << bits) < pixels - 1:
        bits += 1
    return bits + 1


class Datapath:
    """One prior-art normaliser as Verilog: signals declared once, registered where a stage ends."""

    def __init__(self, w, g, rounding, pipelined):
        self.w, self.g, self.f = w, g, w - 2
        self.nearest = rounding == "nearest"
        self.pipelined = pipelined
        self.decls, self.body = [], []

    def half(self, bits):
        """The rounding constant added before a cut of `bits` low bits."""
        return (1 << (bits - 1)) if self.nearest and bits > 0 else 0

    def stage(self, name, width, expr, signed=True):
        """`name` = expr, through a pipeline register when pipelined."""
        sign = "signed " if signed else ""
        kind = "reg" if self.pipelined else "wire"
        self.decls.append(f"    {kind} {sign}[{width - 1}:0] {name};")
        if self.pipelined:
            self.body.append(f"    always @(posedge clk) {name} <= {expr};")
        else:
            self.body.append(f"    assign {name} = {expr};")

    def wire(self, name, width, expr, signed=True):
        self.decls.append(f"    wire {'signed ' if signed else ''}[{width - 1}:0] {name};")
        self.body.append(f"    assign {name} = {expr};")

    def cut_accumulators(self):
        """The interpolator's output: (acc + half) >> G, wrapped to W bits."""
        w, g = self.w, self.g
        for a in "xyz":
            self.wire(f"acc_{a}_r", w + g, f"acc_{a} + {w + g}'sd{self.half(g)}")
            self.stage(f"n_{a}", w, f"acc_{a}_r[{w + g - 1}:{g}]")

    def squared_length(self):
        """N.N: three squares cut to frac W-2, two adders (W+4 bits hold 3 * 2^W)."""
        w, f = self.w, self.f
        for a in "xyz":
            self.wire(f"sq_{a}_p", 2 * w, f"n_{a} * n_{a} + {2 * w}'sd{self.half(f)}")
            self.stage(f"sq_{a}", w + 4, f"{{2'd0, sq_{a}_p[{2 * w - 1}:{f}]}}")
        self.stage("s", w + 4, "sq_x + sq_y + sq_z")

    def delay(self, name, width, stages):
        """`name` delayed by `stages` pipeline registers, as `name_d`: the components the scaling needs."""
        if not self.pipelined:
            self.wire(f"{name}_d", width, name)
            return
        prev = name
        for k in range(stages):
            self.stage(f"{name}_d{k}", width, prev)
            prev = f"{name}_d{k}"
        self.wire(f"{name}_d", width, prev)

    def module(self, name, ports):
        return "\n".join([f"module {name} (", ",\n".join(ports), ");", *self.decls, *self.body, "endmodule", ""])


def lyon(w, g, rounding, pipelined):
    d = Datapath(w, g, rounding, pipelined)
    f = d.f
    d.cut_accumulators()
    d.squared_length()
    # (3 - N.N) / 2: the halving is wiring, so the factor has frac f + 1.
    d.stage("factor", w + 5, f"{w + 5}'sd{3 << f} - s")
    for a in "xyz":
        d.delay(f"n_{a}", w, 3)
        d.wire(f"scaled_{a}", 2 * w + 5, f"factor * n_{a}_d + {2 * w + 5}'sd{d.half(f + 1)}")
        d.stage(f"out_{a}", w, f"scaled_{a}[{f + 1 + w - 1}:{f + 1}]")
    return d


def deering(w, c, entries, g, rounding, table, pipelined):
    d = Datapath(w, g, rounding, pipelined)
    f = d.f
    index_bits = (entries // 2).bit_length() - 1
    sw = w + 4
    d.cut_accumulators()
    d.squared_length()
    # N.N = s 2^-f: the leading one p of s gives the octave (parity of p - f), the index (the bits
    # below p) and the exponent, so the ROM address and the output shift are constants per p.
    d.decls += [f"    reg [{index_bits}:0] address;", "    reg [5:0] leading;", f"    reg [{c - 1}:0] entry_rom;",
                "    integer k;"]
    d.body.append("    always @* begin\n        leading = 0;\n"
                  f"        for (k = 0; k < {sw}; k = k + 1) if (s[k]) leading = k[5:0];\n    end")
    address, shift = [], []
    for p in range(sw):
        q = p - f + 2
        below = p - index_bits
        if index_bits == 0:
            index = ""
        elif below >= 0:
            index = f", s[{p - 1}:{below}]"
        elif p > 0:
            index = f", s[{p - 1}:0], {-below}'d0"
        else:
            index = f", {index_bits}'d0"
        address.append(f"            {p}: address = {{1'b{q & 1}{index}}};")
        shift.append((p, c - 1 + (q - (q & 1)) // 2))
    d.body.append("    always @* begin\n        case (leading)\n" + "\n".join(address)
                  + "\n            default: address = 0;\n        endcase\n    end")
    rom = "\n".join(f"            {i}: entry_rom = {c}'d{e};" for i, e in enumerate(table))
    d.body.append("    always @* begin\n        case (address)\n" + rom
                  + "\n            default: entry_rom = 0;\n        endcase\n    end")
    d.stage("entry", c + 1, "{1'b0, entry_rom}")
    d.stage("leading_q", 6, "leading", signed=False)
    d.stage("zero", 1, "s == 0", signed=False)
    pw = w + c + 2
    for a in "xyz":
        d.delay(f"n_{a}", w, 3)
        d.stage(f"product_{a}", pw, f"n_{a}_d * entry")
        d.delay(f"n_{a}_d", w, 1)  # a zero vector passes through, beside the products
    d.delay("leading_q", 6, 1)
    d.delay("zero", 1, 1)
    for a in "xyz":
        # The product cut at C - 1 + exponent bits (a left shift where that is not positive).
        cuts = [f"            {p}: out_{a}_cut = (product_{a} + {pw}'sd{d.half(sh)}) >>> {sh};" if sh > 0 else
                f"            {p}: out_{a}_cut = product_{a} <<< {-sh};" for p, sh in shift]
        d.decls.append(f"    reg signed [{w - 1}:0] out_{a}_cut;")
        d.body.append(f"    always @* begin\n        if (zero_d) out_{a}_cut = n_{a}_d_d;\n        else case (leading_q_d)\n"
                      + "\n".join(cuts) + f"\n            default: out_{a}_cut = 0;\n        endcase\n    end")
        d.stage(f"out_{a}", w, f"out_{a}_cut")
    return d


def ports(w, g):
    return (["    input clk"] + [f"    input signed [{w + g - 1}:0] acc_{a}" for a in "xyz"]
            + [f"    output signed [{w - 1}:0] out_{a}" for a in "xyz"])


def pixel_top(name, inner, w, g):
    """Registered top: the interpolator (accumulators and steps, loaded at the line's start, then
    acc += step) into the normaliser, and the output registers that hold the normal."""
    acc = "\n".join(f"    reg signed [{w + g - 1}:0] acc_{a}, step_{a};\n"
                    f"    always @(posedge clk) acc_{a} <= load ? acc_in_{a} : acc_{a} + step_{a};\n"
                    f"    always @(posedge clk) if (load) step_{a} <= step_in_{a};" for a in "xyz")
    io = ",\n".join(["    input clk", "    input load"]
                    + [f"    input signed [{w + g - 1}:0] acc_in_{a}, step_in_{a}" for a in "xyz"]
                    + [f"    output reg signed [{w - 1}:0] q_{a}" for a in "xyz"])
    outs = "\n".join(f"    wire signed [{w - 1}:0] out_{a};\n    always @(posedge clk) q_{a} <= out_{a};" for a in "xyz")
    return (f"module {name} (\n{io}\n);\n{acc}\n{outs}\n    {inner} normaliser (.clk(clk), "
            + ", ".join(f".acc_{a}(acc_{a}), .out_{a}(out_{a})" for a in "xyz") + ");\nendmodule\n")


def form_verilog(spec, w, c, g, rounding, table, pipelined):
    if spec == "lyon":
        d = lyon(w, g, rounding, pipelined)
    else:
        d = deering(w, c, int(spec.split(":")[1]), g, rounding, table, pipelined)
    inner = spec.replace(":", "_") + ("_pipelined" if pipelined else "") + "_normaliser"
    return inner, d.module(inner, ports(w, g))


def vectors(args, spec, w, c, g, rounding, count):
    out = subprocess.run([args.vectors, spec, str(w), str(c), str(g), rounding, str(count), str(args.seed)],
                         check=True, capture_output=True, text=True).stdout.splitlines()
    table = [int(x, 16) for x in out[0].split()[1:]] if out and out[0].startswith("table") else []
    return table, [line for line in out if not line.startswith("table")]


def check(args, spec, w, c, g, rounding, pipelined, work):
    """Icarus against the C++ form, code for code; the pipelined datapath's outputs compared with their latency."""
    table, lines = vectors(args, spec, w, c, g, rounding, args.count)
    inner, text = form_verilog(spec, w, c, g, rounding, table, pipelined)
    latency = (4 if spec == "lyon" else 5) if pipelined else 0  # registers after the first, acc to out
    base = os.path.join(work, inner)
    with open(base + "_vectors.hex", "w") as fh:
        fh.write("\n".join(lines) + "\n")
    tb = f"""module check;
    reg clk = 0;
    reg signed [{w + g - 1}:0] acc_x, acc_y, acc_z;
    wire signed [{w - 1}:0] out_x, out_y, out_z;
    reg [{w + g - 1}:0] ax [0:{len(lines) - 1}], ay [0:{len(lines) - 1}], az [0:{len(lines) - 1}];
    reg [{w - 1}:0] ex [0:{len(lines) - 1}], ey [0:{len(lines) - 1}], ez [0:{len(lines) - 1}];
    integer i, fd, bad;
    {inner} dut (.clk(clk), .acc_x(acc_x), .acc_y(acc_y), .acc_z(acc_z), .out_x(out_x), .out_y(out_y), .out_z(out_z));
    initial begin
        fd = $fopen("{base}_vectors.hex", "r");
        for (i = 0; i < {len(lines)}; i = i + 1)
            if ($fscanf(fd, "%h %h %h %h %h %h", ax[i], ay[i], az[i], ex[i], ey[i], ez[i]) != 6) $fatal(1, "vector %0d", i);
        bad = 0;
        for (i = 0; i < {len(lines)} + {latency}; i = i + 1) begin
            if (i < {len(lines)}) begin acc_x = ax[i]; acc_y = ay[i]; acc_z = az[i]; end
            #1 clk = 1; #1 clk = 0;
            if (i >= {latency} && {{out_x, out_y, out_z}} !== {{ex[i - {latency}], ey[i - {latency}], ez[i - {latency}]}}) begin
                if (bad < 5) $display("vector %0d: got %h %h %h, expected %h %h %h", i - {latency}, out_x, out_y, out_z,
                                      ex[i - {latency}], ey[i - {latency}], ez[i - {latency}]);
                bad = bad + 1;
            end
        end
        $display("checked %0d vectors, %0d differ", {len(lines)}, bad);
        $finish;
    end
endmodule
"""
    with open(base + ".v", "w") as fh:
        fh.write(text)
    with open(base + "_check.v", "w") as fh:
        fh.write(tb)
    subprocess.run(["iverilog", "-g2005", "-o", base + ".vvp", base + ".v", base + "_check.v"], check=True)
    result = subprocess.run(["vvp", "-n", base + ".vvp"], check=True, capture_output=True, text=True).stdout
    print(f"{inner}: {result.strip().splitlines()[-1]}", file=sys.stderr)
    if " 0 differ" not in result:
        sys.exit(f"prior_art_rtl: {inner} differs from model/explore:\n{result}")


def synthesise(rtl_files, top, log):
    script = f"synth -flatten -top {top}; abc -g {synth.GATES}; opt_clean"
    cells, depth = synth.yosys(rtl_files, script, log)
    return depth, round(sum(n * synth.cell_ge(k) for k, n in cells.items())), sum(n for k, n in cells.items() if synth.is_ff(k))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--normgen", required=True, help="the normgen binary (for the patent's Verilog)")
    p.add_argument("--vectors", required=True, help="the prior_art_vectors binary (build/tb/tests/rtl/prior_art_vectors)")
    p.add_argument("--pixels", type=int, default=256, help="line length n, which sets the interpolator's guard bits (default 256)")
    p.add_argument("--patent", default="27,26,nearest", help="patent W,C,rounding (default 27,26,nearest: certified, n 256, psi <= 10 deg)")
    p.add_argument("--lyon", default="12,nearest", help="Lyon W,rounding (default 12,nearest: unbroken at the same target)")
    p.add_argument("--deering", default="256,19,9,truncate", help="Deering T,W,C,rounding (default 256,19,9,truncate: unbroken)")
    p.add_argument("--count", type=int, default=4000, help="vectors per --check (default 4000)")
    p.add_argument("--seed", type=int, default=1, help="vector seed (default 1)")
    p.add_argument("--check", action="store_true", help="first check each prior-art Verilog against model/explore under Icarus")
    p.add_argument("--no-synth", action="store_true", help="check only, no Yosys")
    p.add_argument("--work", required=True, help="directory for the Verilog and the Yosys logs")
    p.add_argument("--csv", help="the CSV (default: standard output)")
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    g = guard_bits(args.pixels)
    pw, pc, pr = args.patent.split(",")
    lw, lr = args.lyon.split(",")
    dt, dw, dc, dr = args.deering.split(",")
    forms = [("lyon", int(lw), 0, lr), (f"deering:{dt}", int(dw), int(dc), dr)]
    started = time.monotonic()

    def progress(what):  # each step takes seconds to a minute (Icarus, Yosys): say which runs
        print(f"prior_art_rtl: {what} ({time.monotonic() - started:.0f} s so far)", file=sys.stderr, flush=True)

    if args.check:
        for spec, w, c, rounding in forms:
            for pipelined in (False, True):
                progress(f"checking {spec}{' pipelined' if pipelined else ''} against model/explore under Icarus")
                check(args, spec, w, c, g, rounding, pipelined, args.work)
    if args.no_synth:
        return 0
    rows = []
    rtl = os.path.join(args.work, "patent")
    subprocess.run([args.normgen, "verilog", "--width", pw, "--cos-width", pc, "--rounding", pr, "--out", rtl],
                   check=True, stdout=subprocess.DEVNULL)
    files = [os.path.join(rtl, f) for f in open(os.path.join(rtl, "files.f")).read().split()]
    progress(f"synthesising the patent's slice W={pw} C={pc} under Yosys")
    depth, ge, ffs = synthesise(files, "slice_x", os.path.join(args.work, "patent_slice.log"))
    # Three slices and register 13, as tools/synth.py's datapath.
    rows.append(dict(form="patent", pipelined="no (feedback loop)", width=pw, cos_width=pc, rounding=pr, depth=depth,
                     ge=round(3 * ge + int(pc) * synth.GE["$_DFF_P_"]), flip_flops=3 * ffs + int(pc)))
    for spec, w, c, rounding in forms:
        table = vectors(args, spec, w, c, g, rounding, 0)[0]
        for pipelined in (False, True):
            inner, text = form_verilog(spec, w, c, g, rounding, table, pipelined)
            top = inner.replace("_normaliser", "_pixel")
            path = os.path.join(args.work, top + ".v")
            with open(path, "w") as fh:
                fh.write(text + pixel_top(top, inner, w, g))
            progress(f"synthesising {spec}{' pipelined' if pipelined else ''} under Yosys")
            depth, ge, ffs = synthesise([path], top, os.path.join(args.work, top + ".log"))
            rows.append(dict(form=spec, pipelined="yes" if pipelined else "no", width=w, cos_width=c or "",
                             rounding=rounding, depth=depth, ge=ge, flip_flops=ffs))
            print(rows[-1], file=sys.stderr, flush=True)
    synth.write_rows(rows, args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
