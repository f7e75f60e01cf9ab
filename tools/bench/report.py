#!/usr/bin/env python3
"""Renders figures of the README from a Google Benchmark JSON run (bench/results/*.json).

  report.py tables RESULT.json         Markdown tables of the per-frame figures (medians)
  report.py scaling RESULT.json PNG    log-log plot of ScaleScene (gnuplot) and the fitted
                                       exponents of time and pair tests against actor pairs
  report.py readers RESULT.json        reading time of each reader (bench/readers_bench.cpp)
                                       against input size N and the fitted exponent k, t ~ N^k

Times are the medians of the repetitions (CPU time); every ratio is within the one run.
"""
import json
import math
import os
import subprocess
import sys
import tempfile


def medians(path):
    with open(path) as f:
        doc = json.load(f)
    out = {}
    for b in doc["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b.get("time_unit", "ns")]
        out[name] = dict(b, us=b["cpu_time"] * scale)
    return doc["context"], out


def us(x):
    return f"{x:.3g} µs" if x < 100 else f"{x:.0f} µs"


def fit(points):
    """Least-squares slope and intercept of log y against log x."""
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return slope, my - slope * mx


def header(ctx):
    extra = ", ".join(f"{k}={ctx[k]}" for k in ("isa", "compiler", "simd") if k in ctx)
    return (f"{ctx.get('host_name', '?')}: {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, "
            f"{ctx.get('date', '')}; {extra}")


def tables(path):
    ctx, m = medians(path)
    print(f"<!-- rendered by tools/bench/report.py tables {os.path.basename(path)} -->")
    print(f"From `{os.path.basename(path)}` ({header(ctx)}):\n")
    rows = [("Pipeline18x8/analytic", "whole frame: trackers (adaptive window), backend update, minimum"),
            ("Pipeline18x8/analytic_bruteforce", "the same, all 144 pair tests"),
            ("PipelineTrackers/adaptive_window", "both trackers, adaptive-window rates"),
            ("PipelineTrackers/finite_difference", "both trackers, finite differences"),
            ("PipelineTrackers/adaptive_window_best_fit", "both trackers, best-fit windows"),
            ("ForwardKinematics/human18", "forward kinematics and capsules, 18-node human"),
            ("ForwardKinematics/pa10", "the same, PA-10"),
            ("Frame18x8/analytic", "one 18 × 8 frame, analytic"),
            ("Frame18x8/fcl_broadphase", "FCL broad phase, best usage (two passes, seed)"),
            ("Frame18x8/fcl_broadphase_onepass_noseed", "FCL broad phase as before"),
            ("Frame18x8/fcl", "FCL pairwise, two passes"),
            ("Frame18x8/fcl_onepass", "FCL pairwise, as before")]
    print("| benchmark | what | time | pair tests |")
    print("|---|---|---|---|")
    for name, what in rows:
        if name in m:
            tests = m[name].get("pair_tests")
            print(f"| `{name}` | {what} | {us(m[name]['us'])} | {'' if tests is None else f'{tests:.3g}'} |")
    tr, fd = m.get("PipelineTrackers/adaptive_window"), m.get("PipelineTrackers/finite_difference")
    if tr and fd:
        print(f"\nAdaptive-window / finite-difference trackers: {tr['us'] / fd['us']:.2f}×.")
    a = m.get("Frame18x8/analytic")
    for peer in ("Frame18x8/fcl_broadphase", "Frame18x8/fcl_broadphase_onepass_noseed", "Frame18x8/fcl"):
        if a and peer in m:
            print(f"{peer} / Frame18x8/analytic: {m[peer]['us'] / a['us']:.1f}×.")


def scaling(path, png):
    ctx, m = medians(path)
    series = {}
    for name, b in m.items():
        if name.startswith("ScaleScene/"):
            _, backend, n = name.split("/")
            series.setdefault(backend, []).append((b["actor_pairs"], b["us"], b["pair_tests"]))
    with tempfile.TemporaryDirectory() as tmp:
        plots, fits = [], []
        colours = {"analytic": "#1f77b4", "analytic_bruteforce": "#2ca02c", "fcl_broadphase": "#d62728"}
        for backend, colour in colours.items():
            pts = sorted(series.get(backend, []))
            if len(pts) < 2:
                continue
            data = os.path.join(tmp, backend + ".dat")
            with open(data, "w") as f:
                for p in pts:
                    f.write(f"{p[0]} {p[1]} {p[2]}\n")
            kt, _ = fit([(p[0], p[1]) for p in pts])
            kp, _ = fit([(p[0], p[2]) for p in pts])
            big = [p for p in pts if p[0] >= 25]  # 5×5 and up: past the per-actor overheads
            kt_big = fit([(p[0], p[1]) for p in big])[0] if len(big) >= 2 else float("nan")
            kp_big = fit([(p[0], p[2]) for p in big])[0] if len(big) >= 2 else float("nan")
            fits.append((backend, kt, kp, kt_big, kp_big))
            label = backend.replace("_", " ")
            plots.append(f"'{data}' using 1:2 axes x1y1 with linespoints linecolor rgb '{colour}' pointtype 7 title '{label}: time (exponent {kt:.2f})'")
            plots.append(f"'{data}' using 1:3 axes x1y2 with linespoints linecolor rgb '{colour}' dashtype 2 pointtype 6 title '{label}: pair tests, right axis ({kp:.2f})'")
        script = f"""
set terminal pngcairo size 960,540 enhanced font 'sans,10'
set output '{png}'
set logscale xy2
set logscale y
set grid
set xlabel 'actor pairs (humans × arms)'
set ylabel 'time per frame (µs, CPU, median)'
set y2label 'pair tests per frame'
set y2tics
set key top left
set title 'ScaleScene 1×1 … 20×20 ({ctx.get("isa", "?")}, {ctx.get("compiler", "?")})'
plot {', '.join(plots)}
"""
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
    print("| backend | time exponent, 1–400 pairs | 25–400 pairs | pair-test exponent, 1–400 | 25–400 |")
    print("|---|---|---|---|---|")
    for backend, kt, kp, kt_big, kp_big in fits:
        print(f"| {backend} | {kt:.2f} | {kt_big:.2f} | {kp:.2f} | {kp_big:.2f} |")


READERS = {"BvhJoints": "BVH, a chain of N joints (one frame)",
           "BvhFrames": "BVH, 21 joints, N frames",
           "UrdfLinks": "URDF, a chain of N links",
           "ModelYamlNodes": "model YAML, a chain of N nodes",
           "ScenarioWaypoints": "scenario YAML, N waypoints"}


def reader_points(m, family):
    """(N, median µs) of a reader family's benchmarks (FAMILY/N), by N."""
    return sorted((int(name.split("/")[1]), b["us"]) for name, b in m.items()
                  if name.split("/")[0] == family and name.count("/") == 1 and name.split("/")[1].isdigit())


def readers(path):
    ctx, m = medians(path)
    print(f"<!-- rendered by tools/bench/report.py readers {os.path.basename(path)} -->")
    print(f"From `{os.path.basename(path)}` ({header(ctx)}):\n")
    print("| reader | input | N = 10 | N = 10⁴ | exponent k, N = 10…10⁴ | k, N = 10³…10⁴ |")
    print("|---|---|---|---|---|---|")
    for family, what in READERS.items():
        pts = reader_points(m, family)
        if len(pts) < 2:
            continue
        k = fit(pts)[0]
        big = [p for p in pts if p[0] >= 1000]
        k_big = fit(big)[0] if len(big) >= 2 else float("nan")
        print(f"| `{family}` | {what} | {us(pts[0][1])} | {us(pts[-1][1])} | {k:.2f} | {k_big:.2f} |")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "tables":
        tables(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "readers":
        readers(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "scaling":
        scaling(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
