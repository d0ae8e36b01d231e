"""normgen.reference_line against `normgen ref --csv`: every cell, codes bit for bit."""
import csv

import numpy as np
import pytest

import normgen
from conftest import cli

INT_COLUMNS = ("t", "x_code", "y_code", "z_code", "overflow", "in_line")

CASES = [
    # (DeviceConfig keywords, reference_line keywords)
    ({}, dict(pixels=16)),
    (dict(width=48, cos_width=48), dict(na=(0.3, -0.2, 0.9), nb=(-0.5, 0.7, 0.1), pixels=300)),
    (dict(variant="patent", width=6, cos_width=7), dict(na=(0, 0, 1), nb=(0.6, 0.8, 0), pixels=64)),
    (dict(width=10, cos_width=6, rounding="truncate", carry_in=0), dict(na=(1, 0, 0), nb=(-0.99, 0.1, 0), pixels=200)),
    (dict(counter_load="n-2", counter_width=8), dict(pixels=200)),
    ({}, dict(na=(0, 0, 1), nb=(0.6, 0.8, 0), pixels=50, setup="device", setup_guard_bits=4)),
    ({}, dict(na=(0, 0, 2), nb=(0, 0, 3), pixels=5)),  # parallel, unnormalised inputs
]


def cli_argv(device, line):
    argv = ["ref", "--quiet"]
    for key, value in {**device, **line}.items():
        if isinstance(value, tuple):
            value = ",".join(repr(float(v)) for v in value)
        argv += ["--" + key.replace("_", "-"), str(value)]
    return argv


@pytest.mark.parametrize("device, line", CASES)
def test_equal_to_ref_csv(tmp_path, device, line):
    path = tmp_path / "line.csv"
    cli(*cli_argv(device, line), "--csv", path)
    frame = normgen.reference_line(config=normgen.DeviceConfig(**device), **line)
    with open(path) as f:
        text = f.read().splitlines()
    header = {l[2:].partition("=")[0]: l[2:].partition("=")[2] for l in text if l.startswith("# ") and "=" in l}
    assert frame.attrs["header"] == header
    rows = list(csv.reader(l for l in text if not l.startswith("#")))
    assert rows[0] == list(frame.columns)
    assert len(rows) - 1 == len(frame)
    for column in INT_COLUMNS:
        assert frame[column].dtype == np.int64
    for k, cells in enumerate(rows[1:]):
        for name, cell in zip(rows[0], cells):
            value = frame[name].iat[k]
            if name in INT_COLUMNS:
                assert int(cell) == value, (k, name)
            elif name == "overflow_blocks":
                assert cell == value, (k, name)
            else:
                assert float(cell) == value, (k, name)  # 17 significant digits: the same double


def test_wrapping_line_names_its_blocks(tmp_path):
    # The patent's arithmetic at the narrowest widths on a long wide line wraps: the flags and the
    # blocks agree with the command's as well.
    config = normgen.DeviceConfig("patent", width=6, cos_width=6)
    frame = normgen.reference_line((1, 0, 0), (-0.99, 0.14, 0), 400, config)
    assert frame["overflow"].sum() > 0 and (frame["overflow_blocks"] != "").any()
    path = tmp_path / "line.csv"
    cli("ref", "--quiet", "--variant", "patent", "--width", 6, "--cos-width", 6, "--na", "1,0,0", "--nb", "-0.99,0.14,0",
        "--pixels", 400, "--csv", path)
    expected = normgen.read_line_csv(path)
    assert (expected["overflow_blocks"].to_numpy() == frame["overflow_blocks"].to_numpy()).all()
    assert (expected["x_code"].to_numpy() == frame["x_code"].to_numpy()).all()


def test_codes_at_48_bits_are_int64():
    frame = normgen.reference_line(pixels=5, config=normgen.DeviceConfig(width=48, cos_width=48))
    assert frame["x_code"].dtype == np.int64
    assert frame["z_code"].iat[0] == (1 << 46)  # z = 1.0 with 46 fraction bits
    assert frame[["x_code", "y_code", "z_code"]].to_numpy().max() < (1 << 48)
