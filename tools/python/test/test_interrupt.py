"""How a run is driven from Python: the progress callable, stopping, Ctrl-C, the GIL."""

import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import cgal_gcd


def test_progress_is_called_with_fractions_that_never_decrease(t_junction):
    fractions = []
    cgal_gcd.decompose(*t_junction, progress=fractions.append)
    assert len(fractions) >= 5 and fractions[-1] == 1.0
    assert all(a <= b for a, b in zip(fractions, fractions[1:])) and fractions[0] >= 0


def test_progress_returning_false_stops_the_run(t_junction):
    calls = []

    def stop_at_half(fraction):
        calls.append(fraction)
        return fraction < 0.5

    with pytest.raises(cgal_gcd.Cancelled):
        cgal_gcd.decompose(*t_junction, progress=stop_at_half)
    assert calls[-1] >= 0.5 and calls[-1] < 1.0


def test_an_exception_of_progress_stops_the_run_and_comes_out(t_junction):
    def broken(fraction):
        raise ZeroDivisionError("from progress")

    with pytest.raises(ZeroDivisionError, match="from progress"):
        cgal_gcd.decompose(*t_junction, progress=broken)


def test_the_gil_is_released_during_a_run(t_junction):
    counted = 0
    running = threading.Event()

    def count():
        nonlocal counted
        while running.is_set():
            counted += 1
            time.sleep(0.001)

    running.set()
    counter = threading.Thread(target=count)
    counter.start()
    start = time.perf_counter()
    cgal_gcd.decompose(*t_junction, samples=1500)
    elapsed = time.perf_counter() - start
    running.clear()
    counter.join()
    # with the GIL held, the counter would run only while progress is checked, ~10 times a second
    assert elapsed > 0.2 and counted > 0.3 * elapsed / 0.0012


SCRIPT = """
import sys, cgal_gcd
vertices, faces = cgal_gcd.read_mesh(sys.argv[1])
announced = False
def progress(fraction):
    global announced
    if not announced:
        print("started", flush=True)
        announced = True
try:
    cgal_gcd.decompose(vertices, faces, samples=6000, threads=1, progress=progress)
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


def test_ctrl_c_stops_a_run_with_keyboard_interrupt(data_dir):
    child = subprocess.Popen([sys.executable, "-c", SCRIPT, str(data_dir / "t_junction.off")],
                             stdout=subprocess.PIPE, text=True, env=os.environ)
    assert child.stdout.readline().strip() == "started"
    time.sleep(0.3)
    sent = time.perf_counter()
    child.send_signal(signal.SIGINT)
    output, _ = child.communicate(timeout=60)
    assert output.strip() == "interrupted"
    assert time.perf_counter() - sent < 2.0
