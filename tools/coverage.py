#!/usr/bin/env python3
"""Merges normgen's coverage databases and reports them (docs/coverage.md).

Reads every UCIS XML database (normgen run/compare --coverage, the test binaries under
NORMGEN_COVERAGE_DIR) and Verilator coverage file (*.dat) given or found in the given
directories, all through pyucis; merges them with pyucis' merger into one database
(OUT/merged.xml); writes an HTML report of it (OUT/index.html: every bin with its count, goal
and state, the holes' reasons, the Verilog code coverage) and a text summary (OUT/summary.txt:
per covergroup the bins at goal / total and the holes by name, then the Verilog code coverage);
prints the summary, ending in the one-line result. (The HTML is written here: pyucis 0.2's
HtmlFormatter writes an empty page for these databases, its scopes(None) refused by pyucis' own
in-memory and SQLite databases.)

A hole is an ordinary bin hit fewer times than its coverpoint's at_least. docs/coverage.md's
"Holes" table lists the holes accepted, each with its reason and the plans it applies to; a row
of the plan that explains no hole (its bins are all at goal, or it names no bin) is stale and
listed as such.

Exit status: 0; 1 an illegal bin was hit, or (--require-closure) a hole the plan does not
explain or a stale row of its Holes table; 2 bad input (no database, an unreadable one).
"""
import argparse
import fnmatch
import html
import pathlib
import re
import sys

from ucis.cover_type_t import CoverTypeT
from ucis.history_node_kind import HistoryNodeKind
from ucis.mem.mem_factory import MemFactory
from ucis.merge.db_merger import DbMerger
from ucis.scope_type_t import ScopeTypeT
from ucis.vltcov.db_format_if_vltcov import DbFormatIfVltCov
from ucis.xml.xml_reader import XmlReader
from ucis.xml.xml_writer import XmlWriter

PLANS = ("default", "regression")
CODE_SCOPES = {"line": ScopeTypeT.BLOCK, "branch": ScopeTypeT.BRANCH, "toggle": ScopeTypeT.TOGGLE}


class InputProblem(Exception):
    pass


def database_files(paths, out):
    """The *.xml and *.dat files of `paths` (files as given, directories searched, sorted; the
    report's own merged.xml in `out` left out)."""
    files, merged = [], (out / "merged.xml").resolve()
    for p in map(pathlib.Path, paths):
        if p.is_dir():
            files += sorted(f for f in p.rglob("*") if f.suffix in (".xml", ".dat") and f.is_file()
                            and f.resolve() != merged)
        elif p.is_file():
            files.append(p)
        else:
            raise InputProblem(f"no such file or directory: {p}")
    if not files:
        raise InputProblem("no coverage database (*.xml, *.dat) in " + ", ".join(map(str, paths)))
    return files


def read_database(path):
    try:
        if path.suffix == ".dat":
            return DbFormatIfVltCov().read(str(path))
        with open(path) as f:
            return XmlReader().read(f)
    except Exception as e:  # pyucis raises bare Exceptions and lxml's errors
        raise InputProblem(f"pyucis cannot read {path}: {type(e).__name__}: {e}".splitlines()[0]) from e


def covergroups(db):
    for inst in db.scopes(ScopeTypeT.INSTANCE):
        for cg in inst.scopes(ScopeTypeT.COVERGROUP):
            yield cg


def at_least_by_item(dbs):
    """(covergroup, coverpoint or cross) -> at_least, from the databases' options (the merge drops them)."""
    goals = {}
    for db in dbs:
        for cg in covergroups(db):
            for item in list(cg.scopes(ScopeTypeT.COVERPOINT)) + list(cg.scopes(ScopeTypeT.CROSS)):
                goals.setdefault((cg.getScopeName(), item.getScopeName()), max(1, item.getAtLeast()))
    return goals


def bins_of(db, goals):
    """Every bin of the functional coverage: (covergroup, item, bin, kind, count, at_least)."""
    kinds = {CoverTypeT.CVGBIN: "bins", CoverTypeT.IGNOREBIN: "ignore", CoverTypeT.ILLEGALBIN: "illegal"}
    out = []
    for cg in covergroups(db):
        g = cg.getScopeName()
        for item in list(cg.scopes(ScopeTypeT.COVERPOINT)) + list(cg.scopes(ScopeTypeT.CROSS)):
            name = item.getScopeName()
            for kind_t, kind in kinds.items():
                for b in item.coverItems(kind_t):
                    out.append((g, name, b.getName(), kind, b.getCoverData().data, goals.get((g, name), 1)))
    return out


