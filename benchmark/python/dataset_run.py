"""A data-set run of python3 -m cgal_gcd.batch, timed; with --kill-after N, one worker is
killed (SIGKILL) once N meshes are done, and the run's events are checked afterwards:
every mesh done exactly once, none lost (#18).

    PYTHONPATH=build/release/python python3 benchmark/python/dataset_run.py \
        --psb ../shared/data/psb --out /tmp/dask_run [--kill-after 95] [--workers 2]
"""

import argparse
import collections
import os
import signal
import subprocess
import sys
import time


def read_events(out):
    by_mesh = collections.defaultdict(list)
    path = os.path.join(out, ".cgal_gcd_batch", "events.log")
    if os.path.exists(path):
        with open(path) as log:
            for line in log:
                _, pid, event, name = line.split(" ", 3)
                by_mesh[name.strip()].append((event, int(pid)))
    return by_mesh


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--psb", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--kill-after", type=int, default=0)
    options = parser.parse_args()
    command = [sys.executable, "-m", "cgal_gcd.batch", os.path.join(options.psb, "off"), options.out,
               "--workers", str(options.workers), "--segmentations", os.path.join(options.psb, "seg"), "--quiet"]
    start = time.perf_counter()
    run = subprocess.Popen(command)
    victim = None
    while run.poll() is None:
        time.sleep(0.05)
        if not options.kill_after or victim:
            continue
        events = read_events(options.out)
        done = sum(1 for history in events.values() for event, _ in history if event == "done")
        running = [(name, history[-1][1]) for name, history in events.items() if history[-1][0] == "start"]
        if done >= options.kill_after and running:
            victim = running[0]
            os.kill(victim[1], signal.SIGKILL)
            print(f"killed worker {victim[1]} while it ran mesh {victim[0]}, after {done} meshes done", flush=True)
    seconds = time.perf_counter() - start
    print(f"batch exit code {run.returncode}, {seconds:.1f} s", flush=True)
    events = read_events(options.out)
    done_counts = collections.Counter(name for name, history in events.items() for event, _ in history
                                      if event == "done")
    starts = sum(1 for history in events.values() for event, _ in history if event == "start")
    records = sum(1 for name in events if os.path.exists(os.path.join(options.out, name + ".json")))
    print(f"meshes with events: {len(events)}; starts {starts}; done exactly once: "
          f"{sum(1 for c in done_counts.values() if c == 1)}; done more than once: "
          f"{sum(1 for c in done_counts.values() if c > 1)}; never done: {len(events) - len(done_counts)}; "
          f"records on disk: {records}")
    if victim:
        print(f"mesh {victim[0]}: {events[victim[0]]}")


if __name__ == "__main__":
    main()
