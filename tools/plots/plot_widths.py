#!/usr/bin/env python3
"""Bound and worst error found against n, per form, from a `normgen widths` CSV.

Usage: plot_widths.py WIDTHS.csv OUT.png

Each form's certified configuration is drawn twice: its proven bound (solid) and the worst
error the adversarial search found on it (dashed). The gap is how tight the bound is.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = [r for r in read_rows(sys.argv[1]) if r["kind"] == "certified" and r["bound_shade8_lsb"]]
    if not rows:
        sys.exit("plot_widths: no certified row with a bound in " + sys.argv[1])
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for form in dict.fromkeys(r["form"] for r in rows):
        mine = sorted((r for r in rows if r["form"] == form), key=lambda r: int(r["pixels"]))
        n = [int(r["pixels"]) for r in mine]
        line, = ax.plot(n, [float(r["bound_shade8_lsb"]) for r in mine], marker="o", label=f"{form}: bound")
        ax.plot(n, [float(r["worst_found_shade8_lsb"]) for r in mine], marker="x", linestyle="--",
                color=line.get_color(), label=f"{form}: worst found")
    target = float(rows[0]["target_shade8_lsb"])
    ax.axhline(target, color="grey", linewidth=0.8)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("pixels per line n")
    ax.set_ylabel("max 255 |N - ideal| (8-bit shade LSB)")
    ax.set_title("Certified configurations: proven bound and worst line found")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
