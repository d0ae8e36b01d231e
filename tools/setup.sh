#!/usr/bin/env bash
# Installs what normgen needs on Debian 12 (apt packages, a Python venv), builds it, and runs
# the main job on a default line. Safe to run again: it installs only what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  g++ cmake ninja-build pkg-config libsystemc-dev libgtest-dev libcli11-dev nlohmann-json3-dev libboost-dev python3-venv python3-dev
  gtkwave xvfb xauth librsvg2-bin  # GTKWave, its session checked under Xvfb; rsvg-convert: Fig. 5's PNG
  verilator iverilog yosys
  dpkg-dev file                    # the CPack .deb (docs/install.md)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=(); [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The python3 on PATH may not be Debian's; the venv makes the tools independent of it.
python=${PYTHON:-python3}
if [[ ! -x .venv/bin/python ]] || ! .venv/bin/python -c "import matplotlib, vcdvcd, dask.distributed, pandas, wavedrom, pybind11, scikit_build_core, nbclient, ipykernel, clang_format, clang_tidy" 2>/dev/null; then
  echo "setup: creating or updating .venv"
  "$python" -m venv .venv
  .venv/bin/pip install -q --disable-pip-version-check -r tools/requirements.txt
fi

cmake --preset default >/dev/null
cmake --build --preset default

# The Python module normgen into .venv (docs/python.md): the model layer alone, no SystemC; the
# build tree build-pip/ is kept, so running this again rebuilds only what changed.
.venv/bin/pip install -q --disable-pip-version-check --no-build-isolation --no-deps .

# The main job: one default line through the pin-level model, with VCD, CSV and a plot.
if [[ "${NORMGEN_SETUP_NO_DEMO:-0}" != 1 ]]; then
  mkdir -p out
  ./build/normgen run --vcd out/demo.vcd --csv out/demo.csv --rows 20
  .venv/bin/python tools/plot_line.py out/demo.csv out/demo.png
  # A shaded sphere, every span through the device at the default widths (docs/render.md), drawn
  # through the module with no CSV in between (docs/python.md).
  .venv/bin/python tools/render.py --surface sphere --size 256 out/render.png
fi
