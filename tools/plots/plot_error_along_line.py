"""Error along one line (t on x) for several W, from a per-pixel CSV. A module of make_figures.py."""
import sys

import matplotlib.pyplot as plt

import style
import sweep_csv

# Several widths of one form: told apart by shade of the form's colour, darkest widest.
WIDTH_SHADES = (0.35, 0.5, 0.65, 0.8, 1.0)


def plot(pixels, out_path):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    curves = pixels.groupby(["form", "width", "cos_width", "carry_in"], dropna=False, sort=True)
    for i, ((form, w, c, cin), rows) in enumerate(curves):
        rows = rows.sort_values("t")
        alpha = WIDTH_SHADES[i % len(WIDTH_SHADES)]
        ax.semilogy(rows["t"], sweep_csv.floored(rows["err_shade8_lsb"]), alpha=alpha,
                    label=f"{form} W={w} C={c} cin={cin}", **style.form_line(form, cin))
    ax.axhline(0.5, label="0.5 shade LSB", **style.TARGET_LINE)
    title = "error along one line"
    if len(pixels):
        first = pixels.iloc[0]
        title += f" (n={first['pixels']}, psi={first['psi_deg']:g} deg, {first['rounding']})"
    ax.set(xlabel="pixel t", ylabel="|N - ideal| in 8-bit shade LSB", title=title)
    ax.grid(True, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out_path)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit("plot_error_along_line.py is a module of make_figures.py, not a command: see make_figures.py --help")
