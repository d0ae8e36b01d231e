"""Directed closure of the coverage plan (docs/coverage.md): the bins the random generators and
the other tests leave open, each run steered at them through `normgen run`. Every run writes
its database into this test's directory (and, in the regression workflow, into the suite's
NORMGEN_COVERAGE_DIR as every process does); the merged report must then have no hole in the
covergroups these runs close, and no illegal bin hit."""
import math
import os
import shutil
import subprocess
import sys

NORMGEN = os.environ["NORMGEN_BINARY"]
TOOL = os.path.join(os.environ["NORMGEN_TOOLS"], "coverage.py")
PLAN = os.environ["NORMGEN_PLAN"]

PSI_DEG = [0.0, 0.05, 0.5, 3.0, 20.0, 90.0, 150.0, 179.5]  # one per bin of line.psi
SPANS = [3, 4, 6, 40, 500, 1100]                          # one per bin of line.span
MID_LINE = ["reset-mid-line", "start-while-busy", "load-while-busy", "clock-stopped", "load-held-low"]


class Runs:
    def __init__(self, tmp):
        self.tmp, self.n = tmp, 0

    def run(self, *args, ok=(0,)):
        self.n += 1
        db = self.tmp / f"run{self.n:03d}.xml"
        r = subprocess.run([NORMGEN, "run", "--rows", "0", "--quiet", *map(str, args), "--coverage", str(db)],
                           capture_output=True, text=True)
        assert r.returncode in ok, (args, r.returncode, r.stderr[-1500:])
        assert db.is_file(), args


def psi_lines(path):
    rows = []
    for d in PSI_DEG:
        p = math.radians(d)
        rows.append(f"0,0,1 {math.sin(p):.17g},0,{math.cos(p):.17g}")
    path.write_text("\n".join(rows) + "\n")


def test_directed_runs_close_line_misuse_configuration_and_timing(tmp_path):
    dbs = tmp_path / "db"
    dbs.mkdir()
    runs = Runs(dbs)
    lines = tmp_path / "psi.txt"
    psi_lines(lines)
    for n in SPANS:
        runs.run("--lines", lines, "--pixels", n, "--width", 20, "--cos-width", 24)
    runs.run("--counter-width", 4, "--pixels", 18)  # counter 14's largest line at K = 4 (n - 3 = 15)
    strobes = 10  # --pixels 12 on the corrected device: n - 2
    for kind in MID_LINE:
        for after in (0, 5, strobes - 1):
            runs.run("--pixels", 12, "--misuse", kind, "--misuse-after", after, ok=(0, 1))
    for kind in ("start-without-load", "overlapping-writes"):
        runs.run("--pixels", 12, "--misuse", kind, ok=(0, 1))
    for w, c in ((6, 6), (10, 12), (40, 40), (48, 48)):
        runs.run("--pixels", 8, "--width", w, "--cos-width", c)
    for variant in ("corrected", "patent"):
        for rounding in ("truncate", "nearest"):
            for carry in (0, 1):
                runs.run("--pixels", 8, "--variant", variant, "--rounding", rounding, "--carry-in", carry, ok=(0, 1))
    runs.run("--pixels", 8, "--ff41-d", "qn", ok=(0, 1))
    for k in (2, 8, 20, 32):
        runs.run("--pixels", 5, "--counter-width", k)
    runs.run("--pixels", 40, "--delays", "typical", "--width", 16, "--cos-width", 16, ok=(0, 1))
    runs.run("--pixels", 40, "--delay", "gate=5ns", ok=(0, 1))
    runs.run("--pixels", 40, "--model", "tlm", "--quantum-ns", 1000)
    runs.run("--pixels", 40, "--model", "tlm", "--repeat", 3, "--reset-after", 4)
    runs.run("--pixels", 40, "--delays", "typical", "--width", 16, "--cos-width", 16, "--reset-after", 3, ok=(0, 1))
    # The generated Verilog with Verilator's line and toggle coverage, beside the run's own database.
    runs.run("--model", "rtl", "--pixels", 40, "--repeat", 3, "--width", 16, "--cos-width", 16)
    vlt = dbs / f"run{runs.n:03d}-verilator.dat"
    assert vlt.is_file() and "toggle" in vlt.read_text()
    # pyucis reads both databases of an rtl run: the functional one and Verilator's.
    pyucis = os.path.join(os.path.dirname(sys.executable), "pyucis")
    for db, fmt in ((dbs / f"run{runs.n:03d}.xml", "xml"), (vlt, "vltcov")):
        r = subprocess.run([pyucis, "report", "-if", fmt, str(db)], capture_output=True, text=True)
        assert r.returncode == 0, (db, r.stderr[-1500:])
    suite = os.environ.get("NORMGEN_COVERAGE_DIR")
    if suite:  # the regression workflow's merged report holds it too
        os.makedirs(suite, exist_ok=True)
        shutil.copy(vlt, os.path.join(suite, "coverage-closure-rtl-verilator.dat"))

    r = subprocess.run([sys.executable, TOOL, str(dbs), "--out", str(tmp_path / "report"), "--plan", PLAN,
                        "--plan-name", "regression"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    holes = [l.split()[1] for l in r.stdout.splitlines() if l.strip().startswith("hole ")]
    closed = ("line.", "misuse.kind_x_when.", "misuse.kind.", "configuration.width.", "configuration.cos_width.",
              "configuration.rounding_x_carry_in_x_variant.", "configuration.op", "configuration.counter_width.",
              "timing.delay_profile.", "timing.op10_busy_fall.", "handshake.")
    assert [h for h in holes if h.startswith(closed)] == []
    assert "0 illegal bins hit" in r.stdout.splitlines()[-1]
    code = [l for l in r.stdout.splitlines() if l.startswith("Verilog code coverage (Verilator): ")]
    assert code and "toggle" in code[0] and "line" in code[0]
    page = (tmp_path / "report" / "index.html").read_text()
    assert "<h2>Verilog code coverage (Verilator)</h2>\n<table>" in page and "<td>toggle</td>" in page
    r = subprocess.run([pyucis, "report", str(tmp_path / "report" / "merged.xml")], capture_output=True, text=True)
    assert r.returncode == 0 and "TYPE tlm :" in r.stdout, r.stderr[-1500:]
