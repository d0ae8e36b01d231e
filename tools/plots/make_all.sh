#!/usr/bin/env bash
# Regenerates the exploration's data and figures (docs/exploration.md): runs the sweeps into
# out/exploration/, then draws docs/figures/*.png and writes the docs/figures/cheapest*.md tables.
# About 5 minutes on 2 cores. Usage: tools/plots/make_all.sh [NORMGEN_BINARY]  (default build/normgen)
set -euo pipefail
cd "$(dirname "$0")/../.."
normgen=${1:-build/normgen}
python=.venv/bin/python
[[ -x $normgen ]] || { echo "make_all: no normgen binary at '$normgen' (build first, or pass its path)" >&2; exit 2; }
[[ -x $python ]] || { echo "make_all: no $python (run tools/setup.sh)" >&2; exit 2; }
data=out/exploration
mkdir -p "$data" docs/figures
forms=patent,reinsch,restart:16,restart:64,lyon,deering:256,deering:4096,linear-renorm,slerp

# The main grid: every form, W and C of 8..44 bits, 4 line lengths, 12 seeded random pairs.
"$normgen" sweep --forms $forms --widths 8..44 --cos-widths 8..44 --rounding truncate,nearest --carry-in 0,1 \
  --pixels 64,256,1024,4096 --random-pairs 12 --seed 1 --csv "$data/main.csv"
# The (W, C) plane of the patent form on one line.
"$normgen" sweep --forms patent --widths 8..44 --cos-widths 8..44 --rounding nearest --carry-in 1 \
  --pixels 256 --psi-deg 45 --csv "$data/heatmap.csv"
# One line, pixel by pixel, for several W.
"$normgen" sweep --forms patent --widths 16,20,24,28,32 --cos-widths 40 --rounding nearest --carry-in 1 \
  --pixels 1024 --psi-deg 45 --csv "$data/line.csv" --per-pixel-csv "$data/line.pixels.csv"
# Error against line length at generous widths.
"$normgen" sweep --forms patent,reinsch,restart:16,lyon,deering:256,linear-renorm,slerp --widths 32 --cos-widths 32 \
  --rounding nearest --carry-in 0,1 --pixels 16,32,64,128,256,512,1024,2048,4096,8192 --psi-deg 1,10,45,90,170 \
  --csv "$data/lengths.csv"

"$python" tools/plots/make_figures.py --main "$data/main.csv" --heatmap "$data/heatmap.csv" \
  --line-pixels "$data/line.pixels.csv" --lengths "$data/lengths.csv" --out docs/figures
# Which widths: certified by the bound, unbroken by the adversarial search (docs/error-bound.md).
"$normgen" widths --pixels 64,256,1024,4096 --csv docs/figures/widths.csv
"$python" tools/plots/plot_widths.py docs/figures/widths.csv docs/figures/widths_bound_vs_n.png docs/figures/widths_cost_vs_n.png
# Certified error against total GE at seven targets: a front per form and one across forms (pareto.png).
"$normgen" widths --pixels 256,1024 --forms patent,feedback,reinsch,reinsch-scaled:12,restart:16,slerp \
  --target-shade8 0.125,0.25,0.5,1,2,4,8 --csv docs/figures/pareto_widths.csv
"$python" tools/plots/plot_widths.py docs/figures/pareto_widths.csv "$data/pareto_bound_vs_n.png" --pareto docs/figures/pareto.png
# Small angles, where interpolate-and-normalise prior art is meant to work.
"$normgen" widths --pixels 64,256,1024 --forms patent,reinsch-scaled:12,lyon,deering:256,linear-renorm --psi-max-deg 10 \
  --csv docs/figures/widths_small_angles.csv
# A certified answer for n on every shorter span, before and after the span domain.
# Through the module normgen of the binary's build tree (build/python), else the one installed.
PYTHONPATH="$(dirname "$normgen")/python${PYTHONPATH:+:$PYTHONPATH}" "$python" tools/plots/plot_span_error.py docs/figures/span_error.png
echo "make_all: data in $data, figures and tables in docs/figures"
