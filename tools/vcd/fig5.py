#!/usr/bin/env python3
"""Fig. 5-style timing diagram of a normgen VCD: pins 33, the load pins 27-30 (each pulse numbered
in the order the external unit gave them), 31, 32, 35, 34, nets 36, 37, the count of counter 14
and the X slice registers in fixed point, under the patent's names."""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

from normgen_vcd import DeviceVcd, add_window_arguments, fixed_point, window_ps  # noqa: E402

# (VCD name, label, kind): "wire", "bus" (unsigned) or "signed" (two's complement normals)
TRACES = [
    ("pin_33_reset_n", "33  Initial reset (low)", "wire"),
    ("pin_27_write_n0", "27  write N(0)", "wire"),
    ("pin_28_write_n1", "28  write N(1)", "wire"),
    ("pin_29_write_cos", "29  write cos phi", "wire"),
    ("pin_30_load_n", "30  load counter 14 (low)", "wire"),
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
PIN_TRACES = 11  # the pins and nets above counter 14
LOAD_PINS = ("pin_27_write_n0", "pin_28_write_n1", "pin_29_write_cos", "pin_30_load_n")


def label(trace: dict, value, width: int) -> str:
    """What a bus shows: a count, or a normal in fixed point (W - 2 fraction bits)."""
    if trace["kind"] == "signed":
        return fixed_point(value, width - 2, width)
    return "x" if value is None else str(value)


def load_order(data: dict) -> list:
    """The load pins in the order their first pulse in the window began: [(pin, time_ps)]."""
    firsts = []
    for trace in data["traces"]:
        if trace["name"] in LOAD_PINS:
            edges = [t for t, v in trace["changes"] if v != trace["initial"]]
            if edges:
                firsts.append((trace["name"], edges[0]))
    return sorted(firsts, key=lambda p: p[1])


def extract(vcd: DeviceVcd, start_ps: int, end_ps: int) -> dict:
    """Per trace: the value at start_ps and every change inside (start_ps, end_ps]."""
    data = {"start_ps": start_ps, "end_ps": end_ps, "traces": []}
    for name, label, kind in TRACES:
        changes = vcd.changes(name, signed=kind == "signed")
        initial = vcd.value_at(name, start_ps, signed=kind == "signed")
        inside = [[t, v] for t, v in changes if start_ps < t <= end_ps]
        data["traces"].append({"name": name, "label": label, "kind": kind, "initial": initial, "changes": inside,
                               "width": vcd.width(name)})
    data["load_order"] = [name for name, _ in load_order(data)]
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
    order = {name: (k + 1, t) for k, (name, t) in enumerate(load_order(data))}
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
            if trace["name"] in order:  # the load order: 1 for the first pulse the external unit gave
                k, t = order[trace["name"]]
                ax.text(t * ns, y + 0.4, f" {k}", ha="left", va="center", fontsize=8, color="#b03030",
                        fontweight="bold")
        else:
            for t0, t1, v in segments(trace, end):
                t0 = start if t0 is None else t0
                ax.fill_between([t0 * ns, t1 * ns], y + 0.1, y + 0.7, facecolor="#e8eef8", edgecolor="black",
                                linewidth=0.8)
                if (t1 - t0) > 0.04 * (end - start):
                    ax.text((t0 + t1) / 2 * ns, y + 0.4, label(trace, v, trace["width"]), ha="center",
                            va="center", fontsize=7)
    ax.set_yticks([len(traces) - 1 - r + 0.4 for r in range(len(traces))])
    ax.set_yticklabels([t["label"] for t in traces], fontsize=8)
    ax.set_xlim(start * ns, end * ns)
    ax.set_ylim(-0.2, len(traces))
    ax.set_xlabel("time (ns)")
    ax.grid(axis="x", linestyle=":", linewidth=0.5)
    if order:
        title += "   (load order: " + ", ".join(n.split("_")[1] for n in data["load_order"]) + ", then Start)"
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
    print(f"fig5: wrote {args.out}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(data, f, indent=1)
        print(f"fig5: wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
