"""Accuracy against cost as `normgen widths` ranks and certifies it: for each n, every form's
certified answers at several targets (one `widths` run with `--target-shade8 T1,T2,...`) as
(total_cost_ge, proven bound) points joined into that form's front, and the front across forms
drawn under them, each of its points labelled with its form and widths: the cheapest device
that is certified to a given error. Forms without a certified answer (no proven bound, or none
over the domain) are named in the title. A module of plot_widths.py (--pareto)."""
import sys

import matplotlib.pyplot as plt
from matplotlib import ticker
from matplotlib.lines import Line2D

import style


def pareto_front(points):
    """The (cost, error) points no other point beats on both, by cost."""
    front, best = [], float("inf")
    for point in sorted(points):
        if point[1] < best:
            front.append(point)
            best = point[1]
    return front


def widths_label(row):
    label = f"W {int(row['width'])}"
    if row["cos_width"] == row["cos_width"]:  # not NaN: the form has a C
        label += f" C {int(row['cos_width'])}"
    return label


def plot(rows, out_path):
    """rows: a widths CSV (all kinds) as pandas reads it."""
    every_form = list(dict.fromkeys(rows["form"]))
    rows = rows[(rows["kind"] == "certified") & rows["bound_shade8_lsb"].notna() & rows["total_cost_ge"].notna()]
    forms = list(dict.fromkeys(rows["form"]))
    pixel_counts = sorted(set(int(n) for n in rows["pixels"]))
    fig, axes = plt.subplots(1, len(pixel_counts), figsize=(6.2 * len(pixel_counts), 5.6), sharey=True, squeeze=False)
    for ax, n in zip(axes.flat, pixel_counts):
        mine_n = rows[rows["pixels"].astype(int) == n]
        points = [(r["total_cost_ge"], r["bound_shade8_lsb"], r["form"], widths_label(r)) for _, r in mine_n.iterrows()]
        across = pareto_front(points)
        # Steps: at a cost, the best bound any cheaper answer gives.
        ax.plot([p[0] for p in across], [p[1] for p in across], color="0.75", lw=6, drawstyle="steps-post", zorder=1)
        for form in forms:
            front = pareto_front(p for p in points if p[2] == form)
            if front:
                ax.plot([p[0] for p in front], [p[1] for p in front], marker="o", ms=4, lw=1.2, drawstyle="steps-post",
                        color=style.form_colour(form), zorder=2)
        for cost, bound, form, label in across:
            ax.annotate(f"{form} {label}", (cost, bound), xytext=(5, 3), textcoords="offset points", fontsize=7,
                        color=style.form_colour(form), zorder=3)
        ax.axhline(0.5, **style.TARGET_LINE)
        ax.set(xscale="log", yscale="log", title=f"n = {n} (every span 3..n)",
               xlabel="total_cost_ge: datapath + set-up unit, gate equivalents")
        ax.xaxis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v / 1000:g}k"))
        ax.xaxis.set_minor_formatter(ticker.NullFormatter())
        ax.grid(True, which="both")
    axes.flat[0].set_ylabel("proven bound, 8-bit shade LSB (certified)")
    handles = [Line2D([], [], color=style.form_colour(f), marker="o", ms=4, label=f) for f in forms]
    handles += [Line2D([], [], color="0.75", lw=6, label="front across forms (labelled)"),
                Line2D([], [], **style.TARGET_LINE, label="0.5 shade LSB")]
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 5), fontsize=9, frameon=False)
    without = [f for f in every_form if f not in forms]
    title = "certified error against total GE, what normgen widths ranks by: one front per form, one across forms"
    if without:
        title += "\nno certified answer: " + ", ".join(without)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    fig.savefig(out_path)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit("plot_pareto.py is a module of plot_widths.py (--pareto), not a command: see plot_widths.py --help")
