#!/usr/bin/env python3
"""Worst error against span length m for certified configurations, the answer for lines of exactly
n pixels beside the answer for every span of 3..n (docs/error-bound.md, "Every span up to n").

Usage: plot_span_error.py OUT.png [--pixels N] [--pairs K]

Sweeps through the module normgen (normgen.sweep, docs/python.md; no CSV in between) K seeded
random line pairs and the short-span line of the domain issue, at every length to 8 and then about
1.4 apart up to N, for each configuration in CONFIGS, and draws the worst over the lines at each m.
"""
import argparse
import os
import sys
import tempfile

import matplotlib.pyplot as plt
import normgen

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import style  # noqa: E402
import sweep_csv  # noqa: E402

# (label, form, W, C, line style): certified answers of `normgen widths --pixels 1024` at 0.5 shade
# LSB, before the domain (lines of exactly 1024 pixels, correctly rounded set-up) and now (every
# span 3..1024, the set-up unit's proven error).
CONFIGS = [("restart:16 W 19 C 6 (before: lines of 1024 only)", "restart:16", 19, 6, ":"),
           ("restart:16 W 18 C 21 (now: every span, set-up unit)", "restart:16", 18, 21, "-"),
           ("patent W 31 C 30 (before)", "patent", 31, 30, ":"),
           ("patent W 30 C 32 (now)", "patent", 30, 32, "-")]
ISSUE_LINE = "0.0,0.0,1.0 0.06293439140386105,0.0,-0.9980176663659945\n"


def lengths(n):
    m, out = 3, []
    while m < n:
        out.append(m)
        m = m + 1 if m < 8 else int(m * 1.4)
    return out + [n]


def worst_by_length(form, w, c, n, pairs, lines_file):
    common = dict(forms=form, widths=[w], cos_widths=[c], rounding="nearest", carry_in=[1], pixels=lengths(n))
    worst = {}
    for source in (dict(random_pairs=pairs), dict(lines=lines_file)):
        rows = normgen.sweep(**common, **source)
        for m, err in rows.groupby("pixels")["max_err_shade8_lsb"].max().items():
            worst[int(m)] = max(worst.get(int(m), 0.0), float(err))
    return sorted(worst.items())


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", help="the PNG to write")
    parser.add_argument("--pixels", type=int, default=1024, help="the longest span n (default 1024)")
    parser.add_argument("--pairs", type=int, default=300, help="random line pairs per length (default 300)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        lines_file = os.path.join(scratch, "issue_line.txt")
        with open(lines_file, "w") as f:
            f.write(ISSUE_LINE)
        fig, ax = plt.subplots(figsize=(8, 4.8))
        for label, form, w, c, linestyle in CONFIGS:
            curve = worst_by_length(form, w, c, args.pixels, args.pairs, lines_file)
            ax.loglog([m for m, _ in curve], [sweep_csv.FLOOR + e for _, e in curve], marker="o", ms=3, label=label,
                      color=style.form_colour(form), ls=linestyle)
    ax.axhline(0.5, **style.TARGET_LINE)
    ax.set(xlabel="span length m, pixels", ylabel="worst error, 8-bit shade LSB",
           title=f"certified for n = {args.pixels}: error on every shorter span")
    ax.grid(True, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"plot_span_error.py: wrote {args.out}")


if __name__ == "__main__":
    main()
