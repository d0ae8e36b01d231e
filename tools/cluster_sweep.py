#!/usr/bin/env python3
"""Runs `normgen sweep` as N shards (--shard K/N) on a Dask cluster and merges their CSVs.

    cluster_sweep.py [options] -- SWEEP_OPTIONS

The merged CSV is the single-process `normgen sweep SWEEP_OPTIONS` output byte for byte, except
its `# command=` line, which holds this command line (docs/exploration.md, "Sweeps on a cluster").
Without --scheduler the shards run on a LocalCluster of --workers processes. Every worker must
reach the normgen binary at the same path (a shared file system on a cluster). Exit codes: 0, 2 on
bad input (normgen's one-line message), 3 when a shard fails on every attempt.
"""
import argparse
import logging
import os
import re
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

import dask
from dask.distributed import Client, LocalCluster, as_completed

# Options this script sets on every shard itself.
OWN_OPTIONS = ("--shard", "--csv", "--per-pixel-csv", "--no-progress", "--help")
DONE_LINE = re.compile(r"normgen sweep: (\d+) grid points, (\d+) normals in ")


def run_shard(normgen, sweep_args, shard, count, per_pixel):
    """One shard on a worker: its CSVs as bytes. Bad input is returned, not raised, so that Dask
    does not retry it; any other failure raises and is retried."""
    with tempfile.TemporaryDirectory(prefix="normgen-shard-") as tmp:
        summary, pixels = os.path.join(tmp, "summary.csv"), os.path.join(tmp, "pixels.csv")
        command = [normgen, "sweep", *sweep_args, "--shard", f"{shard}/{count}", "--csv", summary]
        if per_pixel:
            command += ["--per-pixel-csv", pixels]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode == 2:
            return {"shard": shard, "bad_input": done.stderr.strip().splitlines()[-1]}
        if done.returncode != 0:
            raise RuntimeError(f"shard {shard}/{count}: normgen exited {done.returncode}: {done.stderr.strip()[-500:]}")
        counts = DONE_LINE.search(done.stderr)
        return {
            "shard": shard,
            "summary": Path(summary).read_bytes(),
            "pixels": Path(pixels).read_bytes() if per_pixel else None,
            "grid_points": int(counts.group(1)),
            "normals": int(counts.group(2)),
        }


def split_csv(data):
    """(header lines: `# ` comments and the column line, rows) of one shard's CSV."""
    end = 0
    while data.startswith(b"# ", end):
        end = data.index(b"\n", end) + 1
    end = data.index(b"\n", end) + 1
    return data[:end].splitlines(keepends=True), memoryview(data)[end:]


def merge(parts, command_line):
    """Shard 1's header with this run's command line, then every shard's rows in shard order, as
    chunks to write (a merged copy of gigabytes of rows is not needed)."""
    headers, bodies = zip(*(split_csv(part) for part in parts))
    keys = [[line for line in header if not line.startswith(b"# command=")] for header in headers]
    if any(k != keys[0] for k in keys):
        raise ValueError("the shards' headers differ: do all workers run the same normgen?")
    header = [b"# command=" + command_line.encode() + b"\n" if line.startswith(b"# command=") else line
              for line in headers[0]]
    return [b"".join(header), *bodies]


