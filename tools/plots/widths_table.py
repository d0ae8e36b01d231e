#!/usr/bin/env python3
"""Markdown tables of a `normgen widths` CSV, as docs/exploration.md shows them.

Usage: widths_table.py WIDTHS.csv [--versus FORM] [--pixels LIST]

Without --versus: one row per (form, n, kind) with its configuration, bound, worst line found and
cost. With --versus FORM: the certified configuration of every form with a bound, per n in LIST,
and its cost_ge as a share of FORM's.
"""
import argparse
import csv


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def number(text, digits=3):
    return f"{float(text):.{digits}f}" if text else ""


def answers_table(rows):
    lines = ["| form | n | kind | W | C | rounding | carry-in | bound (shade LSB) | worst found | cost_ge | register bits |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    unanswered = {}  # (form, kind, note) -> pixel counts and worst errors of rows without a configuration
    for r in rows:
        if not r["width"]:
            entry = unanswered.setdefault((r["form"], r["kind"], r["note"]), ([], []))
            entry[0].append(r["pixels"])
            if r["worst_found_shade8_lsb"]:
                entry[1].append(float(r["worst_found_shade8_lsb"]))
            continue
        lines.append(f"| {r['form']} | {r['pixels']} | {r['kind']} | {r['width']} | {r['cos_width']} | {r['rounding']} "
                     f"| {r['carry_in']} | {number(r['bound_shade8_lsb'])} | {number(r['worst_found_shade8_lsb'])} "
                     f"| {float(r['cost_ge']):.0f} | {r['register_bits']} |")
    for (form, kind, note), (pixels, worst) in unanswered.items():
        span = f"{min(worst):.1f}–{max(worst):.1f} (richest)" if worst else ""
        lines.append(f"| {form} | {','.join(pixels)} | {kind} | none: {note} | | | | | {span} | | |")
    return lines


def versus_table(rows, versus, pixels):
    certified = {(r["form"], int(r["pixels"])): r for r in rows if r["kind"] == "certified" and r["cost_ge"]}
    lines = ["| n | form | W | C | rounding | carry-in | bound | cost_ge | of " + versus + "'s |",
             "|---|---|---|---|---|---|---|---|---|"]
    forms = list(dict.fromkeys(r["form"] for r in rows))
    for n in pixels:
        base = float(certified[(versus, n)]["cost_ge"])
        for form in forms:
            r = certified.get((form, n))
            if r:
                lines.append(f"| {n} | {form} | {r['width']} | {r['cos_width']} | {r['rounding']} | {r['carry_in']} "
                             f"| {number(r['bound_shade8_lsb'])} | {float(r['cost_ge']):.0f} | {100 * float(r['cost_ge']) / base:.0f} % |")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 2)[2])
    parser.add_argument("csv", help="the CSV normgen widths wrote")
    parser.add_argument("--versus", help="form whose certified cost the others are compared with")
    parser.add_argument("--pixels", default="256,1024,4096", help="pixel counts of the --versus table")
    args = parser.parse_args()
    rows = read_rows(args.csv)
    if args.versus:
        lines = versus_table(rows, args.versus, [int(n) for n in args.pixels.split(",")])
    else:
        lines = answers_table(rows)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
