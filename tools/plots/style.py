"""The plot style every normgen figure shares: one colour per form (the same in every figure),
one per model of the device, one per normal component, the colour maps and the rcParams.

Figures call `use()` once and take their colours from here, never from matplotlib's cycle.
"""
import math
import numbers
import sys
import zlib

import matplotlib
import matplotlib.colors

# Every form of the table (model/explore's form registry, `normgen sweep --forms`), in its order, a
# parameterised one with its documented example: from the Python module when it is importable,
# else this copy of it (tb/tests/python/test_plot_style.py checks that the two are equal).
FALLBACK_FORMS = ("patent", "feedback", "reinsch", "reinsch-scaled:12", "restart:16", "lookahead:2", "lyon",
                  "deering:256", "linear-renorm", "slerp")
try:
    import normgen

    FORMS = tuple(normgen.FORMS)
except ImportError:  # the figures are drawn from CSVs; the built module is not needed for them
    FORMS = FALLBACK_FORMS
# The forms' colours in the table's order: a form takes the one at its place (the test checks there
# is one for every form).
FORM_PALETTE = ["#1f77b4", "#393b79", "#ff7f0e", "#8c564b", "#2ca02c", "#fdae6b", "#9467bd", "#d62728", "#7f7f7f",
                "#17becf", "#637939", "#843c39"]
FORM_COLOURS = {spec.split(":")[0]: colour for spec, colour in zip(FORMS, FORM_PALETTE)}
# The documented parameter of each parameterised form: it takes the form's colour, other parameters
# a shade of it (darker above, lighter below), so one form's variants read as one family.
FORM_EXAMPLES = {spec.split(":")[0]: int(spec.split(":")[1]) for spec in FORMS if ":" in spec}
# Forms outside the table take a colour fixed by their name.
SPARE_COLOURS = ["#8c6d31", "#7b4173", "#3182bd", "#e6550d", "#31a354", "#bcbd22", "#e377c2", "#000000"]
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
    """`patent`, `restart:16`, `restart:64`: the form's colour, its other parameters a shade of it."""
    name, _, parameter = form.partition(":")
    if name not in FORM_COLOURS:
        return SPARE_COLOURS[zlib.crc32(form.encode()) % len(SPARE_COLOURS)]
    if not parameter or name not in FORM_EXAMPLES or not parameter.isdigit():
        return FORM_COLOURS[name]
    # A quarter of the way to black (white) for every doubling (halving) of parameter + 1, at most 70 %.
    ratio = (int(parameter) + 1) / (FORM_EXAMPLES[name] + 1)
    if ratio == 1:
        return FORM_COLOURS[name]
    toward = 0.0 if ratio > 1 else 1.0
    share = min(0.7, max(0.15, 0.25 * abs(math.log2(ratio))))
    rgb = matplotlib.colors.to_rgb(FORM_COLOURS[name])
    return matplotlib.colors.to_hex([c + (toward - c) * share for c in rgb])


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
