"""Docs that run: every fenced `sh` block of README.md and docs/*.md, run in a scratch directory
against the built tree, and every output snippet shown after one compared with what it prints.

A scratch directory gets links to the built tree (build), the sources the commands read (tools,
tb, model, .venv) and empty out/ and docs/figures/, so what a command writes stays there. Each
command of a block (backslash continuations joined, `# comments` dropped) runs under bash from
the scratch directory; it must exit 0, or N when its comment says "exit N".

The line before a block may mark it (an HTML comment, not shown on the rendered page):
  <!-- docs-test: regression -->   slow: run only by the regression test (NORMGEN_DOCS_LABEL=regression)
  <!-- docs-test: display -->      needs a display (GTKWave's window): not run
  <!-- docs-test: not-run WHY -->  placeholders, another machine, the set-up itself: not run
A fenced block with the info string `output` right after a block shows what its last command
prints: each of its lines must appear in the output, in order, numbers included; `output
machine-dependent` compares the text with every number as a wildcard. Every command's --help is
checked for the one curated style too."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

SOURCE = os.environ["NORMGEN_SOURCE"]
BUILD = os.environ["NORMGEN_BUILD"]
LABEL = os.environ.get("NORMGEN_DOCS_LABEL", "default")  # default | regression
COMMANDS = ["run", "ref", "sweep", "widths", "compare", "netlist", "render", "verilog"]
MARK = re.compile(r"^<!-- docs-test: (regression|display|not-run)\b.*-->$")
NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[+-]?\d+)?")


def doc_files():
    docs = os.path.join(SOURCE, "docs")
    return [os.path.join(SOURCE, "README.md")] + sorted(
        os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))


def blocks(path):
    """(line number, mark, commands, output snippet or None, snippet kind) per sh block."""
    lines = open(path).read().split("\n")
    found, i = [], 0
    while i < len(lines):
        if lines[i].strip() != "```sh":
            i += 1
            continue
        before = next((lines[j].strip() for j in range(i - 1, -1, -1) if lines[j].strip()), "")
        mark = MARK.match(before)
        start, body = i + 1, []
        i += 1
        while i < len(lines) and lines[i].strip() != "```":
            body.append(lines[i])
            i += 1
        i += 1
        snippet, kind = None, None
        j = i
        while j < len(lines) and not lines[j].strip():
            j += 1
        if j < len(lines) and lines[j].strip().startswith("```output"):
            kind = "machine-dependent" if "machine-dependent" in lines[j] else "exact"
            snippet, j = [], j + 1
            while j < len(lines) and lines[j].strip() != "```":
                snippet.append(lines[j])
                j += 1
            i = j + 1
        found.append((start, mark.group(1) if mark else None, commands(body), snippet, kind))
    return found


def commands(body):
    """The commands of a block: continuations joined; (text, expected exit code)."""
    result, pending, code = [], "", None
    for raw in body:
        line = raw.rstrip()
        comment = re.search(r"(^|\s)#\s.*$", line) if not line.lstrip().startswith("#") else None
        if line.lstrip().startswith("#"):
            m = re.search(r"\bexit (\d)\b", line)
            code = int(m.group(1)) if m else code
            continue
        if comment:
            m = re.search(r"\bexit (\d)\b", comment.group(0))
            code = int(m.group(1)) if m else code
            line = line[: comment.start()].rstrip()
        if not line:
            continue
        if line.endswith("\\"):
            pending += line[:-1] + " "
            continue
        result.append((pending + line, code or 0))
        pending, code = "", None
    return result


def snippet_pattern(snippet, kind):
    parts = []
    for line in snippet:
        if not line.strip():
            continue
        if kind == "exact":
            parts.append(re.escape(line.strip()))
        else:
            pieces = NUMBER.split(line.strip())
            parts.append(r"-?[\d.e+-]+".join(re.escape(p) for p in pieces))
    return re.compile(r"[\s\S]*?".join(parts))


class DocsCommands(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="normgen_docs_")
        for name, target in (("build", BUILD), ("tools", os.path.join(SOURCE, "tools")), ("tb", os.path.join(SOURCE, "tb")),
                             ("model", os.path.join(SOURCE, "model")), (".venv", os.path.join(SOURCE, ".venv"))):
            os.symlink(target, os.path.join(self.work, name))
        os.makedirs(os.path.join(self.work, "out"))
        os.makedirs(os.path.join(self.work, "docs", "figures"))
        self.env = dict(os.environ, NORMGEN_RTL_CACHE=os.environ.get("NORMGEN_RTL_CACHE",
                                                                      os.path.join(self.work, "rtl_cache")))

    def tearDown(self):
        shutil.rmtree(self.work)

    def run_block(self, where, cmds, snippet, kind):
        output = ""
        for text, code in cmds:
            r = subprocess.run(["bash", "-c", text], cwd=self.work, env=self.env, capture_output=True, text=True,
                               timeout=3600)
            self.assertEqual(r.returncode, code, f"{where}: `{text}` exited {r.returncode}, the docs say {code}:\n"
                                                 f"{r.stdout[-1500:]}\n{r.stderr[-1500:]}")
            output = r.stdout + r.stderr
        if snippet:
            self.assertRegex(output, snippet_pattern(snippet, kind),
                             f"{where}: the output shown in the docs drifted from what `{cmds[-1][0]}` prints")

    def test_every_sh_block_runs_and_prints_what_the_docs_show(self):
        ran = 0
        for path in doc_files():
            for line, mark, cmds, snippet, kind in blocks(path):
                runs = (mark is None and LABEL == "default") or (mark == "regression" and LABEL == "regression")
                if not runs:
                    continue
                where = f"{os.path.relpath(path, SOURCE)}:{line}"
                with self.subTest(block=where):
                    self.run_block(where, cmds, snippet, kind)
                ran += 1
        self.assertGreater(ran, 0, "no block ran: are the docs or the markers lost?")

    def test_every_block_is_run_by_one_label_or_marked_why_not(self):
        if LABEL != "default":
            self.skipTest("the default label's check")
        for path in doc_files():
            for line, mark, cmds, snippet, kind in blocks(path):
                self.assertTrue(cmds, f"{path}:{line}: an sh block without a command")
                if snippet is not None:
                    self.assertNotIn(mark, ("display", "not-run"), f"{path}:{line}: a snippet nothing compares")

    def test_every_command_has_the_curated_help(self):
        if LABEL != "default":
            self.skipTest("the default label's check")
        normgen = os.path.join(BUILD, "normgen")
        for command in COMMANDS:
            text = subprocess.run([normgen, command, "--help"], capture_output=True, text=True, check=True).stdout
            with self.subTest(command=command):
                self.assertIn(f"Usage: normgen {command} [OPTIONS]", text)
                self.assertIn("  --help                      this help\n", text)
                # CLI11's raw types, ranges and defaults are not the curated style
                self.assertIsNone(re.search(r"\b(TEXT|INT|FLOAT|REQUIRED)\b|:in \[|Print this help", text), text)


if __name__ == "__main__":
    unittest.main()
