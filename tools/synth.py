#!/usr/bin/env python3
"""Yosys on the Verilog of `normgen verilog`: a generic gate library (Yosys' internal cells, mapped
by ABC to 2-input gates and 2:1 multiplexers) and the Xilinx 7-series flow (synth_xilinx; iCE40 has
no flip-flop for counter 14's asynchronous parallel load). Reports cells, flip-flops, LUTs,
carries, DSPs and logic depth (Yosys ltp -noff: the longest path in
cells between flip-flops and pins), and the generic netlist's area in gate equivalents next to the
cost formula of `normgen widths` (docs/rtl.md). One CSV row per configuration."""
import argparse
import csv
import os
import re
import subprocess
import sys
import time

# Cell area / NAND2 area in the Nangate 45 nm open cell library (X1 drive): INV 0.532, NAND2 and
# NOR2 0.798, AND2 and OR2 1.064, XOR2 and XNOR2 1.596, MUX2 1.862, DFF 4.522, DFFR 5.320,
# DFFRS 6.118 um^2. ANDNOT/ORNOT have no cell of their own: priced as AND2/OR2.
GE = {"$_NOT_": 0.667, "$_NAND_": 1.0, "$_NOR_": 1.0, "$_AND_": 1.333, "$_OR_": 1.333, "$_ANDNOT_": 1.333,
      "$_ORNOT_": 1.333, "$_XOR_": 2.0, "$_XNOR_": 2.0, "$_MUX_": 2.333, "$_DFF_P_": 5.667, "$_DFF_N_": 5.667}
GE_RESET_FF, GE_SET_RESET_FF = 6.667, 7.667
# Synchronous reset (and enable), as Yosys infers them in a pipeline: a DFF behind an AND2 (and a MUX2).
GE_SYNC_RESET_FF, GE_SYNC_RESET_ENABLE_FF = 7.0, 9.333
GATES = "AND,NAND,OR,NOR,XOR,XNOR,ANDNOT,ORNOT,MUX"


def formula_ge(normgen, w, c, rounding):
    """The cost formula of `normgen widths` (model/explore/gate_cost.*), read from the sweep's cost_ge
    column so that the prices are never copied here."""
    out = subprocess.run([normgen, "sweep", "--forms", "patent", "--widths", str(w), "--cos-widths", str(c),
                          "--rounding", rounding, "--no-progress"], check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(line for line in out.splitlines() if not line.startswith("#")))
    return float(rows[0]["cost_ge"])


def cell_ge(cell):
    if cell in GE:
        return GE[cell]
    if cell.startswith(("$_SDFFE", "$_SDFFCE")):
        return GE_SYNC_RESET_ENABLE_FF
    if cell.startswith("$_SDFF"):
        return GE_SYNC_RESET_FF
    if cell.startswith(("$_DFFSR", "$_ALDFF", "$_DFFSRE")):
        return GE_SET_RESET_FF
    if cell.startswith("$_DFF"):
        return GE_RESET_FF
    raise ValueError("no gate-equivalent price for " + cell)


def yosys(files, script, log):
    cmd = "read_verilog " + " ".join(files) + "; " + script + "; stat; ltp -noff"
    with open(log, "w") as f:
        subprocess.run(["yosys", "-p", cmd], check=True, stdout=f, stderr=subprocess.STDOUT)
    text = open(log).read()
    stats = text[text.rindex("Printing statistics"):]
    cells = {m.group(1): int(m.group(2)) for m in re.finditer(r"^\s+(\S+)\s+(\d+)$", stats, re.M)
             if m.group(1).startswith(("$", "LUT", "FD", "LD", "CARRY", "DSP"))}
    depth = int(re.findall(r"Longest topological path in \S+ \(length=(\d+)\)", text)[-1])
    return cells, depth


def is_ff(cell):
    return cell.startswith(("$_DFF", "$_ALDFF", "$_SDFF", "FD"))


def synthesise(args, w, c, rounding):
    tag = f"w{w}_c{c}_{rounding}"
    rtl = os.path.join(args.work, tag)
    subprocess.run([args.normgen, "verilog", "--width", str(w), "--cos-width", str(c), "--rounding", rounding,
                    "--out", rtl], check=True, stdout=subprocess.DEVNULL)
    files = [os.path.join(rtl, f) for f in open(os.path.join(rtl, "files.f")).read().split()]
    row = {"width": w, "cos_width": c, "rounding": rounding}

    generic = f"synth -flatten -top {{top}}; abc -g {GATES}; opt_clean"
    cells, depth = yosys(files, generic.format(top="ua18419_device"), os.path.join(args.work, tag + "_generic.log"))
    row.update(cells=sum(cells.values()), flip_flops=sum(n for k, n in cells.items() if is_ff(k)),
               device_ge=round(sum(n * cell_ge(k) for k, n in cells.items())), depth=depth)
    # The formula's datapath: three slices and register 13 (no counter 14, no control unit 15).
    cells, depth = yosys(files, generic.format(top="slice_x"), os.path.join(args.work, tag + "_slice.log"))
    datapath = 3 * sum(n * cell_ge(k) for k, n in cells.items()) + c * GE["$_DFF_P_"]
    formula = formula_ge(args.normgen, w, c, rounding)
    row.update(datapath_ge=round(datapath), slice_depth=depth, formula_ge=round(formula),
               formula_over_synthesis=round(formula / datapath, 3))
    if not args.no_fpga:
        cells, depth = yosys(files, "synth_xilinx -flatten -top ua18419_device", os.path.join(args.work, tag + "_xc7.log"))
        # Counter 14's asynchronous load becomes two flip-flops and a latch per bit (LDCE).
        row.update(xc7_luts=sum(n for k, n in cells.items() if k.startswith("LUT")), xc7_carry4=cells.get("CARRY4", 0),
                   xc7_flip_flops=sum(n for k, n in cells.items() if is_ff(k)), xc7_latches=cells.get("LDCE", 0),
                   xc7_dsp48=cells.get("DSP48E1", 0), xc7_depth=depth)
    return row


def write_rows(rows, path):
    """One CSV row per dict, the first row's keys as the header, to `path` or standard output."""
    out = open(path, "w", newline="") if path else sys.stdout
    writer = csv.DictWriter(out, fieldnames=list(rows[0].keys()))
    writer.writeheader()
    writer.writerows(rows)
    if path:
        out.close()


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--normgen", required=True, help="the normgen binary")
    p.add_argument("--config", action="append", required=True, help="W,C,rounding (repeatable)")
    p.add_argument("--work", required=True, help="directory for the generated Verilog and Yosys scripts")
    p.add_argument("--csv", help="the CSV (default: standard output)")
    p.add_argument("--no-fpga", action="store_true", help="generic gates only")
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    rows = []
    started = time.monotonic()
    for k, config in enumerate(args.config, 1):
        w, c, rounding = config.split(",")
        # Yosys takes tens of seconds a configuration: say which one runs, and how long so far.
        print(f"synth: {k}/{len(args.config)} W={w} C={c} {rounding} (Yosys{'' if args.no_fpga else ', then xc7'}; "
              f"{time.monotonic() - started:.0f} s so far)", file=sys.stderr, flush=True)
        rows.append(synthesise(args, int(w), int(c), rounding))
        print(rows[-1], file=sys.stderr, flush=True)
    write_rows(rows, args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
