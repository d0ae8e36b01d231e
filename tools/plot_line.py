#!/usr/bin/env python3
"""Plot one line from a normgen per-pixel CSV (docs/csv-format.md): the three components of the
fixed-point normals against the ideal slerp, and the angular error along the line."""
import argparse
import os
import sys

import matplotlib.pyplot as plt
import pandas as pd

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "plots"))
import style  # noqa: E402

# Columns that hold text, not numbers (docs/csv-format.md); every other column is numeric.
TEXT_COLUMNS = {"overflow_blocks"}


def read_line_csv(path):
    """The `# key=value` header and the per-pixel rows."""
    with open(path, newline="") as f:
        header = dict(line[1:].strip().split("=", 1) for line in f if line.startswith("#") and "=" in line)
    try:
        rows = pd.read_csv(path, comment="#", dtype={c: "string" for c in TEXT_COLUMNS})
    except pd.errors.EmptyDataError:
        rows = pd.DataFrame()
    if rows.empty:
        raise ValueError(f"{path}: no rows")
    return header, rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("csv", help="per-pixel CSV written by normgen run/ref --csv")
    parser.add_argument("output", help="image to write (.png or .svg)")
    args = parser.parse_args(argv)
    style.use()
    try:
        header, rows = read_line_csv(args.csv)
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_line: error: {e}", file=sys.stderr)
        return 2
    t = rows["t"]
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for axis, colour in style.COMPONENT_COLOURS.items():
        top.plot(t, rows[f"ideal_{axis}"], color=colour, linewidth=1, label=f"ideal {axis}")
        top.plot(t, rows[axis], "o", color=colour, markersize=3, label=f"{axis} (pins)")
    top.set_ylabel("component")
    # Above the axes: inside, some placement always covers a component's curve.
    top.legend(ncol=6, fontsize="small", loc="lower center", bbox_to_anchor=(0.5, 1.0), frameon=False,
               handletextpad=0.3, columnspacing=1.0)
    bottom.semilogy(t[2:], rows["angle_err_deg"][2:].clip(lower=1e-12), ".-")
    bottom.set_xlabel("pixel t")
    bottom.set_ylabel("angle error vs slerp (deg)")
    if "err_shade8_lsb" in rows:  # the unit widths certifies in, on the right
        shade = bottom.twinx()
        shade.semilogy(t[2:], rows["err_shade8_lsb"][2:].clip(lower=1e-12), "s", color="0.45", markersize=2.5)
        shade.set_ylabel("error, 8-bit shade LSB (grey)")
    fig.suptitle(
        f"normgen {header.get('model', '?')}: {header.get('variant', '?')}, W={header.get('width')}, "
        f"C={header.get('cos_width')}, {header.get('rounding')}, carry-in {header.get('carry_in')}, "
        f"n={header.get('pixels')}"
    )
    fig.tight_layout()
    fig.savefig(args.output)
    print(f"plot_line: wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
