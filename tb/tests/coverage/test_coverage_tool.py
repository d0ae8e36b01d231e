"""The coverage chain end to end: normgen run / compare --coverage and a test binary under
NORMGEN_COVERAGE_DIR write databases that pyucis reads; tools/coverage.py merges them, fails on an
illegal-bin hit, and shows a weakened line generator (no psi below 1 degree) as holes."""
import math
import os
import random
import subprocess
import sys

import pytest

NORMGEN = os.environ["NORMGEN_BINARY"]
COVERAGE_TESTS = os.environ["NORMGEN_COVERAGE_TESTS"]
TOOL = os.path.join(os.environ["NORMGEN_TOOLS"], "coverage.py")
PLAN = os.environ["NORMGEN_PLAN"]
PYUCIS = os.path.join(os.path.dirname(sys.executable), "pyucis")


def env_without_suite_dir():
    env = dict(os.environ)
    env.pop("NORMGEN_COVERAGE_DIR", None)
    return env


def normgen(*args):
    return subprocess.run([NORMGEN, *args], capture_output=True, text=True, env=env_without_suite_dir())


def report(*inputs, out, plan="regression", plan_file=PLAN, closure=False):
    return subprocess.run([sys.executable, TOOL, *map(str, inputs), "--out", str(out), "--plan", str(plan_file),
                           "--plan-name", plan, *(["--require-closure"] if closure else [])],
                          capture_output=True, text=True)


