#!/usr/bin/env python3
"""Fig. 5 of a normgen VCD as WaveDrom JSON (the timing-diagram format of documents), rendered to
SVG by the wavedrom package: the traces of fig5.py, one WaveDrom slot per --step of time.

Wires are drawn 0/1; counter 14 as its count; registers 3 and 4 and pin 24 as fixed-point
normals (the code over 2^(W-2), docs/number-formats.md). Each slot shows the value at its start,
after every change at that instant, so a step that does not divide every change time hides
pulses; the default step is the largest one that divides them all.
"""
import argparse
import json
import math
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


def value_label(trace: dict, code, width: int) -> str:
    if code is None:
        return "x"
    if trace["kind"] == "signed":
        return f"{code / 2 ** (width - 2):.4f}"
    return str(code)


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
            labels.append(value_label(trace, value, width))
        previous = value
    signal = {"name": trace["label"], "wave": "".join(chars)}
    if labels:
        signal["data"] = labels
    return signal


def wavedrom_json(vcd: DeviceVcd, start_ps: int, end_ps: int, step_ps: int | None, title: str) -> dict:
    data = fig5.extract(vcd, start_ps, end_ps)
    step = step_ps or default_step_ps(data)
    slots = -(-(end_ps - start_ps) // step)
    if slots > MAX_SLOTS:
        raise ValueError(f"{slots} slots of {step / 1000:g} ns: more than {MAX_SLOTS}; "
                         f"give a narrower --start/--end or a coarser --step")
    times = [start_ps + i * step for i in range(slots)]
    signals = [wave(trace, times, vcd.width(trace["name"])) for trace in data["traces"]]
    pins, inside = signals[:7], signals[7:]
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
    parser.add_argument("--svg", help="also render the JSON to this SVG file")
    add_window_arguments(parser)
    parser.add_argument("--step", type=float, help="time per slot, ns (default: the largest that divides every change)")
    parser.add_argument("--title", default="", help="diagram title (default: the VCD's name)")
    args = parser.parse_args(argv)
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
    written = [args.json]
    if args.svg:
        wavedrom.render(text).saveas(args.svg)
        written.append(args.svg)
    print("fig5_wavedrom: wrote " + " and ".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
