#!/usr/bin/env python3
"""How the frame time grows: plots the BM_Scale* benchmarks of a Google Benchmark JSON file.

Usage: plot_scaling.py BENCH_JSON OUT_PNG

Each panel is one sweep (see bench/tracker_benchmark.cc): a tracked frame against the
number of image Gaussians (via the quadtree threshold c, and via a 640x480 input), against
the iterations, and 10 iterations against the number of model Gaussians. Times are the
benchmark's CPU time per frame, medians when the file holds repetitions.
"""
import json
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PANELS = [  # family, x counter, x label, title
    ("BM_ScaleQuadtreeC", "image_gaussians", "image Gaussians", "quadtree threshold c (5-80 mm)"),
    ("BM_ScaleResolution", "image_gaussians", "image Gaussians", "input 320x240 and 640x480"),
    ("BM_ScaleIterations", "iterations", "iterations per frame", "iterations (1-40)"),
    ("BM_ScaleModelGaussians", "model_gaussians", "model Gaussians",
     "model Gaussians, 10 iterations (optimisation only)"),
]


def load(path):
    with open(path) as f:
        data = json.load(f)
    runs = defaultdict(list)  # (family, name) -> [(x, cpu_us)]
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        family = b["name"].split("/")[0]
        unit = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b.get("time_unit", "ns")]
        runs[(family, b["name"])].append((b, b["cpu_time"] * unit))
    points = defaultdict(list)  # family -> [(x, median cpu_us)]
    for (family, _), rows in runs.items():
        for fam, counter, _, _ in PANELS:
            if fam == family and counter in rows[0][0]:
                x = statistics.median(r[0][counter] for r in rows)
                points[family].append((x, statistics.median(r[1] for r in rows)))
    return data.get("context", {}), points


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    context, points = load(sys.argv[1])
    if not points:
        sys.exit(f"{sys.argv[1]}: no BM_Scale* benchmarks found")
    fig, axes = plt.subplots(1, len(PANELS), figsize=(4.2 * len(PANELS), 3.6))
    for ax, (family, _, xlabel, title) in zip(axes, PANELS):
        pts = sorted(points.get(family, []))
        if pts:
            xs, ys = zip(*pts)
            ax.plot(xs, [y / 1000 for y in ys], "o-")
            # Linear reference through the last point: growth in proportion to x.
            ax.plot([0, xs[-1]], [0, ys[-1] / 1000], ":", color="grey", label="proportional")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("ms per frame (CPU)")
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    host = context.get("host_name", "")
    fig.suptitle(f"handtrack: frame time against problem size (one core, {host} {context.get('date', '')})",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
    print(f"wrote {sys.argv[2]}")


if __name__ == "__main__":
    main()
