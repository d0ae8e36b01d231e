"""normgen.run: `normgen run` in a subprocess of the binary; its per-pixel frame and findings as
the command's, its failures as the command's exit codes."""
import pandas as pd
import pytest

import normgen
from conftest import BINARY, cli


def test_run_frame_equals_the_commands_csv(tmp_path):
    path = tmp_path / "line.csv"
    cli("run", "--quiet", "--na", "0,0,1", "--nb", "0.6,0.8,0", "--pixels", 24, "--width", 20, "--cos-width", 22,
        "--csv", path)
    result = normgen.run((0, 0, 1), (0.6, 0.8, 0), 24, normgen.DeviceConfig(width=20, cos_width=22), binary=BINARY)
    assert result.passed and result.exit_code == 0 and result.findings == []
    expected = normgen.read_line_csv(path)
    pd.testing.assert_frame_equal(result.frame, expected, check_exact=True)
    # The pin-level model's codes are the reference arithmetic's (the scoreboard's claim, seen here).
    line = normgen.reference_line((0, 0, 1), (0.6, 0.8, 0), 24, normgen.DeviceConfig(width=20, cos_width=22))
    for column in ("t", "x_code", "y_code", "z_code"):
        assert (result.frame[column].to_numpy() == line[column].to_numpy()).all()


def test_the_patent_as_written_fails_with_findings():
    result = normgen.run(pixels=8, config=normgen.DeviceConfig("patent"), binary=BINARY)
    assert result.exit_code == 1 and not result.passed
    assert any(f.startswith("Error: normgen/handshake: ") for f in result.findings)


def test_tlm_model_and_options_pass_through():
    result = normgen.run(pixels=10, model="tlm", clock_ns=50, binary=BINARY)
    assert result.passed and len(result.frame) >= 10


def test_bad_input_is_the_commands_message():
    with pytest.raises(ValueError) as raised:
        normgen.run(pixels=8, clock_ns=-1, binary=BINARY)
    assert str(raised.value).startswith("clock_ns must be")
