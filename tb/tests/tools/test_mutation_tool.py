"""tools/mutation.py on its own catalogue and on broken ones: every patch of tb/tests/mutants/
applies to the tree and has a test selection; the catalogue covers every layer; a patch that
no longer applies, a patch with no header and an unknown --only are errors with their exit codes.
The full run (build and test every mutant) is the ctest case `mutation` (labels regression;mutation)."""
import collections
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

TOOL = os.path.join(os.environ["NORMGEN_TOOLS"], "mutation.py")
CATALOGUE = os.environ["NORMGEN_MUTANTS"]


def mutation(*args):
    return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)


class MutationCatalogue(unittest.TestCase):
    def test_every_patch_applies_to_the_tree(self):
        r = mutation("--check")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r"^(\d+) of \1 patches apply")

    def test_the_catalogue_covers_every_layer(self):
        r = mutation("--list")
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = [line.split("\t") for line in r.stdout.splitlines()]
        self.assertGreaterEqual(len(rows), 40)
        layers = collections.Counter(row[1] for row in rows)
        for layer in ("model/ref", "model/pin", "model/tlm", "model/rtl", "tb/sim", "tb/app"):
            self.assertGreater(layers[layer], 0, layer)
        self.assertGreaterEqual(layers["model/ref"] + layers["model/pin"] + layers["model/tlm"], 20)
        for row in rows:
            self.assertEqual(len(row), 4, row)
            self.assertTrue(row[2] and row[3], row)  # a fault and a selection
        names = {row[0] for row in rows}
        # The faults the catalogue exists for first (docs/testing.md).
        for name in ("sim-scoreboard-compares-only-x", "sim-timing-ignores-longest-period", "tlm-pop-clears-overflow"):
            self.assertIn(name, names)


class MutationErrors(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, name, text):
        with open(os.path.join(self.dir, name), "w") as f:
            f.write(text)

    def test_a_patch_that_no_longer_applies_is_an_error(self):
        shutil.copy(os.path.join(CATALOGUE, "tlm-pop-clears-overflow.patch"), self.dir)
        self.write("stale.patch", "Mutant: a stale patch\nLayer: model/ref\n\n"
                   "diff --git a/model/ref/datapath.hpp b/model/ref/datapath.hpp\n"
                   "--- a/model/ref/datapath.hpp\n+++ b/model/ref/datapath.hpp\n"
                   "@@ -1,3 +1,3 @@\n-this line is not in the file\n+nor this\n context\n")
        r = mutation("--catalogue", self.dir, "--check")
        self.assertEqual(r.returncode, 1)
        self.assertIn("stale: does not apply", r.stderr)
        self.assertIn("1 of 2 patches apply", r.stdout)

    def test_a_patch_without_its_header_is_an_error(self):
        self.write("bare.patch", "--- a/model/ref/datapath.hpp\n+++ b/model/ref/datapath.hpp\n@@ -1 +1 @@\n-a\n+b\n")
        r = mutation("--catalogue", self.dir, "--list")
        self.assertEqual(r.returncode, 1)
        self.assertIn("bare.patch: no 'Mutant:' header line", r.stderr)

    def test_an_unknown_mutant_is_a_usage_error(self):
        r = mutation("--only", "no-such-mutant", "--list")
        self.assertEqual(r.returncode, 2)
        self.assertIn("no mutant named no-such-mutant", r.stderr)


if __name__ == "__main__":
    unittest.main()
