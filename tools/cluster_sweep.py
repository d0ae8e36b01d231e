#!/usr/bin/env python3
"""Runs `normgen sweep` as N shards (--shard K/N) on a Dask cluster and merges their CSVs.

    cluster_sweep.py [options] -- SWEEP_OPTIONS

The merged CSV is the single-process `normgen sweep SWEEP_OPTIONS` output byte for byte, except
its `# command=` line, which holds this command line (docs/exploration.md, "Sweeps on a cluster").
Without --scheduler the shards run on a LocalCluster of --workers processes. Every worker must
reach the normgen binary at the same path (a shared file system on a cluster). Outputs follow
normgen's rules (docs/robustness.md), checked before the work starts: not a directory, not a device
or other special file, written through a symlink to its target, each written to a temporary beside
it and renamed when all are complete, the temporaries removed on every error and signal. Exit
codes: 0; 2 on bad input (normgen's one-line message, or this script's) or an output that cannot be
written; 3 when a shard fails on every attempt, the scheduler cannot be reached or anything else
fails (one line `cluster_sweep.py: error: ...`, no traceback). SIGINT, SIGTERM and SIGHUP stop the
cluster, remove the scratch directory and temporaries, and end the script by the same signal.
"""
import argparse
import ctypes
import logging
import os
import re
import shutil
import signal
import stat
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


class UsageError(Exception):
    """Bad input or an output that cannot be written: exit 2."""


class Failure(Exception):
    """The run could not be done (scheduler, shards, merge): exit 3."""


def die_with_parent():
    """In the shard's normgen, before exec: SIGTERM when the worker running it dies (Linux)."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def run_shard(normgen, sweep_args, shard, count, per_pixel, scratch=None):
    """One shard on a worker: its CSVs as bytes. Bad input is returned, not raised, so that Dask
    does not retry it; any other failure raises and is retried. `scratch`: the directory for the
    shard's files (the LocalCluster's run directory), else the worker's temporary directory."""
    with tempfile.TemporaryDirectory(prefix="normgen-shard-", dir=scratch) as tmp:
        summary, pixels = os.path.join(tmp, "summary.csv"), os.path.join(tmp, "pixels.csv")
        command = [normgen, "sweep", *sweep_args, "--shard", f"{shard}/{count}", "--csv", summary]
        if per_pixel:
            command += ["--per-pixel-csv", pixels]
        done = subprocess.run(command, capture_output=True, text=True, preexec_fn=die_with_parent)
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


# Temporaries this process has created and not yet renamed: removed on any exit and on a signal.
TEMPORARIES = set()


def check_output(path, name):
    """The file `path` names, as normgen checks it before any work: what will be replaced (a
    symlink's target, also a dangling one's), or UsageError in one line."""
    cannot = f"{name}: cannot write '{path}': "
    if path == "":
        raise UsageError(f"{name} needs a file name, got ''")
    if path == "-":
        return None
    target = os.path.realpath(path)  # follows every link, also to a target that does not exist yet
    via = "" if target == os.path.abspath(path) else f"(a symlink to '{target}') "
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    except OSError as error:
        raise UsageError(cannot + via + error.strerror)
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise UsageError(f"{name}: '{path}' is a directory, not a file name")
        if not stat.S_ISREG(st.st_mode):
            raise UsageError(cannot + via + "it is not a regular file (a device, FIFO or socket is never replaced)")
        if not os.access(target, os.W_OK) or st.st_mode & 0o222 == 0:
            raise UsageError(cannot + via + "it exists and is read-only (cluster_sweep.py does not replace it)")
    parent = os.path.dirname(target)
    if not os.path.isdir(parent):
        raise UsageError(cannot + via + f"directory '{parent}' does not exist")
    if not os.access(parent, os.W_OK):
        raise UsageError(cannot + via + f"directory '{parent}' is not writable")
    return target


