"""Shared by the tests of the Python module: the normgen binary the module is compared with
(NORMGEN_BINARY, set by ctest) and the command's error line as the module words it."""
import os
import re
import subprocess

import pytest

BINARY = os.environ.get("NORMGEN_BINARY", "")


def cli(*argv, check=True):
    """`normgen ARGV...`; its CompletedProcess (text)."""
    done = subprocess.run([BINARY, *map(str, argv)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"normgen {' '.join(map(str, argv))} exited {done.returncode}: {done.stderr}")
    return done


def cli_error(*argv):
    """The one-line message of a refused command (exit 2), each --option written as its keyword."""
    done = cli(*argv, check=False)
    assert done.returncode == 2, f"normgen {' '.join(map(str, argv))}: exit {done.returncode}, {done.stderr}"
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and ": error: " in lines[0], done.stderr
    message = lines[0].split(": error: ", 1)[1]
    return re.sub(r"(^|[^A-Za-z0-9_-])--([a-z][a-z0-9-]*)", lambda m: m.group(1) + m.group(2).replace("-", "_"), message)


def data_lines(text):
    """A CSV's rows and column line, without its `#` header."""
    return [line for line in text.splitlines() if not line.startswith("#")]


@pytest.fixture(scope="session", autouse=True)
def binary_present():
    assert BINARY and os.access(BINARY, os.X_OK), "NORMGEN_BINARY must name the normgen binary (ctest sets it)"
