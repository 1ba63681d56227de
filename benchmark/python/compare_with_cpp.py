"""The Python module against the C++ example decompose_mesh (#18): the labels of each model,
and the module's overhead on one model, over repeated runs that alternate between the two.

    PYTHONPATH=build/release/python python3 benchmark/python/compare_with_cpp.py \
        --example build/release/examples/Generalized_cylinder_decomposition/decompose_mesh \
        --psb ../shared/data/psb --models 1,21,41,61,81 --median 127 --repeats 5

Overhead, two ways, each the median over the repeats:
- in the process: the seconds of cgal_gcd.decompose() against the seconds the C++ call
  inside it reports (statistics["total_seconds"]): what the binding adds, its conversions;
- whole processes: `python3 SCRIPT` (interpreter start, numpy and cgal_gcd imports, read,
  decompose, labels written) against the example's process (read, decompose, labels and a
  coloured PLY written), and the share of that which only starts Python and imports.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy

import cgal_gcd

SCRIPT = """
import sys, time, numpy, cgal_gcd
start = time.perf_counter()
vertices, faces = cgal_gcd.read_mesh(sys.argv[1])
read = time.perf_counter()
result = cgal_gcd.decompose(vertices, faces)
done = time.perf_counter()
numpy.savetxt(sys.argv[2], result.labels, fmt="%d")
print(read - start, done - read, result.statistics["total_seconds"])
"""


def run_example(example, mesh, prefix):
    start = time.perf_counter()
    subprocess.run([example, mesh, prefix], check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def run_python(mesh, seg):
    start = time.perf_counter()
    output = subprocess.run([sys.executable, "-c", SCRIPT, mesh, seg], check=True, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    _, call, inside = map(float, output.stdout.split())
    return seconds, call, inside


def run_imports():
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import numpy, cgal_gcd"], check=True)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--example", required=True)
    parser.add_argument("--psb", required=True)
    parser.add_argument("--models", default="1,21,41,61,81")
    parser.add_argument("--median", default="127")
    parser.add_argument("--repeats", type=int, default=5)
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        for model in options.models.split(","):
            mesh = os.path.join(options.psb, "off", model + ".off")
            run_example(options.example, mesh, os.path.join(folder, "cpp"))
            cpp = numpy.loadtxt(os.path.join(folder, "cpp.seg"), dtype=numpy.int64)
            python = cgal_gcd.decompose(*cgal_gcd.read_mesh(mesh)).labels
            same = cpp.shape == python.shape and (cpp == python).all()
            print(f"labels {model}: {len(cpp)} faces, {len(set(cpp.tolist()))} parts, "
                  f"{'identical' if same else 'DIFFERENT'}", flush=True)
        mesh = os.path.join(options.psb, "off", options.median + ".off")
        example, process, call, inside, imports = [], [], [], [], []
        for _ in range(options.repeats):
            example.append(run_example(options.example, mesh, os.path.join(folder, "cpp")))
            seconds, call_seconds, inside_seconds = run_python(mesh, os.path.join(folder, "python.seg"))
            process.append(seconds)
            call.append(call_seconds)
            inside.append(inside_seconds)
            imports.append(run_imports())
        m = statistics.median
        print(f"model {options.median}, median of {options.repeats} alternating runs:")
        print(f"  in the process: decompose() {m(call):.4f} s, the C++ call inside it {m(inside):.4f} s, "
              f"overhead {100 * (m(call) / m(inside) - 1):.2f}%")
        print(f"  whole processes: python3 {m(process):.4f} s, the C++ example {m(example):.4f} s, "
              f"overhead {100 * (m(process) / m(example) - 1):.2f}%, of which {m(imports):.4f} s start the "
              f"interpreter and import numpy and cgal_gcd (python3 -c 'import numpy, cgal_gcd')")


if __name__ == "__main__":
    main()
