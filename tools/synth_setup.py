#!/usr/bin/env python3
"""Yosys on the generated Verilog of the external set-up unit (model/rtl/setup_unit_verilog.cpp,
docs/setup-unit.md): the generic gate flow and gate-equivalent table of tools/synth.py, per block
(setup_cordic, setup_divider, setup_multiplier) and for the whole unit (setup_unit, flattened).
Prints one CSV row per Verilog file: the GE of each, and the formula's GE when given."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from synth import GATES, cell_ge, write_rows, yosys  # noqa: E402  (same table, same flow)

TOPS = ["setup_cordic", "setup_divider", "setup_multiplier", "setup_unit"]


def synthesise(verilog, work, tag):
    row = {"config": tag}
    for top in TOPS:
        script = f"synth -flatten -top {top}; abc -g {GATES}; opt_clean"
        cells, depth = yosys([verilog], script, os.path.join(work, f"{tag}_{top}.log"))
        row[top + "_ge"] = round(sum(n * cell_ge(k) for k, n in cells.items()))
        if top == "setup_unit":
            row["depth"] = depth
    return row


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--verilog", action="append", required=True, help="TAG=FILE (repeatable)")
    p.add_argument("--work", required=True, help="directory for the Yosys logs")
    p.add_argument("--csv", help="the CSV (default: standard output)")
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    rows = []
    for item in args.verilog:
        tag, path = item.split("=", 1)
        rows.append(synthesise(path, args.work, tag))
        print(rows[-1], file=sys.stderr)
    write_rows(rows, args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
