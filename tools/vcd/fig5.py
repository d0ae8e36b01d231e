#!/usr/bin/env python3
"""Fig. 5-style timing diagram of a normgen VCD: pins 31, 32, 33, 34, 35, nets 36, 37, the
count of counter 14 and the X slice registers, under the patent's names."""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

from normgen_vcd import DeviceVcd, add_window_arguments, window_ps  # noqa: E402

# (VCD name, label, kind): "wire", "bus" (unsigned) or "signed" (two's complement)
TRACES = [
    ("pin_33_reset_n", "33  Initial reset (low)", "wire"),
    ("pin_31_start_n", "31  Start (low)", "wire"),
    ("pin_32_clock", "32  clock", "wire"),
    ("pin_35_busy", "35  End (1 = busy)", "wire"),
    ("pin_34_valid", "34  data valid", "wire"),
    ("net_36", "36  inverter 43 (write)", "wire"),
    ("net_37", "37  borrow of counter 14", "wire"),
    ("counter_14.count", "counter 14", "bus"),
    ("slice_x.register_3.register_46.stored", "register 3 (X, N(t-1))", "signed"),
    ("slice_x.register_4.register_49.stored", "register 4 (X, N(t))", "signed"),
    ("pin_24_x", "24  X out (adder 1)", "signed"),
]


def extract(vcd: DeviceVcd, start_ps: int, end_ps: int) -> dict:
    """Per trace: the value at start_ps and every change inside (start_ps, end_ps]."""
    data = {"start_ps": start_ps, "end_ps": end_ps, "traces": []}
    for name, label, kind in TRACES:
        changes = vcd.changes(name, signed=kind == "signed")
        initial = vcd.value_at(name, start_ps, signed=kind == "signed")
        inside = [[t, v] for t, v in changes if start_ps < t <= end_ps]
        data["traces"].append({"name": name, "label": label, "kind": kind, "initial": initial, "changes": inside})
    return data


def segments(trace: dict, end_ps: int):
    """(t0, t1, value) spans of constant value."""
    points = [[None, trace["initial"]]] + trace["changes"]
    for i, (t, v) in enumerate(points):
        t1 = points[i + 1][0] if i + 1 < len(points) else end_ps
        yield t, t1, v


def render(data: dict, out: str, title: str) -> None:
    start, end = data["start_ps"], data["end_ps"]
    ns = 1e-3
    traces = data["traces"]
    fig, ax = plt.subplots(figsize=(14, 0.55 * len(traces) + 1.2))
    for row, trace in enumerate(traces):
        y = len(traces) - 1 - row
        if trace["kind"] == "wire":
            xs, ys = [], []
            for t0, t1, v in segments(trace, end):
                level = y + (0.7 if v else 0.1)
                xs += [(t0 if t0 is not None else start) * ns, t1 * ns]
                ys += [level, level]
            ax.plot(xs, ys, color="black", linewidth=1.2, drawstyle="default")
        else:
            for t0, t1, v in segments(trace, end):
                t0 = start if t0 is None else t0
                ax.fill_between([t0 * ns, t1 * ns], y + 0.1, y + 0.7, facecolor="#e8eef8", edgecolor="black",
                                linewidth=0.8)
                if (t1 - t0) > 0.04 * (end - start):
                    ax.text((t0 + t1) / 2 * ns, y + 0.4, "-" if v is None else str(v), ha="center", va="center",
                            fontsize=7)
    ax.set_yticks([len(traces) - 1 - r + 0.4 for r in range(len(traces))])
    ax.set_yticklabels([t["label"] for t in traces], fontsize=8)
    ax.set_xlim(start * ns, end * ns)
    ax.set_ylim(-0.2, len(traces))
    ax.set_xlabel("time (ns)")
    ax.grid(axis="x", linestyle=":", linewidth=0.5)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("vcd", help="VCD written by normgen run --vcd")
    parser.add_argument("--out", required=True, help="PNG or SVG file")
    add_window_arguments(parser)
    parser.add_argument("--title", default="", help="figure title (default: the VCD's name)")
    parser.add_argument("--json", help="also write the extracted traces here")
    args = parser.parse_args(argv)
    vcd = DeviceVcd(args.vcd)
    start, end = window_ps(parser, args, vcd)
    data = extract(vcd, start, end)
    render(data, args.out, args.title or args.vcd)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(data, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