def write_temporary(target, chunks, name):
    """The chunks in a fresh temporary beside target, flushed and synced; its path."""
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(target), prefix=os.path.basename(target) + ".partial-")
    TEMPORARIES.add(tmp)
    try:
        with os.fdopen(fd, "wb") as out:
            for chunk in chunks:
                out.write(chunk)
            out.flush()
            os.fsync(out.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # as an ordinary new file, not the temporary's 0600
    except OSError as error:
        raise UsageError(f"{name}: cannot write '{target}': {error.strerror}")
    return tmp


def write_outputs(outputs):
    """outputs: (name, target or None for standard output, chunks). Every file complete before any
    is renamed onto its target; standard output written and flushed before the renames too."""
    finished = []
    try:
        for name, target, chunks in outputs:
            if target is not None:
                finished.append((write_temporary(target, chunks, name), target))
        for name, target, chunks in outputs:
            if target is None:
                try:
                    for chunk in chunks:
                        sys.stdout.buffer.write(chunk)
                    sys.stdout.flush()
                except OSError as error:
                    raise UsageError(f"cannot write standard output: {error.strerror or error}")
        for tmp, target in finished:
            os.replace(tmp, target)
            TEMPORARIES.discard(tmp)
    finally:
        remove_temporaries()


def remove_temporaries():
    for tmp in list(TEMPORARIES):
        try:
            os.unlink(tmp)
        except OSError:
            pass
        TEMPORARIES.discard(tmp)


class OneLineParser(argparse.ArgumentParser):
    """argparse's errors as one line, exit 2 (the usage is in --help)."""

    def error(self, message):
        raise UsageError(f"{message} (see --help)")


def parse_args(argv):
    parser = OneLineParser(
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
    parser.add_argument("--connect-timeout", type=float, default=30,
                        help="seconds to reach the --scheduler before giving up, exit 3 (default: 30)")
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
    args.csv_target = check_output(args.csv, "--csv") if args.csv is not None else None
    args.pixels_target = check_output(args.per_pixel_csv, "--per-pixel-csv") if args.per_pixel_csv is not None else None
    if args.per_pixel_csv is not None and args.pixels_target is None and args.csv in (None, "-"):
        parser.error("--csv and --per-pixel-csv both go to standard output")
    if args.csv_target is not None and args.csv_target == args.pixels_target:
        parser.error("--csv and --per-pixel-csv name the same file")
    if not os.access(args.normgen, os.X_OK):
        parser.error(f"--normgen: '{args.normgen}' is not an executable (build it, or give its path)")
    if "--threads" not in args.sweep_args:
        args.sweep_args += ["--threads", str(args.threads_per_shard)]
    return args


def progress(enabled, text):
    if enabled:
        print(f"cluster_sweep: {text}", file=sys.stderr, flush=True)


def run(args, client, command_line, scratch=None):
    show = not args.no_progress
    if not client.nthreads():  # batch jobs of a scheduler may still be queued
        progress(show, f"waiting for a worker at {client.scheduler.address}")
        client.wait_for_workers(1)
    count = args.shards or 8 * sum(client.nthreads().values())
    progress(show, f"{count} shards on {len(client.nthreads())} workers ({client.scheduler.address})")
    run_id = uuid.uuid4().hex[:8]  # keys name the shard in Dask's messages, unique per run
    futures = [client.submit(run_shard, args.normgen, args.sweep_args, k, count, args.per_pixel_csv is not None, scratch,
                             key=f"normgen-shard-{k}-of-{count}-{run_id}", retries=args.retries)
               for k in range(1, count + 1)]
    results, start, normals = {}, time.monotonic(), 0
    for future in as_completed(futures):
        try:
            result = future.result()
        except Exception as error:  # the last attempt's error, or KilledWorker after repeated worker deaths
            client.cancel(futures)
            raise Failure(str(error).replace("\n", " "))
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
        outputs = [("--csv", args.csv_target, merge([r["summary"] for r in ordered], command_line))]
        if args.per_pixel_csv:
            outputs.append(("--per-pixel-csv", args.pixels_target, merge([r["pixels"] for r in ordered], command_line)))
    except ValueError as error:
        raise Failure(str(error))
    write_outputs(outputs)
    seconds = time.monotonic() - start
    progress(show, f"{sum(r['grid_points'] for r in ordered)} grid points, {normals} normals in {seconds:.2f} s "
                   f"({normals / seconds:.3g} normals/s)")
    return 0


class Stopped(BaseException):
    """A signal: unwinds the cluster and the scratch directory, then the signal ends the script."""

    def __init__(self, signum):
        super().__init__(signum)
        self.signum = signum


def on_signal(signum, _frame):
    raise Stopped(signum)


def sweep(args, command_line):
    # A worker that dies while running a shard counts against allowed-failures (the scheduler's
    # setting, here for the LocalCluster's in-process scheduler); an exception, against retries.
    settings = {"distributed.scheduler.allowed-failures": args.retries}
    if args.scheduler:
        with dask.config.set(settings):
            try:
                client = Client(args.scheduler, timeout=args.connect_timeout)
            except (OSError, TimeoutError, ValueError) as error:
                raise Failure(f"cannot reach the Dask scheduler at '{args.scheduler}': {error}".replace("\n", " "))
            with client:
                return run(args, client, command_line)
    # The LocalCluster's scratch space (scheduler and workers) and the shards' files in one
    # directory of this run, removed on every exit (Dask's default is dask-scratch-space in /tmp).
    scratch = tempfile.mkdtemp(prefix="cluster_sweep-")
    try:
        with dask.config.set({**settings, "temporary-directory": scratch}):
            # Dask warnings (an event loop slowed by a busy machine) would drown the one-line errors; the
            # dashboard on a free port (None means 8787, taken when two sweeps run at once).
            with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                              silence_logs=logging.ERROR, local_directory=scratch) as cluster, \
                    Client(cluster) as client:
                return run(args, client, command_line, scratch)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def main(argv):
    for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        if signal.getsignal(signum) is not signal.SIG_IGN:
            signal.signal(signum, on_signal)
    try:
        args = parse_args(argv)
        return sweep(args, " ".join(["cluster_sweep.py", *argv]))
    except UsageError as error:
        print(f"cluster_sweep.py: error: {error}", file=sys.stderr)
        return 2
    except Failure as error:
        print(f"cluster_sweep.py: error: {error}", file=sys.stderr)
        return 3
    except Stopped as stop:
        remove_temporaries()
        signal.signal(stop.signum, signal.SIG_DFL)
        os.kill(os.getpid(), stop.signum)
        return 128 + stop.signum
    except Exception as error:  # not anticipated: still one line
        print(f"cluster_sweep.py: error: {type(error).__name__}: {error}".replace("\n", " "), file=sys.stderr)
        return 3
    finally:
        remove_temporaries()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
