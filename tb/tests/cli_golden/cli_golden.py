#!/usr/bin/env python3
"""Every normgen command's observable behaviour, recorded: for each invocation of invocations.txt,
its exit code, standard output, standard error and every file it writes (sha256), run in a scratch
directory holding fixtures/ and an empty out/. Compared with golden.txt; --update rewrites it.

A refactoring of the front end must leave golden.txt byte-identical (docs/testing.md)."""
import argparse
import concurrent.futures
import difflib
import hashlib
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
VERBATIM_BYTES = 2500  # longer outputs are recorded by hash and their first lines
HEAD_LINES = 12
NO_ARGUMENTS = "(no arguments)"  # an invocations.txt line for `normgen` alone
# What changes from run to run and is not behaviour: each (pattern, replacement) by file suffix
# ("" for standard output and error). FST files hold their date in compressed blocks: size only.
NORMALISE = {
    ".vcd": [(re.compile(rb"\$date\b.*?\$end", re.S), b"$date (normalised) $end")],
    ".xml": [(re.compile(rb'(writtenTime|date)="[^"]*"'), rb'\1="(normalised)"')],
    "": [(re.compile(rb"(antiparallel\), longest \d+), \d+\.\d+ s"), rb"\1, (seconds) s")],
}
SIZE_ONLY = (".fst",)


def read_invocations(path):
    out = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if line and not line.startswith("#"):
                out.append((number, line))
    return out


def stable(name, data, binary):
    data = data.replace(binary.encode(), b"normgen")
    for pattern, replacement in NORMALISE.get(os.path.splitext(name)[1], []):
        data = pattern.sub(replacement, data)
    return data


def describe(label, data):
    digest = hashlib.sha256(data).hexdigest()[:16]
    lines = data.decode("utf-8", "replace").splitlines()
    head = [f"{label} {len(data)} bytes, {len(lines)} lines, sha256 {digest}"]
    shown = lines if len(data) <= VERBATIM_BYTES else lines[:HEAD_LINES] + ["..."]
    return head + ["| " + line for line in shown]


def run_one(binary, invocation, timeout):
    number, line = invocation
    with tempfile.TemporaryDirectory(prefix="normgen-golden-") as scratch:
        shutil.copytree(os.path.join(HERE, "fixtures"), os.path.join(scratch, "fixtures"))
        os.mkdir(os.path.join(scratch, "out"))
        before = set(walk(scratch))
        env = dict(os.environ, NORMGEN_COVERAGE_DIR="", LC_ALL="C", COLUMNS="100")
        try:
            done = subprocess.run([binary] + ([] if line == NO_ARGUMENTS else shlex.split(line)), cwd=scratch, env=env, stdin=subprocess.DEVNULL,
                                  capture_output=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return [f"=== {line}", f"TIMEOUT after {timeout} s"]
        record = [f"=== {line}", f"exit {done.returncode}"]
        record += describe("stdout", stable("", done.stdout, binary))
        record += describe("stderr", stable("", done.stderr, binary))
        for name in sorted(set(walk(scratch)) - before):
            with open(os.path.join(scratch, name), "rb") as f:
                data = f.read()
            if name.endswith(SIZE_ONLY):
                record.append(f"file {name} {len(data)} bytes")
            else:
                record += describe(f"file {name}", stable(name, data, binary))[:1]
        return record


def walk(root):
    for directory, _, files in os.walk(root):
        for name in files:
            yield os.path.relpath(os.path.join(directory, name), root)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--binary", required=True, help="the normgen binary under test")
    parser.add_argument("--golden", default=os.path.join(HERE, "golden.txt"))
    parser.add_argument("--invocations", default=os.path.join(HERE, "invocations.txt"))
    parser.add_argument("--update", action="store_true", help="rewrite the golden file from this binary")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=120)
    args = parser.parse_args()
    binary = os.path.abspath(args.binary)
    if not os.access(binary, os.X_OK):
        sys.exit(f"cli_golden: error: {binary} is not an executable")
    invocations = read_invocations(args.invocations)
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        records = list(pool.map(lambda i: run_one(binary, i, args.timeout), invocations))
    text = "\n".join(line for record in records for line in record) + "\n"
    if args.update:
        with open(args.golden, "w", encoding="utf-8") as f:
            f.write(text)
        print(f"cli_golden: wrote {args.golden}: {len(invocations)} invocations")
        return 0
    with open(args.golden, encoding="utf-8") as f:
        golden = f.read()
    if text == golden:
        print(f"cli_golden: {len(invocations)} invocations byte-identical to {os.path.basename(args.golden)}")
        return 0
    sys.stdout.writelines(difflib.unified_diff(golden.splitlines(True), text.splitlines(True),
                                               "golden.txt", "this build", n=2))
    print(f"cli_golden: FAIL: output differs from the golden file (rewrite it with --update if the change is meant)")
    return 1


if __name__ == "__main__":
    sys.exit(main())
