"""Reading `normgen sweep` CSVs (columns: docs/exploration.md) into lists of typed dicts."""
import csv

INT_COLUMNS = {"width", "cos_width", "carry_in", "pixels", "pair_seed", "first_pixel_over_threshold",
               "overflow_count", "multipliers", "adders", "register_bits", "table_bits", "pipeline_stages",
               "setup_normals", "t", "x_code", "y_code", "z_code", "overflow"}
TEXT_COLUMNS = {"form", "rounding"}
VECTOR_COLUMNS = {"na", "nb"}  # x;y;z (csv_version 2)
# Errors are drawn on log axes; an exact 0 is drawn here (below any W <= 48 quantisation error).
FLOOR = 1e-13


def _convert(column, text):
    if text == "":
        return None  # an axis the form does not use
    if column in TEXT_COLUMNS:
        return text
    if column in VECTOR_COLUMNS:
        return tuple(float(v) for v in text.split(";"))
    if column in INT_COLUMNS:
        return int(text)
    return float(text)


def read(path):
    """Rows of the CSV at `path`, `# ` header lines skipped."""
    with open(path, newline="") as f:
        return read_lines(f)


def read_lines(lines):
    """Rows of CSV text lines, `#` header lines skipped."""
    data = [line for line in lines if not line.startswith("#")]
    return [{k: _convert(k, v) for k, v in row.items()} for row in csv.DictReader(data)]


def config_key(row):
    """The configuration of a row, without its line (pixels, psi, pair)."""
    return (row["form"], row["width"], row["cos_width"], row["rounding"], row["carry_in"])


def worst_over_lines(rows, pixels=None, max_psi=None):
    """Per (configuration, pixels): the row of the worst line, with overflow counts summed."""
    worst = {}
    for row in rows:
        if pixels is not None and row["pixels"] != pixels:
            continue
        if max_psi is not None and row["psi_deg"] > max_psi:
            continue
        key = config_key(row) + (row["pixels"],)
        best = worst.get(key)
        if best is None:
            worst[key] = dict(row)
        else:
            overflow = best["overflow_count"] + row["overflow_count"]
            if row["max_err_shade8_lsb"] > best["max_err_shade8_lsb"]:
                worst[key] = dict(row)
            worst[key]["overflow_count"] = overflow
    return list(worst.values())


def label(form, carry_in=None):
    """A legend label: the patent's carry-in named as literal (0) or corrected (1)."""
    if form in ("patent",) or form.startswith("restart"):
        if carry_in == 0:
            return form + " literal (carry-in 0)"
        if carry_in == 1:
            return form + " corrected (carry-in 1)"
    return form
