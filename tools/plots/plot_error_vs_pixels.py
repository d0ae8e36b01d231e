"""Max error (worst over the lines' angles) against line length, one curve per form. A module of
make_figures.py."""
import sys

import matplotlib.pyplot as plt
import pandas as pd

import style
import sweep_csv


def plot(rows, out_path, rounding="nearest", small_psi=10.0):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    for ax, max_psi in zip(axes, (None, small_psi)):
        _panel(ax, rows, rounding, max_psi)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out_path)
    plt.close(fig)


def _panel(ax, rows, rounding, max_psi):
    worst = sweep_csv.worst_over_lines(rows, max_psi=max_psi)
    worst = worst[worst["rounding"].isna() | (worst["rounding"] == rounding)]
    for (form, cin, w, c), curve in worst.groupby(["form", "carry_in", "width", "cos_width"], dropna=False):
        curve = curve.sort_values("pixels")
        ax.loglog(curve["pixels"], sweep_csv.floored(curve["max_err_shade8_lsb"]), marker="o", ms=3,
                  label=f"{sweep_csv.label(form, cin)} W={w}" + ("" if pd.isna(c) else f" C={c}"),
                  **style.form_line(form, cin))
    ax.axhline(0.5, **style.TARGET_LINE)
    angles = "every angle" if max_psi is None else f"psi <= {max_psi:g} deg"
    ax.set(xlabel="pixels per line n", ylabel="max error, 8-bit shade LSB (worst line)",
           title=f"error against line length ({rounding}, {angles})")
    ax.grid(True, which="both")


if __name__ == "__main__":
    sys.exit("plot_error_vs_pixels.py is a module of make_figures.py, not a command: see make_figures.py --help")
