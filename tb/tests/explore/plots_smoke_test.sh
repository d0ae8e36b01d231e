#!/usr/bin/env bash
# The plotting scripts on tiny sweeps: every figure must be written (non-empty PNG) and the
# widths table printed. Usage: plots_smoke_test.sh NORMGEN PYTHON PLOTS_DIR WORK_DIR
set -euo pipefail
normgen=$1 python=$2 plots=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$normgen" sweep --no-progress --forms patent,reinsch,restart:16,lyon,deering:16,slerp --widths 10,14 --cos-widths 10,14 \
  --rounding nearest --carry-in 0,1 --pixels 64,256,1024,4096 --psi-deg 45 --csv "$work/main.csv"
"$normgen" sweep --no-progress --forms patent --widths 12,16 --cos-widths 16 --rounding nearest --carry-in 1 \
  --pixels 50 --psi-deg 45 --csv "$work/line.csv" --per-pixel-csv "$work/line.pixels.csv"
"$normgen" sweep --no-progress --forms patent,slerp --widths 16 --cos-widths 16 --rounding nearest --carry-in 1 \
  --pixels 16,64 --psi-deg 10 --csv "$work/lengths.csv"
"$python" "$plots/make_figures.py" --main "$work/main.csv" --heatmap "$work/main.csv" --line-pixels "$work/line.pixels.csv" \
  --lengths "$work/lengths.csv" --out "$work/figures"
for png in error_along_line heatmap_w_c error_vs_pixels literal_corrected_reinsch; do
  [[ -s "$work/figures/$png.png" ]] || { echo "missing figure $png.png"; exit 1; }
  [[ $(head -c 8 "$work/figures/$png.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || { echo "$png.png is not a PNG"; exit 1; }
done
"$normgen" widths --no-progress --pixels 16,32 --forms patent,reinsch,lyon --psi-max-deg 30 --target-shade8 0.5,2 \
  --csv "$work/widths.csv"
"$python" "$plots/plot_widths.py" "$work/widths.csv" "$work/figures/widths_bound_vs_n.png" "$work/figures/widths_cost_vs_n.png" \
  --pareto "$work/figures/pareto.png"
for png in widths_bound_vs_n widths_cost_vs_n pareto; do
  [[ $(head -c 8 "$work/figures/$png.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || { echo "$png.png is not a PNG"; exit 1; }
done
table=$("$python" "$plots/widths_table.py" "$work/widths.csv")
grep -q "^| reinsch | 32 | 0.5 | certified | " <<<"$table" || { echo "widths table lacks the certified reinsch row:"; echo "$table"; exit 1; }
echo "plots smoke test: 7 figures and the widths table"
