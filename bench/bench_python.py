#!/usr/bin/env python3
"""The Python package against C++ in the same run (docs/benchmarks.md, "python").

  /usr/bin/python3 bench/bench_python.py build/bench/bench_cga [--repetitions 5]

(with PYTHONPATH=build/python). Runs the C++ baselines of bench_cga first,
cga/transform_points_new_array/100000 ((N, 3) float64 -> new (N, 3), the loop
of Motor.apply_points) and cga/meet_sphere_sphere_one (one meet of two
spheres), then the same calls from Python: m.apply_points(x) on an (N, 3)
float64 array and cga.meet(s1, s2). Medians over the repetitions; prints the
ratios Python / C++ and the per-call overhead.
"""

import argparse
import json
import platform
import statistics
import subprocess
import timeit

import numpy as np

import horopter.cga as cga


def cxx_medians(exe, reps):
    out = subprocess.run(
        [exe, "--benchmark_filter=cga/(transform_points_new_array|meet_sphere_sphere_one)",
         f"--benchmark_repetitions={reps}", "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    res = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            unit = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
            res[b["run_name"]] = b["cpu_time"] * unit
    return res


def py_median(stmt, reps, number):
    return statistics.median(min(timeit.repeat(stmt, number=number, repeat=3)) / number * 1e9 for _ in range(reps))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bench_cga")
    ap.add_argument("--repetitions", type=int, default=5)
    a = ap.parse_args()
    cxx = cxx_medians(a.bench_cga, a.repetitions)
    n = 100_000
    x = np.sin(0.37 * np.arange(3 * n)).reshape(n, 3) * 100.0
    m = cga.motor(cga.rotor([0.3, -1.0, 0.2], 0.7), [1.0, 2.0, 3.0])
    s1, s2 = cga.sphere([0.1, 0.2, 0.3], 1.0), cga.sphere([1.0, 0.5, -0.2], 1.3)
    batch = py_median(lambda: m.apply_points(x), a.repetitions, 20)
    one = py_median(lambda: cga.meet(s1, s2), a.repetitions, 20000)
    cb, co = cxx["cga/transform_points_new_array/100000"], cxx["cga/meet_sphere_sphere_one"]
    print(f"CPU: {platform.processor() or platform.machine()}, Python {platform.python_version()}, NumPy {np.__version__}")
    print("| call | Python (ns) | C++ (ns) | ratio Python / C++ | target |")
    print("|---|---|---|---|---|")
    print(f"| Motor.apply_points, (1e5, 3) float64 -> new (1e5, 3) | {batch:.0f} | {cb:.0f} | {batch / cb:.2f} | <= 2 |")
    print(f"| meet(Sphere, Sphere), one call | {one:.0f} | {co:.1f} | {one / co:.0f} | overhead {one - co:.0f} ns/call |")


if __name__ == "__main__":
    main()