def write_output(path, chunks):
    """To standard output, or atomically to path (a temporary beside it, renamed)."""
    if path is None:
        for chunk in chunks:
            sys.stdout.buffer.write(chunk)
        sys.stdout.flush()
        return
    target = Path(path)
    with tempfile.NamedTemporaryFile(dir=target.parent, prefix=target.name + ".partial-", delete=False) as tmp:
        for chunk in chunks:
            tmp.write(chunk)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp.name, 0o666 & ~umask)  # as an ordinary new file, not the temporary's 0600
    os.replace(tmp.name, target)


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="cluster_sweep.py", description=__doc__.split("\n\n")[0],
        usage="%(prog)s [options] -- SWEEP_OPTIONS")
    default_normgen = Path(__file__).resolve().parents[1] / "build" / "normgen"
    parser.add_argument("--normgen", default=str(default_normgen), help="normgen binary (default: %(default)s)")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default: 2)")
    parser.add_argument("--shards", type=int, help="shards (default: 8 per worker thread, so that workers finish together)")
    parser.add_argument("--threads-per-shard", type=int, default=1,
                        help="normgen --threads of each shard, unless SWEEP_OPTIONS give it (default: 1)")
    parser.add_argument("--retries", type=int, default=3,
                        help="attempts after the first for a shard that fails or whose worker dies (default: 3)")
    parser.add_argument("--csv", help="merged summary CSV (default: standard output)")
    parser.add_argument("--per-pixel-csv", help="merged per-pixel CSV")
    parser.add_argument("--no-progress", action="store_true", help="no progress lines on standard error")
    parser.add_argument("sweep_args", nargs=argparse.REMAINDER, help="-- then options of normgen sweep")
    args = parser.parse_args(argv)
    if args.sweep_args[:1] == ["--"]:
        args.sweep_args = args.sweep_args[1:]
    for name, value, least in (("--workers", args.workers, 1), ("--shards", args.shards, 1),
                               ("--threads-per-shard", args.threads_per_shard, 1), ("--retries", args.retries, 0)):
        if value is not None and value < least:
            parser.error(f"{name} must be at least {least}, got {value}")
    own = [a for a in args.sweep_args if a.split("=")[0] in OWN_OPTIONS]
    if own:
        parser.error(f"{own[0]} after --: cluster_sweep.py sets it (--shards N, and --csv, --per-pixel-csv, "
                     "--no-progress before --)")
    # Outputs checked before the work, as normgen does, not after an hour on the cluster.
    for name, path in (("--csv", args.csv), ("--per-pixel-csv", args.per_pixel_csv)):
        if path is not None and not os.access(Path(path).resolve().parent, os.W_OK):
            parser.error(f"{name}: cannot write '{path}': its directory is missing or not writable")
    if args.csv is not None and args.per_pixel_csv is not None and Path(args.csv).resolve() == Path(args.per_pixel_csv).resolve():
        parser.error("--csv and --per-pixel-csv name the same file")
    if not os.access(args.normgen, os.X_OK):
        parser.error(f"--normgen: '{args.normgen}' is not an executable (build it, or give its path)")
    if "--threads" not in args.sweep_args:
        args.sweep_args += ["--threads", str(args.threads_per_shard)]
    return args


def progress(enabled, text):
    if enabled:
        print(f"cluster_sweep: {text}", file=sys.stderr, flush=True)


def run(args, client, command_line):
    show = not args.no_progress
    if not client.nthreads():  # batch jobs of a scheduler may still be queued
        progress(show, f"waiting for a worker at {client.scheduler.address}")
        client.wait_for_workers(1)
    count = args.shards or 8 * sum(client.nthreads().values())
    progress(show, f"{count} shards on {len(client.nthreads())} workers ({client.scheduler.address})")
    run_id = uuid.uuid4().hex[:8]  # keys name the shard in Dask's messages, unique per run
    futures = [client.submit(run_shard, args.normgen, args.sweep_args, k, count, args.per_pixel_csv is not None,
                             key=f"normgen-shard-{k}-of-{count}-{run_id}", retries=args.retries)
               for k in range(1, count + 1)]
    results, start, normals = {}, time.monotonic(), 0
    for future in as_completed(futures):
        try:
            result = future.result()
        except Exception as error:  # the last attempt's error, or KilledWorker after repeated worker deaths
            client.cancel(futures)
            print(f"cluster_sweep: error: {error}", file=sys.stderr)
            return 3
        if "bad_input" in result:
            client.cancel(futures)
            print(result["bad_input"], file=sys.stderr)
            return 2
        results[result["shard"]] = result
        normals += result["normals"]
        seconds = time.monotonic() - start
        progress(show, f"{len(results)}/{count} shards, {normals:.3g} normals in {seconds:.1f} s "
                       f"({normals / seconds:.3g} normals/s)")
    ordered = [results[k] for k in range(1, count + 1)]
    try:
        merged = [(args.csv, merge([r["summary"] for r in ordered], command_line))]
        if args.per_pixel_csv:
            merged.append((args.per_pixel_csv, merge([r["pixels"] for r in ordered], command_line)))
    except ValueError as error:
        print(f"cluster_sweep: error: {error}", file=sys.stderr)
        return 3
    for path, chunks in merged:
        write_output(path, chunks)
    seconds = time.monotonic() - start
    progress(show, f"{sum(r['grid_points'] for r in ordered)} grid points, {normals} normals in {seconds:.2f} s "
                   f"({normals / seconds:.3g} normals/s)")
    return 0


def main(argv):
    args = parse_args(argv)
    command_line = " ".join(["cluster_sweep.py", *argv])
    # A worker that dies while running a shard counts against allowed-failures (the scheduler's
    # setting, here for the LocalCluster's in-process scheduler); an exception, against retries.
    with dask.config.set({"distributed.scheduler.allowed-failures": args.retries}):
        if args.scheduler:
            with Client(args.scheduler) as client:
                return run(args, client, command_line)
        # Dask warnings (an event loop slowed by a busy machine) would drown the one-line errors; the
        # dashboard on a free port (None means 8787, taken when two sweeps run at once).
        with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                          silence_logs=logging.ERROR) as cluster, \
                Client(cluster) as client:
            return run(args, client, command_line)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