def code_coverage(db):
    """{metric: (points hit, points)} over every code-coverage scope (Verilator's)."""
    totals = {m: [0, 0] for m in CODE_SCOPES}

    def walk(scope):
        for metric, t in CODE_SCOPES.items():
            for s in scope.scopes(t):
                for ci in s.coverItems(CoverTypeT.ALL):
                    totals[metric][1] += 1
                    totals[metric][0] += ci.getCoverData().data > 0
        for child in scope.scopes(ScopeTypeT.INSTANCE):
            walk(child)

    for inst in db.scopes(ScopeTypeT.INSTANCE):
        walk(inst)
    return {m: tuple(v) for m, v in totals.items() if v[1]}


def accepted_holes(plan_path, plan):
    """docs/coverage.md's "Holes" table: [(pattern, reason)] of the rows whose plans include `plan`."""
    rows, in_table = [], False
    for line in pathlib.Path(plan_path).read_text().splitlines():
        if line.startswith("## "):
            in_table = line.strip() == "## Holes"
            continue
        m = re.match(r"^\|\s*`([^`]+)`\s*\|\s*([^|]+?)\s*\|\s*(.+?)\s*\|\s*$", line) if in_table else None
        if m and plan in [p.strip() for p in m.group(2).split(",")]:
            rows.append((m.group(1), m.group(3)))
    return rows


def illegal_sources(files, dbs, goals):
    """illegal bin -> [(database and its test, whether that run passed)] of the databases that hit it."""
    where = {}
    for f, db in zip(files, dbs):
        nodes = list(db.historyNodes(HistoryNodeKind.ALL))
        test = nodes[0].getLogicalName() if nodes else ""
        passed = nodes[0].getTestStatus() if nodes else True
        for g, item, name, kind, count, _ in bins_of(db, goals):
            if kind == "illegal" and count > 0:
                where.setdefault(f"{g}.{item}.{name}", []).append((f"{f.name} ({test})", passed))
    return where


def stale_rows(bins, holes, holes_ok):
    """The rows of the Holes table that explain no hole: [(pattern, whether it names any bin)]."""
    names = [f"{b[0]}.{b[1]}.{b[2]}" for b in bins if b[3] == "bins"]
    return [(pat, any(fnmatch.fnmatchcase(n, pat) for n in names)) for pat, _ in holes_ok
            if not any(fnmatch.fnmatchcase(h, pat) for h in holes)]


def hole_reason(name, holes_ok):
    return next((r for pat, r in holes_ok if fnmatch.fnmatchcase(name, pat)), None)


