#!/usr/bin/env python3
"""Mutation testing of normgen's test suite with the catalogue in tb/tests/mutants/.

Each *.patch there is one small fault (a header of "Key: value" lines, then a unified diff).
For each patch this tool, in a scratch git worktree of HEAD under a temporary directory it
removes at the end (set TMPDIR below ccache's base_dir to share its objects): applies the patch,
builds incrementally (one scratch build directory reused by every mutant, with ccache when
installed), runs the default-suite tests that cover the patched layer (SELECTIONS below, or the
patch's own "Tests:" header), reverts the patch, and reports the mutant killed (with the tests
that failed) or survived. A patch that no longer applies or does
not build is an error: the catalogue must be kept in step with the code (exit 1).

Exit status: 0 every mutant killed, 1 a survivor or an error in the catalogue, 2 usage errors.

Patch header keys: Mutant (a one-line description of the fault), Layer (informational), Tests
(optional: a ctest -R regex replacing the layer's selection), Equivalent (optional: why the
mutant cannot be killed; a survivor with it is reported as equivalent, not as a failure).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
CATALOGUE = REPO / "tb" / "tests" / "mutants"

# Path prefix of a patched file -> (the test executables that cover that layer, the names of
# other tests that do, the further targets those need). A mutant runs every default-suite test
# (labels other than regression and mutation) whose command is one of those executables or whose
# name matches the regex, and builds only those targets. Documented in docs/testing.md; a patch's
# "Tests:" header (a ctest -R regex) replaces its selection (and builds everything).
SELECTIONS: list[tuple[str, list[str], str, list[str]]] = [
    ("model/ref/", ["ref_tests", "judge_tests", "pin_block_tests"], r"", []),
    ("model/pin/", ["pin_block_tests", "pin_tests", "timing_tests", "judge_device_tests"], r"", []),
    ("model/tlm/", ["tlm_tests"], r"", []),
    ("model/rtl/", [], r"^(rtl_lint_corrected|rtl_equivalence_icarus_w16_(truncate|nearest))$", ["normgen"]),
    ("tb/sim/", ["judge_tests", "judge_device_tests", "timing_tests", "pin_tests"], r"", []),
    ("tb/app/", ["cli_tests"], r"^normgen_(compare|run)_", ["normgen"]),
    ("model/explore/", ["bound_tests", "explore_tests"], r"", ["normgen"]),
]
EXCLUDED_LABELS = {"regression", "mutation"}


@dataclass
class Mutant:
    name: str
    path: Path
    description: str = ""
    layer: str = ""
    tests: str = ""
    equivalent: str = ""
    files: list[str] = field(default_factory=list)

    def build_targets(self) -> list[str]:
        if self.tests:
            return ["all"]
        layers = [s for s in SELECTIONS if any(f.startswith(s[0]) for f in self.files)]
        return sorted({t for s in layers for t in s[1] + s[3]})

    def selection(self) -> tuple[list[str], str]:
        """(the executables whose tests run, a regex of further test names) of the patched layers."""
        layers = [s for s in SELECTIONS if any(f.startswith(s[0]) for f in self.files)]
        if not layers:
            raise CatalogueError(f"{self.name}: no selection covers {', '.join(self.files)}")
        targets = sorted({t for s in layers for t in s[1]})
        regex = "|".join(f"({s[2]})" for s in layers if s[2])
        return ([], self.tests) if self.tests else (targets, regex)

    def describe_selection(self) -> str:
        targets, regex = self.selection()
        parts = [f"the tests of {', '.join(targets)}"] if targets else []
        return " and ".join(parts + ([f"-R {regex}"] if regex else []))


class CatalogueError(Exception):
    pass


class UsageError(Exception):
    pass


def read_mutant(path: Path) -> Mutant:
    m = Mutant(path.stem, path)
    text = path.read_text()
    for line in text.splitlines():
        if line.startswith("diff --git") or line.startswith("--- "):
            break
        key, sep, value = line.partition(":")
        if sep and key in ("Mutant", "Layer", "Tests", "Equivalent"):
            setattr(m, {"Mutant": "description"}.get(key, key.lower()), value.strip())
    m.files = sorted(set(re.findall(r"^\+\+\+ b/(\S+)", text, re.M)))
    if not m.files:
        raise CatalogueError(f"{path.name}: no '+++ b/<file>' line: not a unified diff")
    if not m.description:
        raise CatalogueError(f"{path.name}: no 'Mutant:' header line")
    return m


def catalogue(directory: Path, only: list[str]) -> list[Mutant]:
    mutants = [read_mutant(p) for p in sorted(directory.glob("*.patch"))]
    if not mutants:
        raise CatalogueError(f"no *.patch in {directory}")
    if only:
        names = {m.name for m in mutants}
        unknown = [o for o in only if o not in names]
        if unknown:
            raise UsageError(f"--only: no mutant named {', '.join(unknown)} (see --list)")
        mutants = [m for m in mutants if m.name in only]
    return mutants


def run(cmd: list[str], cwd: Path, log: Path | None = None, env: dict | None = None) -> int:
    with open(log, "a") if log else contextlib.nullcontext() as out:
        if out:
            out.write("$ " + " ".join(cmd) + "\n")
            out.flush()
        r = subprocess.run(cmd, cwd=cwd, stdout=out or subprocess.DEVNULL, stderr=subprocess.STDOUT, env=env)
    return r.returncode


def git(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True)


def check_applies(mutants: list[Mutant], tree: Path) -> list[str]:
    errors = []
    for m in mutants:
        r = git(["apply", "--check", str(m.path)], tree)
        if r.returncode:
            errors.append(f"{m.name}: does not apply: {r.stderr.strip().splitlines()[0] if r.stderr else ''}")
    return errors


def configure(src: Path, build: Path, log: Path) -> None:
    cmd = ["cmake", "-S", str(src), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"]
    if shutil.which("ccache"):
        cmd += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
    if run(cmd, src, log):
        raise CatalogueError(f"configuring the scratch build failed (log: {log})")


def build(build_dir: Path, targets: list[str], jobs: int, log: Path) -> bool:
    return run(["cmake", "--build", str(build_dir), "-j", str(jobs), "--target", *targets], build_dir, log) == 0


def cmake_regex_escape(name: str) -> str:
    return re.sub(r"([.^$*+?()\[\]{}|\\])", r"\\\1", name)


def selected_tests(build_dir: Path, targets: list[str], regex: str) -> list[str]:
    """The default-suite tests that run one of `targets` or are named by `regex`."""
    listing = subprocess.run(["ctest", "--test-dir", str(build_dir), "--show-only=json-v1"], capture_output=True,
                             text=True, check=True)
    names = []
    for t in json.loads(listing.stdout)["tests"]:
        props = {p["name"]: p["value"] for p in t.get("properties", [])}
        labels = props.get("LABELS", [])
        if EXCLUDED_LABELS & set(labels if isinstance(labels, list) else [labels]):
            continue
        command = t.get("command") or [""]
        runs = Path(command[0]).name in targets
        if runs or (regex and re.search(regex, t["name"])):
            names.append(t["name"])
    return names


def failed_tests(build_dir: Path, names: list[str], jobs: int, fast: bool, log: Path) -> list[str]:
    """Runs the tests `names`; returns those that failed."""
    failed_log = build_dir / "Testing" / "Temporary" / "LastTestsFailed.log"
    failed_log.unlink(missing_ok=True)
    regex = "^(" + "|".join(cmake_regex_escape(n) for n in names) + ")$"
    cmd = ["ctest", "--test-dir", str(build_dir), "-R", regex, "-j", str(jobs), "--timeout", "300", "--no-tests=error"]
    if fast:
        cmd.append("--stop-on-failure")
    rc = run(cmd, build_dir, log)
    failed = []
    if failed_log.exists():
        failed = [line.split(":", 1)[1] for line in failed_log.read_text().splitlines() if ":" in line]
    if rc and not failed:
        failed = [f"ctest exit {rc} (see {log})"]
    return failed


def parse_args(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(description="Apply each mutant of tb/tests/mutants/ in a scratch worktree, build, "
                                            "run the tests that cover it, report killed / survived.")
    p.add_argument("--list", action="store_true", help="list the catalogue (name, layer, fault, selection) and exit")
    p.add_argument("--check", action="store_true",
                   help="check that every patch applies to the working tree and has a selection, and exit")
    p.add_argument("--catalogue", default=str(CATALOGUE), metavar="DIR",
                   help="the directory of *.patch files (default tb/tests/mutants)")
    p.add_argument("--only", action="append", default=[], metavar="NAME", help="run this mutant only (repeatable)")
    p.add_argument("--jobs", type=int, default=2, help="parallel build and test jobs (default 2)")
    p.add_argument("--fast", action="store_true",
                   help="stop a mutant's tests at the first failure (reports the first test that caught it)")
    p.add_argument("--no-baseline", action="store_true",
                   help="do not first run each selection on the unmutated tree (it must pass for a kill to mean anything)")
    p.add_argument("--keep", metavar="DIR", help="use DIR for the scratch worktree and build, and keep it")
    a = p.parse_args(argv)
    if a.jobs < 1:
        p.error("--jobs must be at least 1")
    return a


def main(argv: list[str]) -> int:
    a = parse_args(argv)
    try:
        mutants = catalogue(Path(a.catalogue), a.only)
        for m in mutants:
            m.selection()
    except UsageError as e:
        print(f"mutation.py: error: {e}", file=sys.stderr)
        return 2
    except CatalogueError as e:
        print(f"mutation.py: {e}", file=sys.stderr)
        return 1
    if a.list:
        for m in mutants:
            print(f"{m.name}\t{m.layer or m.files[0]}\t{m.description}\t{m.describe_selection()}")
        return 0
    if a.check:
        errors = check_applies(mutants, REPO)
        for e in errors:
            print(f"mutation.py: {e}", file=sys.stderr)
        print(f"{len(mutants) - len(errors)} of {len(mutants)} patches apply")
        return 1 if errors else 0

    scratch = Path(a.keep) if a.keep else Path(tempfile.mkdtemp(prefix="normgen-mutation-"))
    scratch.mkdir(parents=True, exist_ok=True)
    # The build directory inside the worktree, as the default preset has it: with ccache's base_dir
    # above the scratch directory, compilations then hash as those of a normal build and hit.
    src, log = scratch / "src", scratch / "mutation.log"
    build_dir = src / "build"
    head = git(["rev-parse", "HEAD"], REPO).stdout.strip()
    try:
        if not src.exists():
            r = git(["worktree", "add", "--detach", str(src), head], REPO)
            if r.returncode:
                print(f"mutation.py: git worktree add failed: {r.stderr.strip()}", file=sys.stderr)
                return 1
        else:
            git(["checkout", "--detach", "--force", head], src)
        venv = REPO / ".venv"
        if venv.exists() and not (src / ".venv").exists():
            (src / ".venv").symlink_to(venv)
        return run_catalogue(mutants, src, build_dir, log, a)
    finally:
        if not a.keep:
            git(["worktree", "remove", "--force", str(src)], REPO)
            shutil.rmtree(scratch, ignore_errors=True)
            git(["worktree", "prune"], REPO)


def run_catalogue(mutants: list[Mutant], src: Path, build_dir: Path, log: Path, a: argparse.Namespace) -> int:
    errors = check_applies(mutants, src)
    if errors:
        for e in errors:
            print(f"mutation.py: {e}", file=sys.stderr)
        return 1
    print(f"mutation.py: {len(mutants)} mutants of {src} (log {log})", flush=True)
    configure(src, build_dir, log)
    # The unmutated tree must pass every selection used, or a failure would say nothing.
    baseline: dict[tuple, list[str]] = {}
    killed, survived, equivalent, broken = [], [], [], []
    for i, m in enumerate(mutants, 1):
        targets, regex = m.selection()
        key = (tuple(targets), regex, tuple(m.build_targets()))
        build_targets = m.build_targets()
        if key not in baseline:
            if not build(build_dir, build_targets, a.jobs, log):
                print(f"mutation.py: the unmutated tree does not build {build_targets} (log {log})", file=sys.stderr)
                return 1
            names = selected_tests(build_dir, targets, regex)
            if not names:
                print(f"mutation.py: {m.name}: its selection has no test", file=sys.stderr)
                return 1
            if not a.no_baseline:
                failed = failed_tests(build_dir, names, a.jobs, False, log)
                if failed:
                    print(f"mutation.py: the unmutated tree fails {', '.join(failed)}: fix it first", file=sys.stderr)
                    return 1
            baseline[key] = names
        names = baseline[key]
        start = time.monotonic()
        if git(["apply", str(m.path)], src).returncode:
            broken.append(m.name)
            print(f"[{i}/{len(mutants)}] {m.name}: ERROR the patch does not apply", flush=True)
            continue
        try:
            if not build(build_dir, build_targets, a.jobs, log):
                broken.append(m.name)
                print(f"[{i}/{len(mutants)}] {m.name}: ERROR the mutant does not build (log {log})", flush=True)
                continue
            failed = failed_tests(build_dir, names, a.jobs, a.fast, log)
        finally:
            git(["apply", "-R", str(m.path)], src)
        seconds = time.monotonic() - start
        total = len(names)
        if failed:
            killed.append(m.name)
            shown = ", ".join(failed[:6]) + (f" and {len(failed) - 6} more" if len(failed) > 6 else "")
            print(f"[{i}/{len(mutants)}] {m.name}: killed by {len(failed)} of {total} ({shown}) [{seconds:.0f} s]",
                  flush=True)
        elif m.equivalent:
            equivalent.append(m.name)
            print(f"[{i}/{len(mutants)}] {m.name}: survived, equivalent: {m.equivalent} [{seconds:.0f} s]", flush=True)
        else:
            survived.append(m.name)
            print(f"[{i}/{len(mutants)}] {m.name}: SURVIVED {total} tests ({m.description}) [{seconds:.0f} s]",
                  flush=True)
    valid = len(mutants) - len(broken) - len(equivalent)
    score = 100.0 * len(killed) / valid if valid else 0.0
    print(f"mutation score: {len(killed)} killed of {valid} non-equivalent mutants = {score:.1f} % "
          f"({len(survived)} survived, {len(equivalent)} equivalent, {len(broken)} errors)")
    for name in survived:
        print(f"survivor: {name}")
    for name in broken:
        print(f"error: {name}")
    return 0 if not survived and not broken else 1


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except KeyboardInterrupt:
        sys.exit(130)
