#!/usr/bin/env python3
"""Regenerates the exploration figures of docs/exploration.md from `normgen sweep` CSVs
(tools/plots/make_all.sh runs the sweeps first): error_along_line.png, heatmap_w_c.png,
error_vs_pixels.png and literal_corrected_reinsch.png, in the shared plot style
(style.py: one colour per form in every figure)."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import style  # noqa: E402

style.use()
import plot_error_along_line  # noqa: E402
import plot_error_vs_pixels  # noqa: E402
import plot_forms_vs_width  # noqa: E402
import plot_heatmap  # noqa: E402
import sweep_csv  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--main", required=True, help="summary CSV of the main grid (all forms, W x C x n x lines)")
    p.add_argument("--heatmap", required=True, help="summary CSV of one form over W x C on one line")
    p.add_argument("--line-pixels", required=True, help="per-pixel CSV of one line for several W")
    p.add_argument("--lengths", required=True, help="summary CSV over line lengths")
    p.add_argument("--out", required=True, help="directory for the PNGs")
    p.add_argument("--heatmap-pixels", type=int, default=256, help="line length of the heatmap (default 256)")
    p.add_argument("--heatmap-psi", type=float, default=45.0, help="line angle of the heatmap, degrees (default 45)")
    p.add_argument("--width-pixels", type=int, default=1024, help="line length of the literal/corrected/Reinsch figure")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    main_rows = sweep_csv.read(args.main)
    out = lambda name: os.path.join(args.out, name)  # noqa: E731
    plot_error_along_line.plot(sweep_csv.read(args.line_pixels), out("error_along_line.png"))
    plot_heatmap.plot(sweep_csv.read(args.heatmap), out("heatmap_w_c.png"), pixels=args.heatmap_pixels,
                      psi=args.heatmap_psi)
    plot_error_vs_pixels.plot(sweep_csv.read(args.lengths), out("error_vs_pixels.png"))
    plot_forms_vs_width.plot(main_rows, out("literal_corrected_reinsch.png"), pixels=args.width_pixels)
    print("figures written to " + args.out)


if __name__ == "__main__":
    main()
