#!/usr/bin/env python3
"""The Python module against the C++ benchmarks, in one run on one machine:

- batch clearance: ProximityService.clearance over N = 4096 distinct PA-10 configurations
  (distances only, as the C++ ClearanceBatch256/pa10_vs_human/analytic, and with every detail)
  against ClearanceBatch256 (the same scene, 256 per C++ call), per configuration;
- vectorised distance over 16 384 random capsule pairs: with witnesses (the exact routine)
  against PairDistance/analytic_scalar, and witnesses=False (the SIMD kernel) against
  PairDistance/analytic.

    PYTHONPATH=build/lib/python python3 bench/python_bench.py [--bench build/bench/hriprox_bench]
        [--json bench/results/python-DATE.json]

Times are CPU seconds of this process (time.process_time) around each call, medians over
--repetitions; the C++ side is Google Benchmark's CPU time (median of 3 repetitions). C++ and
Python take turns for --rounds rounds and each side's median over the rounds is reported, so a
change of the machine's load during the run falls on both."""

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tools" / "examples"))
import hriprox  # noqa: E402
from pa10_human_scene import make_scene  # noqa: E402

CPP = {
    "clearance": "ClearanceBatch256/pa10_vs_human/analytic",
    "distance": "PairDistance/analytic_scalar",
    "distance_kernel": "PairDistance/analytic",
}


def isa():
    flags = Path("/proc/cpuinfo").read_text() if Path("/proc/cpuinfo").exists() else ""
    return "AVX-512" if " avx512f" in flags else "AVX2" if " avx2" in flags else "SSE2"


def cpu_model():
    for line in Path("/proc/cpuinfo").read_text().splitlines() if Path("/proc/cpuinfo").exists() else []:
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor()


def cpp_benchmarks(binary):
    """Items per second (median CPU time of 3 repetitions) of the C++ benchmarks in CPP."""
    names = "|".join(CPP.values())
    done = subprocess.run([binary, f"--benchmark_filter=^({names})$", "--benchmark_repetitions=3",
                           "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
                          capture_output=True, text=True, check=True)
    out = {}
    for b in json.loads(done.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            out[b["run_name"]] = b["items_per_second"]
    missing = [n for n in CPP.values() if n not in out]
    if missing:
        sys.exit(f"python_bench: {binary} has no benchmark {', '.join(missing)}")
    return out


def per_item(call, items, repetitions):
    """Median CPU seconds per item of call() over repetitions (after one warm-up call)."""
    call()
    times = []
    for _ in range(repetitions):
        t0 = time.process_time()
        call()
        times.append((time.process_time() - t0) / items)
    return float(np.median(times))


def python_side(repetitions):
    """Seconds per item of the four Python calls, in the order of the rows in main()."""
    service, robot, arm, _ = make_scene("analytic")
    rng = np.random.default_rng(2024)
    q = rng.uniform(arm.lower, arm.upper, (4096, arm.dof))  # 4096 distinct configurations
    clear_fast = per_item(lambda: service.clearance(robot, q, details=False), len(q), repetitions)
    clear_full = per_item(lambda: service.clearance(robot, q), len(q), repetitions)

    n = 1 << 14  # as PairDistance: 16 384 distinct pairs, points in a 1 m cube, radii 0..0.1 m
    a, b, c, d = (rng.uniform(-0.5, 0.5, (n, 3)) for _ in range(4))
    ra, rb = rng.uniform(0, 0.1, n), rng.uniform(0, 0.1, n)
    dist_full = per_item(lambda: hriprox.distance(a, b, ra, c, d, rb), n, repetitions)
    dist_fast = per_item(lambda: hriprox.distance(a, b, ra, c, d, rb, witnesses=False), n, repetitions)
    return clear_fast, clear_full, dist_full, dist_fast


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--bench", default=str(REPO / "build" / "bench" / "hriprox_bench"), help="hriprox_bench binary")
    p.add_argument("--json", help="write the results to this file")
    p.add_argument("--repetitions", type=int, default=15)
    p.add_argument("--rounds", type=int, default=3)
    args = p.parse_args()

    rounds = [(cpp_benchmarks(args.bench), python_side(args.repetitions)) for _ in range(args.rounds)]
    cpp = {name: float(np.median([r[0][name] for r in rounds])) for name in CPP.values()}
    clear_fast, clear_full, dist_full, dist_fast = (float(np.median([r[1][k] for r in rounds])) for k in range(4))

    rows = [
        ("clearance, distances only (N = 4096)", clear_fast, CPP["clearance"]),
        ("clearance, all details (N = 4096)", clear_full, CPP["clearance"]),
        ("distance with witnesses (N = 16384)", dist_full, CPP["distance"]),
        ("distance, witnesses=False (N = 16384)", dist_fast, CPP["distance_kernel"]),
    ]
    result = {
        "date": datetime.date.today().isoformat(),
        "cpu": cpu_model(),
        "isa": isa(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "units": "seconds per item (CPU time); ratio = Python throughput / C++ throughput",
        "rounds": args.rounds,
        "load_average": list(os.getloadavg()),
        "results": [],
    }
    print(f"{result['cpu']} ({result['isa']}), Python {result['python']}, numpy {result['numpy']}")
    print(f"{'Python call':42} {'per item':>10}   {'C++ benchmark':44} {'per item':>10}   ratio")
    for label, seconds, name in rows:
        cpp_seconds = 1.0 / cpp[name]
        ratio = cpp_seconds / seconds
        print(f"{label:42} {seconds * 1e9:8.1f} ns   {name:44} {cpp_seconds * 1e9:8.1f} ns   {ratio:.2f}")
        result["results"].append({"python": label, "python_s": seconds, "cpp": name, "cpp_s": cpp_seconds,
                                  "ratio": ratio})
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
