"""normgen.sweep and normgen.widths against `normgen sweep` and `normgen widths`: the same rows,
text for text, and the same DataFrame as the CSV read."""
import pandas as pd
import pytest

import normgen
from conftest import cli

SWEEPS = [
    # (keywords, the same as options)
    (dict(widths="12..16", pixels=[64, 256], threads=2),
     ["--widths", "12..16", "--pixels", "64,256", "--threads", "2"]),
    (dict(forms="patent,reinsch,lyon,slerp,restart:16", widths=[10, 20], cos_widths=[12, 24], rounding="truncate,nearest",
          carry_in=[0, 1], pixels=100, psi_deg=[1, 90, 179.9], threads=2),
     ["--forms", "patent,reinsch,lyon,slerp,restart:16", "--widths", "10,20", "--cos-widths", "12,24", "--rounding",
      "truncate,nearest", "--carry-in", "0,1", "--pixels", "100", "--psi-deg", "1,90,179.9", "--threads", "2"]),
    (dict(variant="patent", random_pairs=5, seed=7, pixels=33, threshold_shade8=0.25, threads=1),
     ["--variant", "patent", "--random-pairs", "5", "--seed", "7", "--pixels", "33", "--threshold-shade8", "0.25",
      "--threads", "1"]),
    (dict(widths=[14, 18], pixels=64, setup="device", setup_guard_bits=3, shard="2/3"),
     ["--widths", "14,18", "--pixels", "64", "--setup", "device", "--setup-guard-bits", "3", "--shard", "2/3"]),
]


@pytest.mark.parametrize("keywords, options", SWEEPS)
def test_sweep_equals_cli(tmp_path, keywords, options):
    path = tmp_path / "sweep.csv"
    cli("sweep", *options, "--no-progress", "--csv", path)
    frame = normgen.sweep(**keywords)
    expected = normgen.read_sweep_csv(path)
    pd.testing.assert_frame_equal(frame, expected, check_exact=True)
    header = frame.attrs["header"]
    assert {k: v for k, v in header.items() if k != "command"} == \
           {k: v for k, v in expected.attrs["header"].items() if k != "command"}


def test_per_pixel_rows_equal_cli(tmp_path):
    summary_path, pixel_path = tmp_path / "sweep.csv", tmp_path / "pixels.csv"
    cli("sweep", "--forms", "patent,lyon", "--widths", "16,20", "--cos-widths", "40", "--pixels", "128", "--psi-deg", "45,120",
        "--no-progress", "--csv", summary_path, "--per-pixel-csv", pixel_path)
    summary, pixels = normgen.sweep(forms="patent,lyon", widths=[16, 20], cos_widths=[40], pixels=128, psi_deg=[45, 120],
                                    per_pixel=True)
    pd.testing.assert_frame_equal(summary, normgen.read_sweep_csv(summary_path), check_exact=True)
    pd.testing.assert_frame_equal(pixels, normgen.read_sweep_csv(pixel_path), check_exact=True)
    assert len(pixels) == 2 * 2 * 2 * 128 and pixels["x_code"].dtype == "Int64"


def test_sweep_progress_and_dtypes():
    calls = []
    frame = normgen.sweep(widths="6..48", cos_widths="6..48:6", pixels=[4096], threads=2,
                          progress=lambda *p: calls.append(p))
    assert len(frame) == 43 * 8
    assert frame["width"].dtype == "Int64" and frame["form"].dtype == "string"
    assert frame["max_err_shade8_lsb"].dtype == "float64"
    for done, total, normals, seconds in calls:
        assert 0 <= done <= total == 43 * 8 and seconds >= 0


def test_progress_exception_stops_the_sweep():
    class Stop(Exception):
        pass

    def stop(*_):
        raise Stop()

    with pytest.raises(Stop):
        normgen.sweep(widths="6..48", cos_widths="6..48", pixels=[65536], threads=2, progress=stop)


# One search thread: with several, which of the lines the search tries first breaks an unbroken
# candidate depends on the threads' timing (lines_searched, worst_found_* differ from run to run,
# the command's as much as the module's).
WIDTHS = [
    (dict(pixels=[16], forms="patent,slerp", threads=1), ["--pixels", "16", "--forms", "patent,slerp", "--threads", "1"]),
    (dict(pixels="8,12", forms="reinsch,lyon", target_shade8=[0.5, 2], target_deg=0.1, min_pixels=5, psi_min_deg=10,
          psi_max_deg=120, setup_error_lsb=1, seed=3, threads=1),
     ["--pixels", "8,12", "--forms", "reinsch,lyon", "--target-shade8", "0.5,2", "--target-deg", "0.1", "--min-pixels",
      "5", "--psi-min-deg", "10", "--psi-max-deg", "120", "--setup-error-lsb", "1", "--seed", "3", "--threads", "1"]),
]


@pytest.mark.parametrize("keywords, options", WIDTHS)
def test_widths_equals_cli(tmp_path, keywords, options):
    path = tmp_path / "widths.csv"
    cli("widths", *options, "--no-progress", "--csv", path)
    steps = []
    frame = normgen.widths(progress=lambda form, n: steps.append((form, n)), **keywords)
    expected = normgen.read_widths_csv(path)
    pd.testing.assert_frame_equal(frame, expected, check_exact=True)
    assert {k: v for k, v in frame.attrs["header"].items() if k != "command"} == \
           {k: v for k, v in expected.attrs["header"].items() if k != "command"}
    forms = keywords["forms"].split(",")
    pixels = [int(n) for n in str(keywords["pixels"]).strip("[]").split(",")]
    assert steps == [(f, n) for f in forms for n in pixels]
    assert (frame["kind"].unique().tolist() == ["certified", "unbroken"])
