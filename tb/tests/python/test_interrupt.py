"""Long calls release the GIL and stop on Ctrl-C (SIGINT) with KeyboardInterrupt."""
import os
import signal
import subprocess
import sys
import threading
import time

import normgen

LONG_SWEEP = dict(widths="6..48", cos_widths="6..48", pixels=[1 << 20], threads=1)  # minutes of work

CHILD = """
import sys, normgen
started = []
def progress(*p):
    if not started:
        started.append(1)
        print("started", flush=True)
try:
    normgen.sweep(progress=progress, **%r)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(0)
print("finished", flush=True)
""" % (LONG_SWEEP,)


def test_ctrl_c_interrupts_a_sweep():
    child = subprocess.Popen([sys.executable, "-c", CHILD], stdout=subprocess.PIPE, text=True, env=os.environ)
    try:
        assert child.stdout.readline().strip() == "started"
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, _ = child.communicate(timeout=60)
        assert out.strip() == "interrupted" and child.returncode == 0
        assert time.monotonic() - sent < 30  # stopped, not run to the end (minutes)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()


def test_a_sweep_releases_the_gil():
    # Another Python thread runs in the middle of a sweep (no progress hook: nothing takes the GIL
    # back meanwhile); with the GIL held it could run only before and after.
    seen = []
    done = threading.Event()

    def watch():
        while not done.is_set():
            seen.append(time.monotonic())
            time.sleep(0.001)

    thread = threading.Thread(target=watch)
    thread.start()
    try:
        start = time.monotonic()
        normgen.sweep(widths="6..48", cos_widths="6..48:2", pixels=[32768], threads=1)
        end = time.monotonic()
    finally:
        done.set()
        thread.join()
    assert end - start > 0.2, "the sweep is too short to tell"
    middle = [t for t in seen if start + 0.25 * (end - start) < t < start + 0.75 * (end - start)]
    assert middle, "no Python ran during the sweep"
