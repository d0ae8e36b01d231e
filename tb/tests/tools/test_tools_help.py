"""Every Python tool answers --help in full: a description that ends a sentence and help on every
argument; the modules that are not commands say so on stderr and exit non-zero."""
import argparse
import json
import os
import subprocess
import sys
import unittest

TOOLS = os.environ["NORMGEN_TOOLS"]
COMMANDS = ["cluster_sweep.py", "plot_line.py", "render.py", "rtl_equivalence.py", "sweep_numpy_baseline.py",
            "synth.py", "mutation.py", "coverage.py", "bench/plot_bench.py", "plots/make_figures.py", "plots/plot_widths.py",
            "plots/widths_table.py", "vcd/edges.py", "vcd/fig5.py", "vcd/fig5_wavedrom.py"]
MODULES = ["plots/plot_error_along_line.py", "plots/plot_error_vs_pixels.py", "plots/plot_forms_vs_width.py",
           "plots/plot_heatmap.py", "plots/plot_pareto.py", "plots/style.py", "plots/sweep_csv.py",
           "vcd/normgen_vcd.py"]

# Runs a script as __main__ with parse_args replaced: prints its parser's description and each
# argument's help as JSON instead of parsing.
PROBE = """
import argparse, json, runpy, sys
def probe(self, *args, **kwargs):
    print(json.dumps({"description": self.description or "",
                      "arguments": [[a.dest, a.help] for a in self._actions if a.dest != "help"]}))
    sys.exit(0)
argparse.ArgumentParser.parse_args = probe
sys.argv = [sys.argv[1]]
sys.path.insert(0, __import__("os").path.dirname(sys.argv[0]))
runpy.run_path(sys.argv[0], run_name="__main__")
"""


class ToolsHelp(unittest.TestCase):
    def test_every_command_describes_itself_and_each_argument(self):
        for script in COMMANDS:
            with self.subTest(script=script):
                path = os.path.join(TOOLS, script)
                result = subprocess.run([sys.executable, "-c", PROBE, path], capture_output=True, text=True)
                self.assertEqual(result.returncode, 0, result.stderr)
                parser = json.loads(result.stdout.splitlines()[-1])
                description = parser["description"].strip()
                self.assertTrue(description.endswith((".", ")", ":")), f"description cut: ...{description[-60:]!r}")
                for dest, text in parser["arguments"]:
                    self.assertTrue(text, f"{script}: argument {dest} has no help")
                shown = subprocess.run([sys.executable, path, "--help"], capture_output=True, text=True)
                self.assertEqual(shown.returncode, 0, shown.stderr)
                self.assertIn("usage:", shown.stdout)

    def test_modules_say_they_are_not_commands(self):
        for script in MODULES:
            with self.subTest(script=script):
                result = subprocess.run([sys.executable, os.path.join(TOOLS, script), "--help"], capture_output=True,
                                        text=True)
                self.assertNotEqual(result.returncode, 0)
                self.assertIn("not a command", result.stderr)


if __name__ == "__main__":
    unittest.main()
