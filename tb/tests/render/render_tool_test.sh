#!/usr/bin/env bash
# tools/render.py on `normgen render` CSVs: a surface with a truth and a mesh without one must each
# give a PNG, and both a row; a CSV without rows must exit 2 with a message. Usage: NORMGEN PYTHON TOOLS_DIR WORK_DIR
set -euo pipefail
normgen=$1 python=$2 tools=$3 out=$4
rm -rf "$out" && mkdir -p "$out"
for surface in torus icosphere; do
  "$normgen" render --surface "$surface" --size 48 --width 16 --cos-width 16 --csv "$out/$surface.csv" > /dev/null
  "$python" "$tools/render.py" "$out/$surface.csv" "$out/$surface.png" | grep -q "wrote $out/$surface.png"
  [[ "$(head -c 4 "$out/$surface.png" | od -An -c | tr -d ' ')" == "211PNG" ]] || { echo "$surface.png is not a PNG"; exit 1; }
done
"$python" "$tools/render.py" "$out/torus.csv" "$out/icosphere.csv" "$out/row.png" | grep -q "wrote $out/row.png"
[[ -s "$out/row.png" ]] || { echo "row.png missing"; exit 1; }
# --panel: one panel at the render's own resolution, its pixels the CSV's shades.
"$python" "$tools/render.py" "$out/torus.csv" "$out/device.png" --panel device | grep -q "wrote $out/device.png"
"$python" - "$out/torus.csv" "$out/device.png" <<'PY' || { echo "--panel device is not the CSV's shades at 48x48"; exit 1; }
import sys
import matplotlib.image as mpimg
import numpy as np
import pandas as pd
rows = pd.read_csv(sys.argv[1], comment="#")
image = mpimg.imread(sys.argv[2])
assert image.shape[:2] == (48, 48), image.shape
grey = image[rows["py"].astype(int), rows["px"].astype(int), 0] * 255  # the grey map: R = G = B
# within 2 levels: the colour map bins 0..255 into 256 entries, the PNG keeps 8 bits
assert np.max(np.abs(grey - rows["shade_device"])) <= 2, np.max(np.abs(grey - rows["shade_device"]))
PY
set +e
message=$("$python" "$tools/render.py" "$out/icosphere.csv" "$out/truth.png" --panel truth 2>&1)
status=$?
set -e
[[ $status -eq 2 && "$message" == *"no shade_truth"* ]] || { echo "mesh --panel truth: exit $status, '$message'"; exit 1; }
grep '^#\|^px' "$out/torus.csv" > "$out/empty.csv"
set +e
message=$("$python" "$tools/render.py" "$out/empty.csv" "$out/empty.png" 2>&1)
status=$?
set -e
[[ $status -eq 2 && "$message" == *"no rows"* ]] || { echo "empty CSV: exit $status, '$message'"; exit 1; }
echo "render tool: 3 pictures, a full-size panel and the errors as expected"
