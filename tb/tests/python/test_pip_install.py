"""`pip install .` (pyproject.toml, scikit-build-core) builds the module alone and installs a
package that computes what the build tree's module does. Slow (a build of the model layer):
label regression."""
import os
import subprocess
import sys

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))

CHECK = """
import normgen, sys
assert normgen.__file__.startswith(sys.argv[1]), normgen.__file__
line = normgen.reference_line((0, 0, 1), (0.6, 0.8, 0), 40, normgen.DeviceConfig(width=18, cos_width=20))
print(",".join(str(int(c)) for c in line["x_code"]))
"""


def test_pip_install_builds_the_module_alone(tmp_path):
    target = tmp_path / "site"
    build = subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--disable-pip-version-check",
                            "--no-build-isolation", "--no-deps", "--target", str(target),
                            f"--config-settings=build-dir={tmp_path / 'build'}", SOURCE],
                           capture_output=True, text=True)
    assert build.returncode == 0, build.stderr
    entries = [line.split("=", 1)[0] for line in (tmp_path / "build" / "CMakeCache.txt").read_text().splitlines()
               if line and not line.startswith(("#", "//"))]
    assert any(e.startswith("NORMGEN_MODULE_ONLY:") for e in entries)
    looked_for = [e for e in entries if "SYSTEMC" in e.upper() or e.startswith(("GTest", "GTEST"))]
    assert not looked_for, looked_for  # neither SystemC nor GoogleTest was looked for
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    installed = subprocess.run([sys.executable, "-c", CHECK, str(target)], capture_output=True, text=True,
                               env=dict(env, PYTHONPATH=str(target)), cwd=tmp_path)
    assert installed.returncode == 0, installed.stderr
    here = subprocess.run([sys.executable, "-c", CHECK, os.environ["PYTHONPATH"]], capture_output=True, text=True,
                          cwd=tmp_path)
    assert here.returncode == 0, here.stderr
    assert installed.stdout == here.stdout
