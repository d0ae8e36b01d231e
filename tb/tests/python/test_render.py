"""normgen.render against `normgen render --csv`: every covered pixel, every cell as the CSV
writes it (six decimals), no pixel more or less."""
import csv
import os
import subprocess
import sys

import numpy as np
import pytest

import normgen
from conftest import cli

CASES = [
    dict(surface="sphere", size=96),
    dict(surface="torus", size=64, form="reinsch", width=14, cos_width=12, rounding="truncate", specular_exp=5),
    dict(surface="icosphere", size=48, width=10, cos_width=10, carry_in=0),  # a mesh: no truth
]


@pytest.mark.parametrize("keywords", CASES)
def test_render_equals_cli(tmp_path, keywords):
    path = tmp_path / "render.csv"
    argv = ["render", "--quiet", "--csv", path]
    for key, value in keywords.items():
        argv += ["--" + key.replace("_", "-"), value]
    cli(*argv)
    result = normgen.render(**keywords)
    with open(path) as f:
        lines = f.read().splitlines()
    header = {l[2:].partition("=")[0]: l[2:].partition("=")[2] for l in lines if l.startswith("# ")}
    rows = list(csv.reader(l for l in lines if not l.startswith("#")))
    columns = rows[0]
    frame = result.frame()
    assert list(frame.columns) == columns
    assert len(frame) == len(rows) - 1 == int(header["covered_pixels"]) == result.info["covered_pixels"]
    assert int(header["spans"]) == result.info["spans"]
    for k, cells in enumerate(rows[1:]):
        for name, cell in zip(columns, cells):
            value = frame[name].iat[k]
            if name in ("px", "py", "span_pixels", "span_t"):
                assert int(cell) == value, (k, name)
            elif np.isnan(value):
                assert cell == "" and name == "shade_truth", (k, name)
            else:
                assert cell == f"{value:.6f}", (k, name)
    assert float(header["max_err_shade8_lsb"]) == pytest.approx(result.info["device_vs_exact"]["max"], rel=1e-5)


def test_images_are_square_and_masked():
    result = normgen.render("bulb", 40)
    for name, image in result.images.items():
        assert image.shape == (40, 40), name
    covered = result.images["covered"]
    assert covered.any() and not covered.all()
    assert np.isnan(result.images["shade_device"][~covered]).all()
    assert not np.isnan(result.images["shade_device"][covered]).any()


TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools")


def test_render_tool_draws_from_the_module_what_it_draws_from_the_csv(tmp_path):
    sys.path[:0] = [TOOLS, os.path.join(TOOLS, "plots")]
    try:
        import render as tool
    finally:
        del sys.path[:2]
    path = tmp_path / "torus.csv"
    cli("render", "--quiet", "--surface", "torus", "--size", 48, "--width", 16, "--cos-width", 14, "--csv", path)
    csv_header, from_csv = tool.read_render_csv(path)
    header, images = tool.render_module("torus", 48, "patent", 16, 14, "nearest", 1, 20.0)
    for key in ("surface", "size", "form", "width", "cos_width", "rounding", "carry_in", "specular_exp"):
        assert header[key] == csv_header[key], key
    for name in ("shade_truth", "shade_exact", "shade_device", "shade_linear_renorm", "shade_gouraud", "err_shade8_lsb"):
        assert (np.isnan(images[name]) == np.isnan(from_csv[name])).all(), name
        assert np.nanmax(np.abs(images[name] - from_csv[name])) <= 5e-7, name  # the CSV's six decimals
    png = tmp_path / "torus.png"
    done = subprocess.run([sys.executable, os.path.join(TOOLS, "render.py"), "--surface", "torus", "--size", "48",
                           "--width", "16,24", str(png)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert png.read_bytes()[:4] == b"\x89PNG"
    refused = subprocess.run([sys.executable, os.path.join(TOOLS, "render.py"), "--surface", "cube", str(png)],
                             capture_output=True, text=True)
    assert refused.returncode == 2 and "surface must be" in refused.stderr
