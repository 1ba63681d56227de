"""Decomposes every mesh of a folder on a Dask cluster, one task per mesh.

    python3 -m cgal_gcd.batch DIR OUT [--scheduler ADDRESS] [--workers N]
                              [--segmentations SEG] [decomposition options]

Without ``--scheduler``, a LocalCluster of ``--workers`` processes (default: one per core)
with one thread each runs the tasks; with it, the cluster at ADDRESS, whose workers must
import cgal_gcd. For each mesh ``DIR/a/b.off`` it writes ``OUT/a/b.seg`` (the part of each
face, a line each, the Princeton Segmentation Benchmark's format) and then
``OUT/a/b.json`` (what the run gave: faces, parts, seconds, statistics, and the metrics),
each to a temporary name renamed into place, so a reader never sees half a file.

A mesh counts as done once its JSON record exists: a run that is stopped, or whose worker
dies, is started again with the same command, and does only what is left. A worker that
dies takes its task with it; Dask runs the task again on another worker (up to
``distributed.scheduler.allowed-failures`` times, then it is reported failed). A task
whose record is there when it starts (its first attempt finished but was not reported)
does nothing. Every task's start and end is appended to ``OUT/.cgal_gcd_batch/events.log``.

With ``--segmentations SEG`` (the benchmark's layout: ``SEG/<stem>/*.seg``, ``<stem>`` the
mesh's file name without its extension), each
record holds the benchmark's metrics against those segmentations, and the summary their
means. ``OUT/manifest.csv`` and ``OUT/summary.json`` are written at the end, over every
mesh done so far. Exit code: 0 when every mesh is done, 1 when some failed (each is
printed with its mesh and reason), 2 for a usage error, 130 when interrupted (Ctrl-C).
"""

import argparse
import csv
import io
import json
import math
import os
import sys
import time

MESH_EXTENSIONS = (".off", ".obj", ".ply", ".stl", ".ts")
STATE_FOLDER = ".cgal_gcd_batch"


def _write_atomically(path, text):
    """Writes ``text`` to a temporary file beside ``path``, then renames it to ``path``."""
    temporary = f"{path}.tmp{os.getpid()}"
    with open(temporary, "w", encoding="utf-8") as out:
        out.write(text)
        out.flush()
        os.fsync(out.fileno())
    os.replace(temporary, path)


def _log_event(out, event, name):
    # one short line appended with O_APPEND: lines of concurrent workers do not interleave
    line = f"{time.time():.3f} {os.getpid()} {event} {name}\n".encode()
    descriptor = os.open(os.path.join(out, STATE_FOLDER, "events.log"),
                         os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        os.write(descriptor, line)
    finally:
        os.close(descriptor)


def _references(segmentations, name):
    import numpy

    folder = os.path.join(segmentations, os.path.basename(name))
    if not os.path.isdir(folder):
        return []
    return [numpy.loadtxt(os.path.join(folder, f), dtype=numpy.int64, ndmin=1)
            for f in sorted(os.listdir(folder)) if f.endswith(".seg")]


def run_mesh(task):
    """Decomposes one mesh and writes its results; runs on a worker. Returns its record,
    or ``{"name", "error"}`` for a mesh the package refuses."""
    import cgal_gcd

    name, path, out, options, segmentations = task
    record_path = os.path.join(out, name + ".json")
    if os.path.exists(record_path):
        with open(record_path, encoding="utf-8") as record_file:
            return json.load(record_file)
    _log_event(out, "start", name)
    os.makedirs(os.path.dirname(record_path) or ".", exist_ok=True)
    start = time.perf_counter()
    try:
        vertices, faces = cgal_gcd.read_mesh(path)
        result = cgal_gcd.decompose(vertices, faces, **options)
    except (ValueError, RuntimeError, OSError) as error:
        _log_event(out, "failed", name)
        return {"name": name, "error": f"{type(error).__name__}: {error}"}
    seconds = time.perf_counter() - start
    labels = result.labels
    _write_atomically(os.path.join(out, name + ".seg"), "\n".join(map(str, labels.tolist())) + "\n")
    record = {"name": name, "mesh": path, "faces": int(len(faces)), "parts": len(result),
              "seconds": seconds, "statistics": result.statistics, "worker_pid": os.getpid()}
    if segmentations:
        humans = _references(segmentations, name)
        if humans:
            metrics = cgal_gcd.segmentation_metrics(vertices, faces, labels, humans)
            record["metrics"] = {k: (None if isinstance(v, float) and math.isnan(v) else v)
                                 for k, v in metrics.items()}
    _write_atomically(record_path, json.dumps(record, indent=1) + "\n")
    _log_event(out, "done", name)
    return record


def find_meshes(folder):
    """(name, path) of every mesh under ``folder``, by name; a name is the path relative to
    the folder without its extension."""
    meshes = {}
    for root, directories, files in os.walk(folder):
        directories.sort()
        for file in sorted(files):
            stem, extension = os.path.splitext(file)
            if extension.lower() not in MESH_EXTENSIONS:
                continue
            path = os.path.join(root, file)
            name = os.path.relpath(os.path.join(root, stem), folder)
            if name in meshes:
                raise SystemExit(f"cgal_gcd.batch: {meshes[name]} and {path} would write the same results")
            meshes[name] = path
    return sorted(meshes.items(), key=lambda item: _natural_key(item[0]))


def _natural_key(name):
    import re

    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", name)]


def _finished_record(out, name):
    try:
        with open(os.path.join(out, name + ".json"), encoding="utf-8") as record_file:
            record = json.load(record_file)
        return record if "parts" in record else None
    except (OSError, ValueError):
        return None


def write_manifest(out, meshes):
    """OUT/manifest.csv, a line per mesh, and OUT/summary.json, over the records there."""
    records = [_finished_record(out, name) for name, _ in meshes]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    metric_names = ["rand_index_error", "hamming", "missing_rate", "false_alarm_rate", "gce", "lce",
                    "cut_discrepancy"]
    writer.writerow(["name", "status", "faces", "parts", "seconds"] + metric_names)
    sums = {m: [] for m in metric_names}
    for (name, _), record in zip(meshes, records):
        if record is None:
            writer.writerow([name, "not done", "", "", ""] + [""] * len(metric_names))
            continue
        metrics = record.get("metrics", {})
        writer.writerow([name, "done", record["faces"], record["parts"], f"{record['seconds']:.3f}"]
                        + ["" if metrics.get(m) is None else f"{metrics[m]:.6f}" for m in metric_names])
        for m in metric_names:
            if metrics.get(m) is not None:
                sums[m].append(metrics[m])
    _write_atomically(os.path.join(out, "manifest.csv"), buffer.getvalue())
    done = [r for r in records if r is not None]
    summary = {"meshes": len(meshes), "done": len(done),
               "seconds": sum(r["seconds"] for r in done),
               "means": {m: sum(v) / len(v) for m, v in sums.items() if v}}
    _write_atomically(os.path.join(out, "summary.json"), json.dumps(summary, indent=1) + "\n")
    return summary


def _parse(arguments):
    parser = argparse.ArgumentParser(prog="python3 -m cgal_gcd.batch",
                                     description="Decomposes every mesh of DIR on a Dask cluster, one task per mesh.")
    parser.add_argument("input", metavar="DIR", help="the folder of meshes (.off, .obj, .ply, .stl, .ts), searched recursively")
    parser.add_argument("output", metavar="OUT", help="the folder of the results")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler (default: a LocalCluster)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="the LocalCluster's worker processes (default: one per core)")
    parser.add_argument("--segmentations", metavar="SEG",
                        help="reference segmentations, SEG/<stem>/*.seg: adds the benchmark's metrics")
    parser.add_argument("--samples", type=int, default=500, help="|Omega| (default 500)")
    parser.add_argument("--seed", type=int, default=1, help="the samples' seed (default 1)")
    parser.add_argument("--tau", type=float, default=0.15, help="the cylindricity threshold (default 0.15)")
    parser.add_argument("--overlapping", action="store_true", help="the overlapping cover")
    parser.add_argument("--threads", type=int, default=1,
                        help="threads of each decomposition (default 1: a worker's core)")
    parser.add_argument("--quiet", action="store_true", help="print only failures and the summary")
    options = parser.parse_args(arguments)
    if not os.path.isdir(options.input):
        parser.error(f"{options.input} is not a folder")
    if options.workers < 1 or options.threads < 1:
        parser.error("--workers and --threads must be at least 1")
    return options


