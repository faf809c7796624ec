#!/usr/bin/env python3
"""The Python package against C++ in the same run (docs/benchmarks.md, "python").

  /usr/bin/python3 bench/bench_python.py build/bench/bench_cga [--repetitions 5]

(with PYTHONPATH=build/python). Runs the C++ baselines of bench_cga first,
cga/transform_points_new_array/100000 ((N, 3) float64 -> new (N, 3), the loop
of Motor.apply_points) and cga/meet_sphere_sphere_one (one meet of two
spheres), then the same calls from Python: m.apply_points(x) on an (N, 3)
float64 array and cga.meet(s1, s2). Medians over the repetitions; prints the
ratios Python / C++ and the per-call overhead.

With horopter.sim and horopter.slam built, also the SLAM filter in two
threads: the corridor loop's first --slam-frames frames rendered once, then
two StereoSlam filters run one after the other and then at the same time in
two Python threads (process() releases the GIL); the ratio threaded / serial
(target <= 0.7 on two cores; 0.5 is perfect).
"""

import argparse
import json
import os
import platform
import threading
import time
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


def slam_threads(frames, reps):
    """Median over reps of (two filters in two threads) / (the two one after the other), wall clock."""
    import horopter.sim as sim
    import horopter.slam as slam
    scene = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "sim", "scenes",
                         "corridor_loop.json")
    world = sim.Simulator(scene)
    li, ri = world.stereo_pair
    seq = [world.render(i) for i in range(frames)]
    seq = [(f.time, f.images[li], f.images[ri], f.head_T_cameras[li], f.head_T_cameras[ri]) for f in seq]
    cal, start = world.stereo_calibration(), world.render(0).world_T_head

    def one():
        f, prev = slam.StereoSlam(cal, world_T_head=start), seq[0][0]
        for t, left, right, hl, hr in seq:
            f.process(left, right, t - prev, head_T_left=hl, head_T_right=hr)
            prev = t

    ratios = []
    for _ in range(reps):
        t0 = time.perf_counter()
        one()
        one()
        serial = time.perf_counter() - t0
        threads = [threading.Thread(target=one) for _ in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        ratios.append((time.perf_counter() - t0) / serial)
        print(f"  serial {serial:.2f} s, threaded {ratios[-1] * serial:.2f} s: {ratios[-1]:.2f}")
    return statistics.median(ratios)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bench_cga")
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--slam-frames", type=int, default=60)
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
    try:
        import horopter.slam  # noqa: F401
    except ImportError:
        return
    print(f"two StereoSlam filters on the corridor loop's first {a.slam_frames} frames, os.cpu_count() = {os.cpu_count()}:")
    r = slam_threads(a.slam_frames, a.repetitions)
    print(f"| two filters in two threads / one after the other (wall) | median {r:.2f} | target <= 0.7 |")


if __name__ == "__main__":
    main()
