"""tools/cluster_sweep.py's output rules and failures (docs/robustness.md, "Reliability, round 3"):
outputs checked before any work, written through symlinks, never replacing a device; scheduler
failures in one line; a signal removes the run's scratch directory. Run by ctest under pytest."""
import os
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import pytest

TOOL = Path(os.environ["NORMGEN_TOOLS"]) / "cluster_sweep.py"
NORMGEN = os.environ["NORMGEN_BINARY"]
GRID = ["--widths", "10,12", "--pixels", "20", "--psi-deg", "10,45"]


@pytest.fixture
def tmp(tmp_path, monkeypatch):
    """The test's own directory, also the tool's TMPDIR: whatever the tool leaves is seen here."""
    scratch = tmp_path / "tmpdir"
    scratch.mkdir()
    monkeypatch.setenv("TMPDIR", str(scratch))
    return tmp_path


def tool(*args, **kwargs):
    return subprocess.run([sys.executable, str(TOOL), "--normgen", NORMGEN, *args], capture_output=True, text=True,
                          **kwargs)


def one_error_line(done, code, text):
    lines = done.stderr.splitlines()
    assert done.returncode == code, done.stderr
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith("cluster_sweep.py: error: "), done.stderr
    assert text in lines[0], done.stderr
    assert "Traceback" not in done.stderr


def test_a_directory_as_output_is_refused_before_any_work(tmp):
    target = tmp / "dir"
    target.mkdir()
    done = tool("--workers", "1", "--csv", str(target), "--", *GRID)
    one_error_line(done, 2, f"--csv: '{target}' is a directory, not a file name")
    assert list(target.iterdir()) == [] and list(tmp.glob("dir.partial-*")) == []
    assert list((tmp / "tmpdir").iterdir()) == []  # no cluster was started


def test_a_device_is_never_replaced_also_through_a_symlink(tmp):
    link = tmp / "null.csv"
    link.symlink_to("/dev/null")
    fifo = tmp / "fifo.csv"
    os.mkfifo(fifo)
    for path in (link, fifo):
        done = tool("--workers", "1", "--csv", str(path), "--", *GRID)
        one_error_line(done, 2, "is not a regular file")
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    assert link.is_symlink() and stat.S_ISFIFO(os.lstat(fifo).st_mode)


def test_output_errors_name_the_missing_or_read_only_target(tmp):
    one_error_line(tool("--csv", str(tmp / "missing" / "x.csv"), "--", *GRID), 2, "does not exist")
    read_only = tmp / "ro.csv"
    read_only.write_text("keep\n")
    read_only.chmod(0o444)
    one_error_line(tool("--csv", str(read_only), "--", *GRID), 2, "read-only")
    assert read_only.read_text() == "keep\n"
    one_error_line(tool("--csv", "", "--", *GRID), 2, "--csv needs a file name")


def test_symlinks_are_written_through_to_their_targets(tmp):
    existing, dangling_target = tmp / "existing.csv", tmp / "made.csv"
    existing.write_text("old\n")
    (tmp / "to_existing.csv").symlink_to("existing.csv")
    (tmp / "dangling.csv").symlink_to("made.csv")
    single = subprocess.run([NORMGEN, "sweep", "--no-progress", *GRID], capture_output=True, text=True, check=True).stdout
    done = tool("--workers", "1", "--shards", "2", "--no-progress", "--csv", str(tmp / "to_existing.csv"),
                "--per-pixel-csv", str(tmp / "dangling.csv"), "--", *GRID)
    assert done.returncode == 0, done.stderr
    assert (tmp / "to_existing.csv").is_symlink() and (tmp / "dangling.csv").is_symlink()
    rows = [line for line in existing.read_text().splitlines() if not line.startswith("# command=")]
    assert rows == [line for line in single.splitlines() if not line.startswith("# command=")]
    assert dangling_target.read_text().count("\n") > 2
    assert sorted(p.name for p in tmp.iterdir()) == ["dangling.csv", "existing.csv", "made.csv", "tmpdir",
                                                     "to_existing.csv"]
    assert list((tmp / "tmpdir").iterdir()) == []  # no dask-scratch-space, no normgen-shard-*


def test_an_unreachable_scheduler_is_one_line_and_exit_3(tmp):
    done = tool("--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "2", "--csv", str(tmp / "x.csv"), "--", *GRID)
    one_error_line(done, 3, "cannot reach the Dask scheduler at 'tcp://127.0.0.1:9'")
    assert sorted(p.name for p in tmp.iterdir()) == ["tmpdir"]


def test_bad_options_of_the_tool_are_one_line(tmp):
    one_error_line(tool("--workers", "0", "--", *GRID), 2, "--workers must be at least 1")
    one_error_line(tool("--bogus", "--", *GRID), 2, "unrecognized arguments")


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_stops_the_shards_and_removes_the_scratch_directory(tmp, signum):
    pids = tmp / "pids"
    pids.mkdir()
    slow = tmp / "slow-normgen"  # a shard that never ends: its pid is recorded, then it sleeps
    slow.write_text(f"#!/bin/sh\necho $$ > {pids}/$$\nexec sleep 300\n")
    slow.chmod(0o755)
    scratch = tmp / "tmpdir"
    process = subprocess.Popen([sys.executable, str(TOOL), "--normgen", str(slow), "--workers", "1", "--shards", "2",
                                "--no-progress", "--csv", str(tmp / "out.csv"), "--", *GRID],
                               stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not list(pids.iterdir()) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert list(pids.iterdir()), "no shard started"
    assert list(scratch.glob("cluster_sweep-*/normgen-shard-*"))
    process.send_signal(signum)
    _, err = process.communicate(timeout=60)
    assert process.returncode == -signum, err
    assert "Traceback" not in err
    assert list(scratch.iterdir()) == []
    assert not (tmp / "out.csv").exists()
    time.sleep(1)  # the shard's child got SIGTERM with its worker (PR_SET_PDEATHSIG)
    for pid_file in pids.iterdir():
        pid = int(pid_file.read_text())
        alive = Path(f"/proc/{pid}").exists() and "sleep" in Path(f"/proc/{pid}/cmdline").read_text()
        assert not alive, f"shard process {pid} still running"
