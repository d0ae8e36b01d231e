"""Heatmap of the max error over (W, C) for one form, line length and angle. A module of
make_figures.py."""
import sys

import matplotlib.pyplot as plt
import numpy as np

import style
import sweep_csv


def plot(rows, out_path, form="patent", pixels=256, psi=45.0, rounding="nearest", carry_in=1):
    sel = rows[(rows["form"] == form) & (rows["pixels"] == pixels) & (rows["psi_deg"] == psi)
               & (rows["rounding"] == rounding) & (rows["carry_in"] == carry_in)]
    fig, ax = plt.subplots(figsize=(6.5, 5))
    ax.grid(False)
    if len(sel):
        grid = np.log10(sweep_csv.floored(sel.pivot_table(index="cos_width", columns="width",
                                                          values="max_err_shade8_lsb", aggfunc="max")))
        widths, cos_widths = list(grid.columns), list(grid.index)
        image = ax.imshow(grid.to_numpy(dtype=float), origin="lower", aspect="auto", cmap=style.LOG_ERROR_CMAP,
                          extent=(widths[0] - 0.5, widths[-1] + 0.5, cos_widths[0] - 0.5, cos_widths[-1] + 0.5))
        fig.colorbar(image, ax=ax, label="log10 max error, 8-bit shade LSB")
        if len(widths) > 1 and len(cos_widths) > 1:
            ax.contour(widths, cos_widths, grid.to_numpy(dtype=float), levels=[np.log10(0.5)], colors="w",
                       linewidths=1.2)
    else:
        ax.text(0.5, 0.5, "no data", ha="center", transform=ax.transAxes)
    ax.set(xlabel="W (normal registers, bits)", ylabel="C (cos phi register, bits)",
           title=f"{form} cin={carry_in} {rounding}, n={pixels}, psi={psi:g} deg (white: 0.5 LSB)")
    fig.tight_layout()
    fig.savefig(out_path)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit("plot_heatmap.py is a module of make_figures.py, not a command: see make_figures.py --help")