def write_html(path, bins, code, holes_ok, lines, failing):
    """The browsable report: the result line, then each covergroup's bins (count, goal, state) and
    the Verilog code coverage."""
    e = html.escape
    rows, group = [], None
    for g, item, name, kind, count, goal in bins:
        if g != group:
            group = g
            rows.append(f'<tr><th colspan="5" id="{e(g)}">{e(g)}</th></tr>')
        full = f"{g}.{item}.{name}"
        if kind == "bins":
            reason = hole_reason(full, holes_ok)
            state, css = ("at goal", "hit") if count >= goal else (
                (f"hole: {reason}", "explained") if reason else ("hole, UNEXPLAINED", "bad"))
        elif kind == "illegal":
            state, css = (("ILLEGAL, hit in a passing run", "bad") if full in failing else
                          ("illegal, hit in failed runs only", "explained") if count else ("illegal, not hit", "hit"))
        else:
            state, css = "ignore", "ignore"
        rows.append(f'<tr class="{css}"><td>{e(item)}</td><td>{e(name)}</td><td>{count}</td><td>{goal}</td>'
                    f"<td>{e(state)}</td></tr>")
    code_rows = "".join(f"<tr><td>{e(m)}</td><td>{h}/{t}</td><td>{100.0 * h / t:.1f}%</td></tr>"
                        for m, (h, t) in code.items())
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>normgen functional coverage</title>
<style>body{{font-family:sans-serif}} table{{border-collapse:collapse}} td,th{{border:1px solid #ccc;padding:2px 6px}}
th{{background:#eee;text-align:left}} .hit{{background:#e6f4e6}} .explained{{background:#fff4d6}}
.bad{{background:#f8d0d0}} .ignore{{color:#888}}</style></head><body>
<h1>normgen functional coverage</h1>
<p><b>{e(lines[-1])}</b></p>
<h2>Covergroups</h2>
<table><tr><th>coverpoint / cross</th><th>bin</th><th>count</th><th>at_least</th><th>state</th></tr>
{chr(10).join(rows)}
</table>
<h2>Verilog code coverage (Verilator)</h2>
{f"<table><tr><th>metric</th><th>points hit</th><th></th></tr>{code_rows}</table>" if code else "<p>none in these databases</p>"}
<h2>Summary</h2>
<pre>{e(chr(10).join(lines))}</pre>
</body></html>
"""
    pathlib.Path(path).write_text(page)


def summarise(bins, code, holes_ok, plan, sources):
    lines, holes_total, unexplained, illegal, all_holes = [], 0, [], [], []
    groups = list(dict.fromkeys(b[0] for b in bins))
    at_goal_all = total_all = 0
    for g in groups:
        ordinary = [b for b in bins if b[0] == g and b[3] == "bins"]
        holes = [f"{g}.{b[1]}.{b[2]}" for b in ordinary if b[4] < b[5]]
        illegal += [(f"{g}.{b[1]}.{b[2]}", b[4]) for b in bins if b[0] == g and b[3] == "illegal" and b[4] > 0]
        at_goal = len(ordinary) - len(holes)
        at_goal_all += at_goal
        total_all += len(ordinary)
        holes_total += len(holes)
        all_holes += holes
        lines.append(f"{g}: {at_goal}/{len(ordinary)} bins at goal")
        for h in holes:
            reason = hole_reason(h, holes_ok)
            if reason is None:
                unexplained.append(h)
            lines.append(f"  hole {h}" + (f"  -- {reason}" if reason else "  -- UNEXPLAINED"))
    # A hit in a run that failed on its own (a command's non-zero exit: its checkers reported the
    # same fault) is listed; a hit in a passing run fails the report.
    failing = []
    for name, count in illegal:
        runs = sources.get(name, [])
        if any(passed for _, passed in runs):
            failing.append(name)
            lines.append(f"ILLEGAL bin hit: {name} (hit {count} times)")
        else:
            lines.append(f"illegal bin hit in failed runs only: {name} (hit {count} times)")
        lines += [f"  in {s}" + ("" if passed else " [run failed]") for s, passed in runs]
    stale = stale_rows(bins, all_holes, holes_ok)
    for pat, names_bins in stale:
        lines.append(f"stale row of the plan's Holes table: `{pat}` " +
                     ("(every bin it names is at goal: remove the row)" if names_bins else "(it names no bin)"))
    if code:
        lines.append("Verilog code coverage (Verilator): " +
                     ", ".join(f"{m} {h}/{t}" for m, (h, t) in code.items()))
    pct = 100.0 * at_goal_all / total_all if total_all else 0.0
    code_text = ("; Verilog " + ", ".join(f"{m} {100.0 * h / t:.1f}%" for m, (h, t) in code.items())) if code else ""
    lines.append(f"coverage ({plan} plan): {at_goal_all}/{total_all} bins at goal ({pct:.1f}%), "
                 f"{holes_total - len(unexplained)} holes explained, {len(unexplained)} unexplained, "
                 f"{len(failing)} illegal bins hit" + (f", {len(stale)} stale hole rows" if stale else "") + code_text)
    return lines, unexplained, stale, failing


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("inputs", nargs="+", help="databases (*.xml, *.dat) or directories holding them")
    ap.add_argument("--out", required=True, help="directory for merged.xml, index.html, summary.txt")
    ap.add_argument("--plan", default="docs/coverage.md", help="the coverage plan (its Holes table)")
    ap.add_argument("--plan-name", choices=PLANS, default="regression", help="which plan's holes are accepted")
    ap.add_argument("--require-closure", action="store_true",
                    help="exit 1 on a hole the plan does not explain or a stale row of its Holes table")
    a = ap.parse_args(argv)
    try:
        files = database_files(a.inputs, pathlib.Path(a.out))
        dbs = [read_database(f) for f in files]
        if not pathlib.Path(a.plan).is_file():
            raise InputProblem(f"no coverage plan at {a.plan}")
    except InputProblem as e:
        print(f"coverage.py: {e}", file=sys.stderr)
        return 2
    merged = MemFactory.create()
    DbMerger().merge(merged, dbs)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "merged.xml", "w") as f:
        XmlWriter().write(f, merged)
    goals = at_least_by_item(dbs)
    bins, code, holes_ok = bins_of(merged, goals), code_coverage(merged), accepted_holes(a.plan, a.plan_name)
    lines, unexplained, stale, illegal = summarise(bins, code, holes_ok, a.plan_name,
                                                   illegal_sources(files, dbs, goals))
    lines.insert(0, f"{len(files)} databases merged into {out / 'merged.xml'}; report {out / 'index.html'}")
    (out / "summary.txt").write_text("\n".join(lines) + "\n")
    write_html(out / "index.html", bins, code, holes_ok, lines, illegal)
    print("\n".join(lines))
    return 1 if illegal or (a.require_closure and (unexplained or stale)) else 0


if __name__ == "__main__":
    sys.exit(main())
