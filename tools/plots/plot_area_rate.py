#!/usr/bin/env python3
"""Area against rate for the certified configurations (docs/exploration.md, "Area against rate"):
for each n, every configuration whose proven bound meets the target (CSV of
build/tb/tests/explore/certified_front), total gate equivalents (datapath and set-up unit) against
normals per second at the depth model's clock, one front per form (the configurations no other is both faster
and cheaper than; every certified one faint behind); each form's best normals per second per GE
a star. Prints that best point per form and n, and its ratio to the patent's.

Usage: plot_area_rate.py FRONT_CSV OUT_PNG"""
import csv
import sys

import matplotlib.pyplot as plt

import style


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1])))
    if not rows:
        sys.exit("plot_area_rate: no certified configurations in " + sys.argv[1])
    style.use()
    pixel_counts = sorted({int(r["pixels"]) for r in rows})
    forms = list(dict.fromkeys(r["form"] for r in rows))
    fig, axes = plt.subplots(1, len(pixel_counts), figsize=(6 * len(pixel_counts), 5), squeeze=False)
    print("| n | form | W | C | total GE | levels | normals/s | normals/s per kGE | against the patent |")
    print("|---|---|---|---|---|---|---|---|---|")
    for ax, n in zip(axes[0], pixel_counts):
        best_patent = None
        summary = []
        for form in forms:
            mine = [r for r in rows if r["form"] == form and int(r["pixels"]) == n]
            if not mine:
                continue
            colour = style.form_colour(form)
            rate = [float(r["normals_per_s"]) / 1e6 for r in mine]
            cost = [float(r["total_cost_ge"]) / 1e3 for r in mine]
            ax.scatter(rate, cost, s=2, color=colour, alpha=0.06, linewidths=0)
            front = sorted((float(r["normals_per_s"]) / 1e6, float(r["total_cost_ge"]) / 1e3) for r in mine if r["on_front"] == "1")
            # The front: for these forms fewer bits are both cheaper and faster, so it is mostly one point.
            ax.plot([p[0] for p in front], [p[1] for p in front], "-o", color=colour, markersize=4, label=form)
            best = max(mine, key=lambda r: float(r["normals_per_s"]) / float(r["total_cost_ge"]))
            ax.plot(float(best["normals_per_s"]) / 1e6, float(best["total_cost_ge"]) / 1e3, "*", color=colour, markersize=14,
                    markeredgecolor="black", markeredgewidth=0.5)
            per_kge = float(best["normals_per_s"]) / float(best["total_cost_ge"]) * 1e3
            if form == "patent":
                best_patent = per_kge
            summary.append((form, best, per_kge))
        for form, best, per_kge in summary:
            ratio = f"{per_kge / best_patent:.2f}x" if best_patent else "-"
            print(f"| {n} | {form} | {best['width']} | {best['cos_width']} | {float(best['total_cost_ge']):.0f} | "
                  f"{float(best['depth_levels']):.1f} | {float(best['normals_per_s']):.3g} | {per_kge:.0f} | {ratio} |")
        ax.set_title(f"n = {n}: certified for 0.5 shade LSB over spans 3..n, psi 0..179.9 deg")
        ax.set_xlabel("normals per second (millions), depth model at 30 ps a level + 100 ps")
        ax.set_ylabel("total gate equivalents (thousands): datapath + set-up unit")
        ax.set_yscale("log")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
