#!/usr/bin/env python3
"""Fig. 5 of a normgen VCD as WaveDrom JSON (the timing-diagram format of documents), rendered to
SVG by the wavedrom package: the traces of fig5.py, one WaveDrom slot per --step of time.

Wires are drawn 0/1 (the load pins 27-30 among them, in the order they pulse); counter 14 as its
count; registers 3 and 4 and pin 24 as fixed-point normals (the code over 2^(W-2),
docs/number-formats.md). Each slot shows the value at its start, after every change at that
instant, so a step that does not divide every change time can hide pulses; the default step is
the largest one that divides them all, or, when that gives more than 200 slots (long or
typical-delay VCDs), the smallest 1-2-5 step that fits, said on standard error. With --svg, a
PNG beside it too (rsvg-convert, librsvg2-bin; --no-png to skip).
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

import wavedrom

import fig5
from normgen_vcd import DeviceVcd, add_window_arguments, window_ps

# Above this many slots the diagram is unreadable: ask for a window or a coarser step instead.
MAX_SLOTS = 200


def default_step_ps(data: dict) -> int:
    """The largest step dividing every change time inside the window, measured from its start."""
    step = 0
    for trace in data["traces"]:
        for t, _ in trace["changes"]:
            step = math.gcd(step, t - data["start_ps"])
    return step or data["end_ps"] - data["start_ps"]


def fitting_step_ps(span_ps: int) -> int:
    """The smallest 1-2-5 step (1 ps, 2 ps, 5 ps, 10 ps, ...) giving at most MAX_SLOTS slots."""
    step = 1
    while True:
        for m in (1, 2, 5):
            if -(-span_ps // (step * m)) <= MAX_SLOTS:
                return step * m
        step *= 10


def wave(trace: dict, times: list, width: int) -> dict:
    """One WaveDrom signal: '.' repeats the previous slot, '=' starts a bus value with a label."""
    points = [[-1, trace["initial"]]] + trace["changes"]  # the initial value holds from before the window
    chars, labels, previous = [], [], object()
    for t in times:
        value = next(v for s, v in reversed(points) if s <= t)
        if value == previous:
            chars.append(".")
        elif value is None:
            chars.append("x")
        elif trace["kind"] == "wire":
            chars.append("1" if value else "0")
        else:
            chars.append("=")
            labels.append(fig5.label(trace, value, width))
        previous = value
    signal = {"name": trace["label"], "wave": "".join(chars)}
    if labels:
        signal["data"] = labels
    return signal


def wavedrom_json(vcd: DeviceVcd, start_ps: int, end_ps: int, step_ps: int | None, title: str) -> dict:
    data = fig5.extract(vcd, start_ps, end_ps)
    step = step_ps or default_step_ps(data)
    slots = -(-(end_ps - start_ps) // step)
    if slots > MAX_SLOTS and step_ps:
        raise ValueError(f"{slots} slots of {step / 1000:g} ns: more than {MAX_SLOTS}; "
                         f"give a narrower --start/--end or a coarser --step")
    if slots > MAX_SLOTS:
        fine = step
        step = fitting_step_ps(end_ps - start_ps)
        slots = -(-(end_ps - start_ps) // step)
        print(f"fig5_wavedrom: {-(-(end_ps - start_ps) // fine)} slots of {fine / 1000:g} ns would be too many: one slot = "
              f"{step / 1000:g} ns (a pulse shorter than that may not show; --step or --start/--end choose)",
              file=sys.stderr)
    times = [start_ps + i * step for i in range(slots)]
    signals = [wave(trace, times, vcd.width(trace["name"])) for trace in data["traces"]]
    pins, inside = signals[:fig5.PIN_TRACES], signals[fig5.PIN_TRACES:]
    order = data["load_order"]
    for signal, trace in zip(pins, data["traces"]):
        if trace["name"] in order:  # the load order, as the Fig. 5 picture numbers it
            signal["name"] += f" ({order.index(trace['name']) + 1})"
    return {
        "signal": [["pins and nets", *pins], {}, ["counter 14, X slice", *inside]],
        "head": {"text": title},
        "foot": {"text": f"{start_ps / 1000:g}-{end_ps / 1000:g} ns, one slot = {step / 1000:g} ns"},
        "config": {"hscale": 1},
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("vcd", help="VCD written by normgen run --vcd")
    parser.add_argument("--json", required=True, help="WaveDrom JSON to write")
    parser.add_argument("--svg", help="also render the JSON to this SVG file, and a PNG beside it (X.svg -> X.png)")
    parser.add_argument("--no-png", action="store_true", help="with --svg: no PNG")
    add_window_arguments(parser)
    parser.add_argument("--step", type=float, help="time per slot, ns (default: the largest that divides every change)")
    parser.add_argument("--title", default="", help="diagram title (default: the VCD's name)")
    args = parser.parse_args(argv)
    png = os.path.splitext(args.svg)[0] + ".png" if args.svg and not args.no_png else None
    if png and not shutil.which("rsvg-convert"):
        print("fig5_wavedrom: error: the PNG needs rsvg-convert (tools/setup.sh installs librsvg2-bin); or --no-png",
              file=sys.stderr)
        return 2
    vcd = DeviceVcd(args.vcd)
    start, end = window_ps(parser, args, vcd)
    if args.step is not None and args.step <= 0:
        parser.error(f"--step: need a positive time, got {args.step}")
    try:
        diagram = wavedrom_json(vcd, start, end, None if args.step is None else round(args.step * 1000),
                                args.title or args.vcd)
    except ValueError as e:
        print(f"fig5_wavedrom: error: {e}", file=sys.stderr)
        return 2
    text = json.dumps(diagram, indent=1)
    with open(args.json, "w") as f:
        f.write(text + "\n")
    print(f"fig5_wavedrom: wrote {args.json}")
    if args.svg:
        wavedrom.render(text).saveas(args.svg)
        print(f"fig5_wavedrom: wrote {args.svg}")
    if png:
        # librsvg renders WaveDrom's nested groups (ImageMagick's own renderer does not).
        subprocess.run(["rsvg-convert", "--format", "png", "--background-color", "white", "--output", png, args.svg],
                       check=True)
        print(f"fig5_wavedrom: wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
