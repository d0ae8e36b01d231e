#!/usr/bin/env python3
"""The generated Verilog against `normgen run`: seeded random lines through the pin-level model
(normgen run --csv gives the loaded codes and every strobed code), the same loaded codes through
ua18419_device in tb/rtl/ua18419_tb.v under Icarus or Verilator, every strobe compared raw code
for raw code, and n - 2 strobes per line. Exit 0 when every line agrees, 1 otherwise."""
import argparse
import math
import os
import random
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TESTBENCH = os.path.join(ROOT, "tb", "rtl", "ua18419_tb.v")


def unit_vector(rng):
    while True:
        v = [rng.uniform(-1, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in v))
        if 0.1 < n <= 1:
            return [c / n for c in v]


def random_line(rng, max_pixels):
    na = unit_vector(rng)
    while True:  # psi near pi is rejected by the set-up (open point 12)
        nb = unit_vector(rng)
        if sum(a * b for a, b in zip(na, nb)) > -0.999:
            return na, nb, rng.randint(3, max_pixels)


def pin_model_line(args, device, na, nb, pixels, csv):
    vec = lambda v: ",".join(repr(c) for c in v)
    subprocess.run([args.normgen, "run", *device, "--na", vec(na), "--nb", vec(nb), "--pixels", str(pixels),
                    "--csv", csv, "--rows", "0", "--quiet"], check=True)  # --quiet: no "wrote" line per line
    header, rows = {}, []
    with open(csv) as f:
        for text in f:
            if text.startswith("# ") and "=" in text:
                key, value = text[2:].strip().split("=", 1)
                header[key] = value
            elif text[0].isdigit():
                rows.append([int(c) for c in text.split(",")[:4]])
    return int(header["cos_code"]), int(header["counter"]), rows


def simulate(args, rtl_dir, stim, out):
    files = [os.path.join(rtl_dir, f) for f in open(os.path.join(rtl_dir, "files.f")).read().split()]
    params = {"W": args.width, "C": args.cos_width, "K": 16}
    work = os.path.join(args.work, args.simulator)
    os.makedirs(work, exist_ok=True)
    if args.simulator == "icarus":
        binary = os.path.join(work, "sim.vvp")
        subprocess.run(["iverilog", "-g2005", "-o", binary, *[f"-Pua18419_tb.{k}={v}" for k, v in params.items()],
                        TESTBENCH, *files], check=True)
        run = ["vvp", "-n", binary]
    else:
        subprocess.run(["verilator", "--binary", "--timing", "-O1", "--top-module", "ua18419_tb", "-Mdir", work,
                        *[f"-G{k}={v}" for k, v in params.items()], "-Wno-fatal", "-Wno-lint", "-Wno-style",
                        "--build-jobs", "1", TESTBENCH, *files], check=True, stdout=subprocess.DEVNULL)
        run = [os.path.join(work, "Vua18419_tb")]
    subprocess.run(run + [f"+stim={stim}", f"+out={out}"], check=True, stdout=subprocess.DEVNULL)
    return open(out).read().split("\n")


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--normgen", required=True, help="the normgen binary")
    p.add_argument("--simulator", choices=["icarus", "verilator"], required=True, help="Verilog simulator")
    p.add_argument("--width", type=int, required=True, help="W, bits of the normal registers")
    p.add_argument("--cos-width", type=int, required=True, help="C, bits of the cos phi register")
    p.add_argument("--rounding", choices=["truncate", "nearest"], required=True, help="the multiplier cut")
    p.add_argument("--lines", type=int, default=20, help="random lines to compare (default 20)")
    p.add_argument("--max-pixels", type=int, default=64, help="longest line, pixels (default 64)")
    p.add_argument("--seed", type=int, default=1, help="seed of the random lines (default 1)")
    p.add_argument("--work", required=True, help="directory for the generated Verilog, CSVs and simulator builds")
    args = p.parse_args()

    os.makedirs(args.work, exist_ok=True)
    device = ["--width", str(args.width), "--cos-width", str(args.cos_width), "--rounding", args.rounding]
    rtl_dir = os.path.join(args.work, "rtl")
    subprocess.run([args.normgen, "verilog", *device, "--out", rtl_dir], check=True, stdout=subprocess.DEVNULL)

    rng = random.Random(args.seed)
    hexw = lambda code: format(code, "0%dx" % ((args.width + 3) // 4))
    expected, stim_lines = [], []
    for i in range(args.lines):
        na, nb, pixels = random_line(rng, args.max_pixels)
        cos_code, counter, rows = pin_model_line(args, device, na, nb, pixels, os.path.join(args.work, "line.csv"))
        strobes = [tuple(r[1:4]) for r in rows if r[0] >= 2]
        if len(strobes) != pixels - 2:
            sys.exit(f"line {i}: normgen run strobed {len(strobes)} normals for n = {pixels}")
        expected.append(strobes)
        n0, n1 = rows[0][1:4], rows[1][1:4]
        stim_lines.append(" ".join([*map(hexw, n0), *map(hexw, n1), format(cos_code, "x"), format(counter, "x"),
                                    str(pixels - 2)]))
    stim = os.path.join(args.work, "stim.txt")
    with open(stim, "w") as f:
        f.write("\n".join(stim_lines) + "\n")

    got = [[] for _ in expected]
    ends = {}
    for text in simulate(args, rtl_dir, stim, os.path.join(args.work, args.simulator + ".out")):
        f = text.split()
        if not f:
            continue
        if f[0] == "S":
            got[int(f[1])].append(tuple(int(c, 16) for c in f[2:5]))
        elif f[0] == "E":
            ends[int(f[1])] = int(f[2])
        elif f[0] == "T":
            print(f"line {f[1]}: 35 did not fall")
    failures = 0
    for i, (want, have) in enumerate(zip(expected, got)):
        if want != have or ends.get(i) != len(want):
            failures += 1
            first = next((t for t, (a, b) in enumerate(zip(want, have)) if a != b), min(len(want), len(have)))
            print(f"line {i}: {len(have)} strobes (want {len(want)}), first difference at strobe {first}")
    strobes = sum(len(s) for s in expected)
    print(f"{args.simulator} W={args.width} C={args.cos_width} {args.rounding}: {args.lines} lines, {strobes} strobes, "
          f"{failures} lines differ from normgen run")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
