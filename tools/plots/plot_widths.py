#!/usr/bin/env python3
"""Figures of a `normgen widths` CSV.

Usage: plot_widths.py WIDTHS.csv BOUND.png [COST.png]

BOUND.png: each form's certified configuration drawn twice against n, its proven bound (solid)
and the worst error the adversarial search found on it (dashed); the gap is how tight the bound
is. COST.png: cost_ge of each form's certified configuration against n.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def by_form(rows):
    for form in dict.fromkeys(r["form"] for r in rows):
        yield form, sorted((r for r in rows if r["form"] == form), key=lambda r: int(r["pixels"]))


def plot_cost(rows, path):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for form, mine in by_form(rows):
        ax.plot([int(r["pixels"]) for r in mine], [float(r["cost_ge"]) for r in mine], marker="o", label=form)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("pixels per line n")
    ax.set_ylabel("cost_ge of the certified configuration (GE)")
    ax.set_title(f"Cheapest certified device for {rows[0]['target_shade8_lsb']} shade LSB")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    rows = [r for r in read_rows(sys.argv[1]) if r["kind"] == "certified" and r["bound_shade8_lsb"]]
    if not rows:
        sys.exit("plot_widths: no certified row with a bound in " + sys.argv[1])
    if len(sys.argv) == 4:
        plot_cost(rows, sys.argv[3])
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for form, mine in by_form(rows):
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
