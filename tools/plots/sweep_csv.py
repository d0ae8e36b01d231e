"""Reading `normgen sweep` CSVs (columns: docs/exploration.md) into pandas DataFrames. A module of
make_figures.py, not a command.

An axis a form does not use (an empty field: cos_width of slerp, carry_in of lyon, ...) is NA.
"""
import sys

import pandas as pd

INT_COLUMNS = {"width", "cos_width", "carry_in", "pixels", "pair_seed", "first_pixel_over_threshold",
               "overflow_count", "multipliers", "adders", "register_bits", "table_bits", "pipeline_stages",
               "setup_normals", "t", "x_code", "y_code", "z_code", "overflow"}
TEXT_COLUMNS = {"form", "rounding", "na", "nb"}  # na, nb: x;y;z (csv_version 2)
# The configuration of a row, without its line (pixels, psi, pair).
CONFIG_COLUMNS = ["form", "width", "cos_width", "rounding", "carry_in"]
# Errors are drawn on log axes; an exact 0 is drawn here (below any W <= 48 quantisation error).
FLOOR = 1e-13


def read(path):
    """The rows of the CSV at `path`, its `#` header lines skipped, integer columns nullable."""
    frame = pd.read_csv(path, comment="#", dtype={c: "string" for c in TEXT_COLUMNS})
    for column in INT_COLUMNS.intersection(frame.columns):
        frame[column] = frame[column].astype("Int64")
    return frame


def worst_over_lines(frame, pixels=None, max_psi=None):
    """Per (configuration, pixels): the row of the worst line (the first of equals), overflow
    counts summed over the lines."""
    if pixels is not None:
        frame = frame[frame["pixels"] == pixels]
    if max_psi is not None:
        frame = frame[frame["psi_deg"] <= max_psi]
    groups = frame.groupby(CONFIG_COLUMNS + ["pixels"], dropna=False, sort=False)
    worst = frame.loc[groups["max_err_shade8_lsb"].idxmax()].copy()
    worst["overflow_count"] = groups["overflow_count"].sum().to_numpy()
    return worst


def label(form, carry_in=None):
    """A legend label: the patent's carry-in named as literal (0) or corrected (1)."""
    if (form == "patent" or form.startswith("restart")) and not pd.isna(carry_in):
        return form + (" literal (carry-in 0)" if carry_in == 0 else " corrected (carry-in 1)")
    return form


def floored(errors):
    """Errors as drawn on a log axis: exact zeros at FLOOR."""
    return errors.clip(lower=FLOOR)


if __name__ == "__main__":
    sys.exit("sweep_csv.py is a module of make_figures.py, not a command: see make_figures.py --help")
