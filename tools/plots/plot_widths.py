#!/usr/bin/env python3
"""Figures of a `normgen widths` CSV (docs/error-bound.md).

BOUND.png: each form's certified configuration drawn twice against n, its proven bound (solid)
and the worst error the adversarial search found on it (dashed); the gap is how tight the bound
is. COST.png: the cost of each form's certified configuration against n: the datapath and its
set-up unit (total_cost_ge, solid) and the datapath alone (cost_ge, dotted); CSVs without
total_cost_ge give cost_ge alone. With several targets these two draw the first; --pareto PNG
draws every target's certified answers against total_cost_ge, a front per form and one across
forms (plot_pareto.py).
"""
import argparse
import os
import sys

import matplotlib.pyplot as plt
import pandas as pd

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_pareto  # noqa: E402
import style  # noqa: E402


def certified(path):
    """The certified rows with a bound, in the CSV's form order, by n."""
    rows = read(path)
    rows = rows[(rows["kind"] == "certified") & rows["bound_shade8_lsb"].notna()]
    rows = rows[rows["target_shade8_lsb"] == rows["target_shade8_lsb"].iloc[0]] if not rows.empty else rows
    return rows.sort_values("pixels", kind="stable")


def read(path):
    return pd.read_csv(path, comment="#", dtype={"form": "string", "kind": "string"})


def by_form(rows):
    for form in dict.fromkeys(rows["form"]):
        yield form, rows[rows["form"] == form]


def plot_cost(rows, path):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    total = "total_cost_ge" in rows.columns
    for form, mine in by_form(rows):
        colour = style.form_colour(form)
        if total:
            ax.plot(mine["pixels"], mine["total_cost_ge"], marker="o", color=colour, label=f"{form}: with set-up unit")
        ax.plot(mine["pixels"], mine["cost_ge"], marker="x", linestyle=":" if total else "-", color=colour,
                label=f"{form}: datapath" if total else form)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("pixels per line n")
    ax.set_ylabel("GE of the certified configuration")
    ax.set_title(f"Cheapest certified device for {rows['target_shade8_lsb'].iloc[0]} shade LSB")
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_bound(rows, path):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for form, mine in by_form(rows):
        colour = style.form_colour(form)
        ax.plot(mine["pixels"], mine["bound_shade8_lsb"], marker="o", color=colour, label=f"{form}: bound")
        ax.plot(mine["pixels"], mine["worst_found_shade8_lsb"], marker="x", linestyle="--", color=colour,
                label=f"{form}: worst found")
    ax.axhline(float(rows["target_shade8_lsb"].iloc[0]), color="grey", linewidth=0.8)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("pixels per line n")
    ax.set_ylabel("max 255 |N - ideal| (8-bit shade LSB)")
    ax.set_title("Certified configurations: proven bound and worst line found")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", help="the CSV normgen widths --csv wrote")
    parser.add_argument("bound_png", metavar="BOUND.png", help="bound and worst line found against n")
    parser.add_argument("cost_png", metavar="COST.png", nargs="?", help="cost_ge against n (optional)")
    parser.add_argument("--pareto", metavar="PNG", help="certified bound against total_cost_ge over every target (optional)")
    args = parser.parse_args(argv)
    style.use()
    rows = certified(args.csv)
    if rows.empty:
        print("plot_widths: error: no certified row with a bound in " + args.csv, file=sys.stderr)
        return 1
    if args.cost_png:
        plot_cost(rows, args.cost_png)
    plot_bound(rows, args.bound_png)
    if args.pareto:
        plot_pareto.plot(read(args.csv), args.pareto)
    return 0


if __name__ == "__main__":
    sys.exit(main())
