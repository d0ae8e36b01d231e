#!/usr/bin/env python3
"""Markdown tables of a `normgen widths` CSV, as docs/exploration.md shows them.

Usage: widths_table.py WIDTHS.csv [--versus FORM] [--pixels LIST]

Without --versus: one row per (form, n, target, kind) with its configuration, bound, worst line
found (and its length) and cost. With --versus FORM: the certified configuration of every form with
a bound, per n (every n of the CSV, or LIST) and target, and its total cost (datapath and set-up
unit; cost_ge in CSVs without total_cost_ge) as a share of FORM's.
"""
import argparse
import csv


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def number(text, digits=3):
    return f"{float(text):.{digits}f}" if text else ""


def total_cost(r):
    return float(r.get("total_cost_ge") or r["cost_ge"])


def answers_table(rows):
    lines = ["| form | n | target | kind | W | C | rounding | carry-in | bound (shade LSB) | worst found | at m | total GE | register bits |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    unanswered = {}  # (form, kind, note) -> pixel counts and worst errors of rows without a configuration
    for r in rows:
        if not r["width"]:
            entry = unanswered.setdefault((r["form"], r["kind"], r["note"]), ([], []))
            entry[0].append(r["pixels"])
            if r["worst_found_shade8_lsb"]:
                entry[1].append(float(r["worst_found_shade8_lsb"]))
            continue
        lines.append(f"| {r['form']} | {r['pixels']} | {r['target_shade8_lsb']} | {r['kind']} | {r['width']} | {r['cos_width']} "
                     f"| {r['rounding']} | {r['carry_in']} | {number(r['bound_shade8_lsb'])} | {number(r['worst_found_shade8_lsb'])} "
                     f"| {r.get('worst_pixels', r['pixels'])} | {total_cost(r):.0f} | {r['register_bits']} |")
    for (form, kind, note), (pixels, worst) in unanswered.items():
        span = f"{min(worst):.1f}–{max(worst):.1f} (richest)" if worst else ""
        lines.append(f"| {form} | {','.join(dict.fromkeys(pixels))} | | {kind} | none: {note} | | | | | {span} | | | |")
    return lines


def setup_text(r):
    """What the row's external unit delivers and costs, from the setup_* columns (empty in CSVs without them)."""
    if not r.get("setup_cost_ge"):
        return "N_A, N_B passed through" if "setup_cost_ge" in r else ""
    coefficient = f"{r['setup_coef_bits']} b" + (f" + {r['setup_coef_exp_bits']} b exp" if r["setup_coef_exp_bits"] != "0" else "")
    return (f"N {r['setup_state_bits']} b, coefficient {coefficient} within {float(r['setup_error_lsb']):.3f} LSB; "
            f"{r['setup_guard_bits']} guard bits, {r['setup_units']} unit(s), {float(r['setup_cost_ge']):.0f} GE, "
            f"{r['setup_clocks']} clocks")


def versus_table(rows, versus, pixels):
    certified = {(r["form"], int(r["pixels"]), r["target_shade8_lsb"]): r for r in rows
                 if r["kind"] == "certified" and r["cost_ge"]}
    lines = ["| n | target | form | W | C | rounding | carry-in | bound | total GE | of " + versus + "'s | set-up it needs |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    forms = list(dict.fromkeys(r["form"] for r in rows))
    targets = list(dict.fromkeys(r["target_shade8_lsb"] for r in rows))
    for n in pixels or list(dict.fromkeys(int(r["pixels"]) for r in rows)):
        for target in targets:
            base = certified.get((versus, n, target))
            for form in forms:
                r = certified.get((form, n, target))
                if r:
                    share = f"{100 * total_cost(r) / total_cost(base):.0f} %" if base else "-"
                    lines.append(f"| {n} | {target} | {form} | {r['width']} | {r['cos_width']} | {r['rounding']} | {r['carry_in']} "
                                 f"| {number(r['bound_shade8_lsb'])} | {total_cost(r):.0f} | {share} | {setup_text(r)} |")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 2)[2])
    parser.add_argument("csv", help="the CSV normgen widths wrote")
    parser.add_argument("--versus", help="form whose certified cost the others are compared with")
    parser.add_argument("--pixels", help="pixel counts of the --versus table (default: every n of the CSV)")
    args = parser.parse_args()
    rows = read_rows(args.csv)
    if args.versus:
        lines = versus_table(rows, args.versus, [int(n) for n in args.pixels.split(",")] if args.pixels else None)
    else:
        lines = answers_table(rows)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
