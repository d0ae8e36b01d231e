"""The plot style every normgen figure shares: one colour per form (the same in every figure),
one per model of the device, one per normal component, the colour maps and the rcParams.

Figures call `use()` once and take their colours from here, never from matplotlib's cycle.
"""
import numbers
import sys
import zlib

import matplotlib

# The forms of `normgen sweep --forms` (docs/exploration.md); parameterised ones by full name.
FORM_COLOURS = {
    "patent": "#1f77b4",
    "reinsch": "#ff7f0e",
    "reinsch-scaled:12": "#8c564b",
    "restart:16": "#2ca02c",
    "restart:64": "#bcbd22",
    "lyon": "#9467bd",
    "deering:256": "#d62728",
    "deering:4096": "#e377c2",
    "linear-renorm": "#7f7f7f",
    "slerp": "#17becf",
    "lookahead:2": "#fdae6b",
    "lookahead:4": "#e7298a",
    "lookahead:8": "#000000",
}
# Forms not listed above (another parameter) take a colour fixed by their name.
SPARE_COLOURS = ["#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd", "#e6550d", "#31a354"]
# The patent's literal carry-in 0 is the same form drawn dashed.
LITERAL_LINESTYLE = "--"
# Normal components x, y, z (pins 24, 25, 26).
COMPONENT_COLOURS = {"x": "#d62728", "y": "#2ca02c", "z": "#1f77b4"}
# The models of the device (tb/bench/sim_bench cases).
MODEL_COLOURS = {"native": "#555555", "tlm": "#1f77b4", "pin": "#d62728"}
SHADE_CMAP, ERROR_CMAP, LOG_ERROR_CMAP, MISSING = "gray", "inferno", "viridis", "midnightblue"
TARGET_LINE = {"color": "k", "ls": "--", "lw": 0.8}  # the 0.5 shade-LSB target
DPI = 110


def form_colour(form: str) -> str:
    if form in FORM_COLOURS:
        return FORM_COLOURS[form]
    return SPARE_COLOURS[zlib.crc32(form.encode()) % len(SPARE_COLOURS)]


def form_line(form: str, carry_in=None) -> dict:
    """Keyword arguments of a form's line: its colour, dashed for the literal carry-in 0 (a form
    without a carry-in passes None or NA)."""
    literal = isinstance(carry_in, numbers.Integral) and carry_in == 0
    return {"color": form_colour(form), "ls": LITERAL_LINESTYLE if literal else "-"}


def model_colour(case: str) -> str:
    """sim_bench cases: native, tlm, tlm_qk, pin, pin_vcd, ... coloured by their model."""
    return MODEL_COLOURS[case.split("_")[0]]


def colour_map(name: str):
    """A copy of a matplotlib colour map whose missing (NaN) pixels show as MISSING."""
    cmap = matplotlib.colormaps[name].copy()
    cmap.set_bad(MISSING)
    return cmap


def use() -> None:
    """Files only (no display) and the shared rcParams."""
    matplotlib.use("Agg")
    matplotlib.rcParams.update({
        "savefig.dpi": DPI,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "axes.titlesize": 10,
        "legend.fontsize": 8,
        "legend.framealpha": 0.85,
    })


if __name__ == "__main__":
    sys.exit("style.py is the plot style the figure scripts import, not a command")
