"""python3 -m cgal_gcd.batch on a LocalCluster: results, failures, resuming, and a worker
killed in the middle of a run."""

import collections
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy
import pytest

import cgal_gcd


def batch(*arguments, **options):
    return subprocess.run([sys.executable, "-m", "cgal_gcd.batch", *map(str, arguments)], env=os.environ,
                          capture_output=True, text=True, timeout=300, **options)


def events(out):
    """{mesh: [(event, pid), ...]} of OUT's events.log, in order."""
    by_mesh = collections.defaultdict(list)
    for line in (out / ".cgal_gcd_batch" / "events.log").read_text().splitlines():
        _, pid, event, name = line.split(" ", 3)
        by_mesh[name].append((event, int(pid)))
    return by_mesh


def copies_running(tmp_path, data_dir, count):
    """A batch started in the background on `count` copies of the T junction (2,500 samples
    each, about a second on one core), and its output folder."""
    meshes = tmp_path / "meshes"
    meshes.mkdir()
    for i in range(count):
        shutil.copy(data_dir / "t_junction.off", meshes / f"copy{i}.off")
    out = tmp_path / "out"
    run = subprocess.Popen([sys.executable, "-m", "cgal_gcd.batch", str(meshes), str(out), "--workers", "2",
                            "--samples", "2500"], env=os.environ, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True)
    return run, meshes, out


@pytest.fixture
def folders(tmp_path, data_dir, ground_truth):
    meshes = tmp_path / "meshes"
    (meshes / "tubes").mkdir(parents=True)
    shutil.copy(data_dir / "t_junction.off", meshes)
    shutil.copy(data_dir / "elbow.off", meshes / "tubes")
    (meshes / "broken.off").write_text("OFF\n3 1 0\n0 0 0\n")
    segmentations = tmp_path / "seg" / "t_junction"
    segmentations.mkdir(parents=True)
    numpy.savetxt(segmentations / "t_junction_0.seg", ground_truth, fmt="%d")
    return meshes, tmp_path / "seg", tmp_path / "out"


def test_a_batch_writes_each_mesh_reports_failures_and_resumes(folders, t_junction_decomposition):
    meshes, segmentations, out = folders
    first = batch(meshes, out, "--workers", 2, "--segmentations", segmentations)
    assert first.returncode == 1, first.stderr
    assert "failed: broken: ValueError" in first.stderr
    numpy.testing.assert_array_equal(numpy.loadtxt(out / "t_junction.seg", dtype=numpy.int64),
                                     t_junction_decomposition.labels)
    record = json.loads((out / "t_junction.json").read_text())
    assert record["parts"] == 2 and record["faces"] == len(t_junction_decomposition.labels)
    assert record["metrics"]["rand_index_error"] < 0.03 and record["metrics"]["references"] == 1
    assert (out / "tubes" / "elbow.seg").exists() and "metrics" not in json.loads((out / "tubes" / "elbow.json").read_text())
    manifest = (out / "manifest.csv").read_text().splitlines()
    assert manifest[0].startswith("name,status") and len(manifest) == 4
    assert "broken,not done" in manifest[1] and manifest[2].startswith("t_junction,done,")
    assert not list(out.rglob("*.tmp*"))

    modified = (out / "t_junction.json").stat().st_mtime_ns
    second = batch(meshes, out, "--workers", 2)
    assert second.returncode == 1 and "3 meshes, 2 done before, 1 to run" in second.stdout
    assert (out / "t_junction.json").stat().st_mtime_ns == modified
    assert [e for e, _ in events(out)["t_junction"]] == ["start", "done"]


def test_a_killed_worker_loses_no_mesh_and_runs_none_twice(tmp_path, data_dir):
    run, _, out = copies_running(tmp_path, data_dir, 8)
    victim = None
    deadline = time.time() + 240
    while victim is None and time.time() < deadline:
        time.sleep(0.05)
        log = out / ".cgal_gcd_batch" / "events.log"
        if not log.exists():
            continue
        seen = events(out)
        if not any(event == "done" for history in seen.values() for event, _ in history):
            continue
        running = [(name, history[-1][1]) for name, history in seen.items() if history[-1][0] == "start"]
        if running:
            victim = running[0]
            os.kill(victim[1], signal.SIGKILL)
    assert victim is not None, "no task was seen running after a first one finished"
    stdout, stderr = run.communicate(timeout=300)
    assert run.returncode == 0, stderr
    assert "8 of 8 done, 0 failed" in stdout
    seen = events(out)
    assert sorted(seen) == [f"copy{i}" for i in range(8)]
    for name, history in seen.items():
        assert [event for event, _ in history].count("done") == 1, (name, history)
    killed_name, killed_pid = victim
    assert seen[killed_name][0] == ("start", killed_pid)
    assert seen[killed_name][-1][0] == "done" and seen[killed_name][-1][1] != killed_pid
    labels = [numpy.loadtxt(out / f"copy{i}.seg", dtype=numpy.int64) for i in range(8)]
    assert all((l == labels[0]).all() for l in labels)


def test_ctrl_c_stops_a_batch_that_the_same_command_finishes(tmp_path, data_dir):
    run, meshes, out = copies_running(tmp_path, data_dir, 4)
    log = out / ".cgal_gcd_batch" / "events.log"
    deadline = time.time() + 120
    while not (log.exists() and "start" in log.read_text()) and time.time() < deadline:
        time.sleep(0.05)
    run.send_signal(signal.SIGINT)
    _, stderr = run.communicate(timeout=60)
    assert run.returncode == 130 and "interrupted" in stderr
    finished = batch(meshes, out, "--workers", 2, "--samples", 2500)
    assert finished.returncode == 0 and "4 of 4 done, 0 failed" in finished.stdout
    assert all(history[-1][0] == "done" for history in events(out).values())