def _client(options):
    from distributed import Client, LocalCluster

    if options.scheduler:
        return Client(options.scheduler), None
    cluster = LocalCluster(n_workers=options.workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster), cluster


def run(options):
    """Runs the batch of ``options``; returns the number of meshes that failed."""
    from distributed import as_completed

    meshes = find_meshes(options.input)
    out = options.output
    os.makedirs(os.path.join(out, STATE_FOLDER), exist_ok=True)
    decomposition = {"samples": options.samples, "seed": options.seed, "tau": options.tau,
                     "overlapping": options.overlapping, "threads": options.threads}
    left = [(name, path) for name, path in meshes if _finished_record(out, name) is None]
    print(f"cgal_gcd.batch: {len(meshes)} meshes, {len(meshes) - len(left)} done before, {len(left)} to run",
          flush=True)
    failures = []
    if left:
        client, cluster = _client(options)
        try:
            tasks = [(name, os.path.abspath(path), os.path.abspath(out), decomposition,
                      options.segmentations and os.path.abspath(options.segmentations)) for name, path in left]
            futures = client.map(run_mesh, tasks, key=[f"cgal_gcd-{name}" for name, _ in left], pure=False)
            for count, future in enumerate(as_completed(futures), 1):
                name = future.key[len("cgal_gcd-"):]
                try:
                    record = future.result()
                except Exception as error:  # the worker died on it too often, or the task broke
                    record = {"name": name, "error": f"{type(error).__name__}: {error}"}
                if "error" in record:
                    failures.append(record)
                    print(f"failed: {record['name']}: {record['error']}", file=sys.stderr, flush=True)
                elif not options.quiet:
                    print(f"[{count}/{len(left)}] {name}: {record['parts']} parts, {record['seconds']:.2f} s",
                          flush=True)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    summary = write_manifest(out, meshes)
    means = ", ".join(f"{k} {v:.4f}" for k, v in summary["means"].items())
    print(f"cgal_gcd.batch: {summary['done']} of {summary['meshes']} done, {len(failures)} failed"
          + (f"; means: {means}" if means else ""), flush=True)
    return len(failures)


def main(arguments=None):
    options = _parse(sys.argv[1:] if arguments is None else arguments)
    try:
        return 1 if run(options) else 0
    except KeyboardInterrupt:
        print("cgal_gcd.batch: interrupted; the same command goes on where this run stopped", file=sys.stderr)
        return 130


if __name__ == "__main__":
    # the tasks' functions must be pickled as cgal_gcd.batch's, which the workers import,
    # not as __main__'s
    from cgal_gcd import batch

    sys.exit(batch.main())
