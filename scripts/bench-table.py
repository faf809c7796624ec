#!/usr/bin/env python3
"""Turn Google Benchmark JSON into docs/benchmarks.md rows with same-run ratios.

  build/bench/bench_cga --benchmark_repetitions=7 --benchmark_report_aggregates_only=true \
      --benchmark_format=json > cga.json
  python3 scripts/bench-table.py cga.json --pair cga/motor_compose=baseline/quat_translation_compose ...

Each op is paired with its baseline: by --pair A=B, else by the same name
after the first '/' (binocular/x with baseline/x). The median of the CPU time
per iteration is divided by the items per iteration when the benchmark sets
items_processed, so the column is time per operation. Standard library only.
"""
import argparse
import datetime
import json
import platform
import sys


def median_times(data):
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median" and b.get("run_type") == "aggregate":
            continue
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        t = b["cpu_time"]
        unit = b.get("time_unit", "ns")
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[unit]
        t_ns = t * scale
        ips = b.get("items_per_second")
        if ips:
            t_ns = 1e9 / ips
        out[name] = t_ns
    return out


def fmt(ns):
    if ns >= 1e6:
        return f"{ns / 1e6:.3g} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.3g} µs"
    return f"{ns:.3g} ns"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("json")
    ap.add_argument("--pair", action="append", default=[], help="op=baseline")
    ap.add_argument("--flags", default="-O3 -DNDEBUG -march=native (g++ 12, Release)")
    a = ap.parse_args()
    with open(a.json) as f:
        data = json.load(f)
    t = median_times(data)
    cpu = data.get("context", {}).get("cpu_scaling_enabled", "")
    host = f"{platform.processor() or platform.machine()}, {data.get('context', {}).get('num_cpus', '?')} cores"
    pairs = dict(p.split("=", 1) for p in a.pair)
    date = datetime.date.today().isoformat()
    for name in t:
        if name.startswith("baseline/"):
            continue
        base = pairs.get(name)
        if base is None:
            cand = "baseline/" + name.split("/", 1)[1]
            base = cand if cand in t else None
        if base and base in t:
            print(f"| {name} | {fmt(t[name])} | {base} {fmt(t[base])} | {t[name] / t[base]:.2f} | {host} | {a.flags} | {date} |")
        else:
            print(f"| {name} | {fmt(t[name])} | — | — | {host} | {a.flags} | {date} |")
    for name in t:
        if name.startswith("baseline/") and name not in pairs.values() and not any(
                n.split("/", 1)[1] == name.split("/", 1)[1] for n in t if not n.startswith("baseline/")):
            print(f"| {name} | {fmt(t[name])} | (context) | — | {host} | {a.flags} | {date} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