def pyucis_report(db):
    r = subprocess.run([PYUCIS, "report", str(db)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
    for group in ("line", "configuration", "handshake", "misuse", "tlm", "timing"):
        assert f"TYPE {group} :" in r.stdout, (group, r.stdout[-2000:])


def summary_holes(text):
    return {line.split()[1] for line in text.splitlines() if line.strip().startswith("hole ")}


def test_pyucis_reads_the_databases_of_run_compare_and_a_test_binary(tmp_path):
    runs = {"pin": ["run", "--pixels", "20", "--rows", "0"],
            "tlm": ["run", "--model", "tlm", "--pixels", "20", "--rows", "0"],
            "misuse": ["run", "--pixels", "30", "--misuse", "start-while-busy", "--rows", "0"],
            "compare": ["compare", "--lines", "20", "--seed", "3", "--quiet"]}
    for name, args in runs.items():
        r = normgen(*args, "--coverage", str(tmp_path / f"{name}.xml"))
        assert r.returncode == (1 if name == "misuse" else 0), r.stderr
        pyucis_report(tmp_path / f"{name}.xml")
    suite = tmp_path / "suite"
    env = dict(os.environ, NORMGEN_COVERAGE_DIR=str(suite))
    r = subprocess.run([COVERAGE_TESTS, "--gtest_filter=CoverageSampling.APinLevelRun*"], capture_output=True,
                       text=True, env=env)
    assert r.returncode == 0, r.stdout[-2000:]
    written = list(suite.glob("coverage_tests-*.xml"))
    assert len(written) == 1
    pyucis_report(written[0])
    r = report(tmp_path, out=tmp_path / "report")  # the runs and, below it, the test binary's
    assert r.returncode == 0, r.stdout + r.stderr
    assert "5 databases merged" in r.stdout
    page = (tmp_path / "report" / "index.html").read_text()
    assert r.stdout.splitlines()[-1] in page  # the result line, then every bin with its state
    assert '<tr class="hit"><td>model</td><td>tlm</td>' in page and '<th colspan="5" id="misuse">' in page
    pyucis_report(tmp_path / "report" / "merged.xml")
    # The merge adds the runs' counts: compare's TLM model and transactor, and the other runs.
    assert "tlm:" in r.stdout and "misuse:" in r.stdout


def test_an_illegal_bin_hit_fails_the_report(tmp_path):
    faulty = tmp_path / "faulty.xml"
    env = dict(env_without_suite_dir(), NORMGEN_FAULTY_COVERAGE=str(faulty))
    r = subprocess.run([COVERAGE_TESTS, "--gtest_filter=CoverageSampling.AStrobeWhileIdle*"], capture_output=True,
                       text=True, env=env)
    assert r.returncode == 0, r.stdout[-2000:]
    clean = tmp_path / "clean.xml"
    assert normgen("run", "--pixels", "8", "--rows", "0", "--coverage", str(clean)).returncode == 0
    assert report(clean, out=tmp_path / "ok").returncode == 0
    r = report(clean, faulty, out=tmp_path / "bad")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "ILLEGAL bin hit: handshake.transition_34_35.strobe_while_idle (hit 1 times)" in r.stdout
    assert ", 1 illegal bins hit" in r.stdout.splitlines()[-1]
    # A device clocked past its delays breaks the handshake too, but that run failed on its own
    # (its checkers report it, exit 1): its hit is listed, and fails nothing.
    broken = tmp_path / "broken.xml"
    r = normgen("run", "--rows", "0", "--quiet", "--delays", "typical", "--clock-ns", "10", "--coverage", str(broken))
    assert r.returncode == 1 and "coverage: illegal bin hit: handshake.transition_34_35.strobe_while_idle" in r.stderr
    r = report(clean, broken, out=tmp_path / "failed_run")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "illegal bin hit in failed runs only: handshake.transition_34_35.strobe_while_idle" in r.stdout
    assert "[run failed]" in r.stdout and ", 0 illegal bins hit" in r.stdout.splitlines()[-1]


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def lines_file(path, seed, min_psi_deg):
    """Random line pairs with psi log-uniform over 1e-4 .. 179.5 degrees, those below min_psi_deg left out."""
    rng = random.Random(seed)
    rows = []
    while len(rows) < 60:
        psi = math.radians(10 ** rng.uniform(-4, math.log10(179.5)))
        if math.degrees(psi) < min_psi_deg:
            continue
        a = unit([rng.gauss(0, 1) for _ in range(3)])
        g = [rng.gauss(0, 1) for _ in range(3)]
        o = unit([g[i] - a[i] * sum(p * q for p, q in zip(a, g)) for i in range(3)])
        b = [a[i] * math.cos(psi) + o[i] * math.sin(psi) for i in range(3)]
        rows.append(",".join(f"{c:.17g}" for c in a) + " " + ",".join(f"{c:.17g}" for c in b))
    path.write_text("\n".join(rows) + "\n")


@pytest.mark.parametrize("min_psi", [0.0, 1.0])
def test_a_generator_without_psi_below_one_degree_shows_as_holes(tmp_path, min_psi):
    f = tmp_path / "lines.txt"
    lines_file(f, 11, min_psi)
    db = tmp_path / "lines.xml"
    r = normgen("run", "--lines", str(f), "--pixels", "16", "--rows", "0", "--quiet", "--coverage", str(db))
    assert r.returncode == 0, r.stderr
    r = report(db, out=tmp_path / "report")
    assert r.returncode == 0, r.stdout + r.stderr
    holes = summary_holes(r.stdout)
    small = {"line.psi.below_0.1deg", "line.psi.0.1_to_1deg"}
    if min_psi:
        assert small <= holes
        assert "line.psi_x_span.<0.1_to_1deg,9_to_64>" in holes
    else:
        assert not small & holes
    assert "line.psi.1_to_5deg" not in holes and "line.psi.135_to_179deg" not in holes


def test_a_stale_row_of_the_holes_table_is_listed_and_fails_closure(tmp_path):
    db = tmp_path / "pin.xml"
    assert normgen("run", "--pixels", "8", "--rows", "0", "--coverage", str(db)).returncode == 0
    plan = tmp_path / "plan.md"
    rows = [("configuration.model.rtl", "a hole of this run"), ("configuration.model.pin", "hit by this run"),
            ("tlm.read.no_such_register", "a typo"), ("*", "every other hole")]
    plan.write_text("## Holes\n\n| bin | plans | reason |\n|---|---|---|\n" +
                    "".join(f"| `{b}` | regression | {r} |\n" for b, r in rows))
    r = report(db, out=tmp_path / "listed", plan_file=plan)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "hole configuration.model.rtl  -- a hole of this run" in r.stdout
    assert ("stale row of the plan's Holes table: `configuration.model.pin` (every bin it names is at goal: "
            "remove the row)") in r.stdout
    assert "stale row of the plan's Holes table: `tlm.read.no_such_register` (it names no bin)" in r.stdout
    assert "`configuration.model.rtl`" not in r.stdout and "stale row of the plan's Holes table: `*`" not in r.stdout
    assert r.stdout.splitlines()[-1].endswith(", 0 unexplained, 0 illegal bins hit, 2 stale hole rows")
    r = report(db, out=tmp_path / "closure", plan_file=plan, closure=True)
    assert r.returncode == 1, r.stdout + r.stderr
    plan.write_text(plan.read_text().replace("configuration.model.pin", "configuration.model.tlm")
                    .replace("| `tlm.read.no_such_register` | regression | a typo |\n", ""))
    r = report(db, out=tmp_path / "closed", plan_file=plan, closure=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "stale row" not in r.stdout and "stale hole rows" not in r.stdout


def test_bad_input_is_one_line_and_exit_2(tmp_path):
    r = report(tmp_path / "missing", out=tmp_path / "out")
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "no such file" in r.stderr
    (tmp_path / "broken.xml").write_text("<UCIS><notclosed>")
    r = report(tmp_path / "broken.xml", out=tmp_path / "out")
    assert r.returncode == 2 and "pyucis cannot read" in r.stderr and r.stderr.count("\n") == 1
    r = normgen("run", "--pixels", "8", "--coverage", str(tmp_path / "no" / "such" / "dir.xml"))
    assert r.returncode == 2 and "--coverage: cannot write" in r.stderr
