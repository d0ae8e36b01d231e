"""Literal vs corrected vs Reinsch (and restart): max error against W at one line length. A module
of make_figures.py."""
import sys

import matplotlib.pyplot as plt

import style
import sweep_csv


def plot(rows, out_path, pixels=1024, cos_width=None, rounding="nearest",
         forms=("patent", "reinsch", "restart:16")):
    sel = sweep_csv.worst_over_lines(rows, pixels=pixels)
    sel = sel[sel["form"].isin(forms) & (sel["rounding"] == rounding)]
    if cos_width is None and len(sel):
        cos_width = sel["cos_width"].max()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (form, cin), curve in sel[sel["cos_width"] == cos_width].groupby(["form", "carry_in"], dropna=False):
        curve = curve.sort_values("width")
        ax.semilogy(curve["width"], sweep_csv.floored(curve["max_err_shade8_lsb"]), marker="o", ms=3,
                    label=sweep_csv.label(form, cin), **style.form_line(form, cin))
    ax.axhline(0.5, **style.TARGET_LINE)
    ax.set(xlabel="W (bits)", ylabel="max error, 8-bit shade LSB (worst angle)",
           title=f"literal vs corrected vs Reinsch: n={pixels}, C={cos_width}, {rounding}")
    ax.grid(True, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out_path)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit("plot_forms_vs_width.py is a module of make_figures.py, not a command: see make_figures.py --help")
