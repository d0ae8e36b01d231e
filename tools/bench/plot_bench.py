#!/usr/bin/env python3
"""Plots of sim_bench's results (tb/bench/sim_bench.cpp): throughput of every case against the
native reference, and the pin-level run's time and peak memory against line length and count.
Writes PREFIX-throughput.png and PREFIX-scaling.png (docs/performance.md).
"""
import argparse
import json
import os
import statistics
import sys

import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "plots"))
import style  # noqa: E402

LABELS = {
    "native": "native reference\n(ref::ReferenceDatapath)",
    "tlm": "TLM model\n(synchronised)",
    "tlm_qk": "TLM model\n(quantum keeper)",
    "pin": "pin-level\nno VCD",
    "pin_vcd": "pin-level\nwith VCD",
    "pin_delays": "pin-level\ntypical delays",
}


def load(path):
    with open(path) as f:
        return json.load(f)


def plot_throughput(data, out):
    runs = [r for r in data["runs"] if r["group"] == "throughput"]
    cases = [c for c in LABELS if any(r["case"] == c for r in runs)]
    values = {c: [r["normals_per_s"] for r in runs if r["case"] == c] for c in cases}
    medians = [statistics.median(values[c]) for c in cases]
    native = medians[cases.index("native")] if "native" in cases else None
    fig, ax = plt.subplots(figsize=(9, 4.5))
    bars = ax.bar(range(len(cases)), medians, color=[style.model_colour(c) for c in cases])
    for i, c in enumerate(cases):  # every run as a dot: the spread on a shared machine
        ax.plot([i] * len(values[c]), values[c], "k.", markersize=4)
    for bar, m in zip(bars, medians):
        note = f"{m:.3g}" + (f"\n{m / native:.3g}x native" if native else "")
        ax.annotate(note, (bar.get_x() + bar.get_width() / 2, m), ha="center", va="bottom", fontsize=8)
    pin = style.model_colour("pin")
    ax.axhline(1e6, color=pin, linestyle=":", linewidth=1)
    ax.annotate("pin-level target 1e6", (len(cases) - 0.5, 1e6), ha="right", va="bottom", fontsize=8, color=pin)
    ax.set_yscale("log")
    ax.set_xticks(range(len(cases)), [LABELS[c] for c in cases], fontsize=8)
    ax.set_ylabel("normals / s (wall clock)")
    m = data["machine"]
    ax.set_title(f"{m['pixels']}-pixel lines, median of {m['repeat']} runs; {m['cores']} cores, {m['cpu']}", fontsize=9)
    ax.set_ylim(top=max(max(v) for v in values.values()) * 8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def plot_scaling(data, out):
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex="col")
    for col, (group, key, xlabel) in enumerate(
        [("scale_pixels", "pixels", "pixels per line n (one line)"), ("scale_lines", "lines", f"lines ({data['machine']['pixels']} pixels each)")]
    ):
        rows = sorted((r for r in data["runs"] if r["group"] == group), key=lambda r: r[key])
        if not rows:
            continue
        x = [r[key] for r in rows]
        axes[0][col].loglog(x, [r["run_s"] for r in rows], "o-", label="simulation (sc_start)")
        axes[0][col].loglog(x, [r["process_wall_s"] for r in rows], "s--", label="whole process (start-up, elaboration)")
        axes[0][col].set_ylabel("time, s")
        axes[0][col].legend(fontsize=8)
        axes[0][col].grid(True, which="both", alpha=0.3)
        axes[1][col].semilogx(x, [r["max_rss_kb"] / 1024 for r in rows], "o-", color=style.model_colour("pin"))
        axes[1][col].set_ylabel("peak RSS of the run, MiB")
        axes[1][col].set_ylim(bottom=0)
        axes[1][col].set_xlabel(xlabel)
        axes[1][col].grid(True, which="both", alpha=0.3)
    fig.suptitle("pin-level model (no VCD, keep_records off): time and peak memory", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("json", help="sim_bench.json from tb/bench/sim_bench")
    parser.add_argument("--out-prefix", default="docs/figures/performance",
                        help="path prefix of the two PNGs (default docs/figures/performance)")
    args = parser.parse_args()
    style.use()
    try:
        data = load(args.json)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_bench.py: cannot read {args.json}: {e}")
    plot_throughput(data, args.out_prefix + "-throughput.png")
    plot_scaling(data, args.out_prefix + "-scaling.png")
    print(f"wrote {args.out_prefix}-throughput.png and {args.out_prefix}-scaling.png")


if __name__ == "__main__":
    main()
