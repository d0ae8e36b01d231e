"""Accuracy against cost, the datapath's gate equivalents (cost_ge, what `normgen widths` ranks
by with its set-up unit): each form's own Pareto front over a grey cloud of every configuration,
each front labelled at its cheapest point under the 0.5 shade LSB target. Slerp is left out: its
per-pixel sin/cos unit has no price in cost_ge, so it would sit far left at no real cost. A module
of make_figures.py."""
import sys

import matplotlib.pyplot as plt
from matplotlib.lines import Line2D

import style
import sweep_csv


def pareto_front(points):
    """The (cost, error) points no other point beats on both."""
    front, best = [], float("inf")
    for cost, err in sorted(points):
        if err < best:
            front.append((cost, err))
            best = err
    return front


def plot(rows, out_path, pixel_counts=(64, 256, 1024, 4096)):
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5), sharey=True)
    rows = rows[rows["form"] != "slerp"]  # the reference, unpriced (see above)
    forms = list(dict.fromkeys(rows["form"]))
    for ax, n in zip(axes.flat, pixel_counts):
        configs = sweep_csv.worst_over_lines(rows, pixels=n)
        configs = configs[configs["overflow_count"] == 0]
        cost = configs["cost_ge"]
        error = sweep_csv.floored(configs["max_err_shade8_lsb"])
        # Every configuration as a small grey dot: where the fronts sit in the space.
        ax.scatter(cost, error, s=3, color="0.8", rasterized=True, zorder=1)
        for form in forms:
            mine = configs["form"] == form
            front = pareto_front(zip(cost[mine], error[mine]))
            if front:
                ax.step(*zip(*front), where="post", marker="o", ms=2.5, lw=1.2, color=style.form_colour(form),
                        zorder=2)
                # Where the form first meets the target: the cost a designer would pay for it.
                met = [(c, e) for c, e in front if e <= 0.5]
                if met:
                    ax.annotate(form, met[0], xytext=(4, -10), textcoords="offset points", fontsize=7,
                                color=style.form_colour(form))
        ax.axhline(0.5, **style.TARGET_LINE)
        ax.set(xscale="log", yscale="log", title=f"n = {n}", xlabel="datapath cost, gate equivalents (cost_ge)",
               ylabel="max error, 8-bit shade LSB")
        ax.grid(True, which="both")
    handles = [Line2D([], [], color=style.form_colour(f), marker="o", ms=4, label=f"{f}: its Pareto front") for f in forms]
    handles += [Line2D([], [], color="0.8", marker="o", ls="", label="every configuration"),
                Line2D([], [], **style.TARGET_LINE, label="0.5 shade LSB")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=9, frameon=False)
    fig.suptitle("accuracy against gate cost, one front per form (measured: worst over the sweep's lines; "
                 "configurations with overflows left out)")
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.savefig(out_path)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit("plot_pareto.py is a module of make_figures.py, not a command: see make_figures.py --help")
