#!/usr/bin/env python3
"""How far the figures of `handtrack track` on a recording move when its depth moves by far
less than any sensor's noise (`make real-sequences`; `make sensitivity` does the same for
the labelled synthetic sets): per sequence, each figure of the plain run beside the mean,
lowest and highest over runs whose depth was jittered (`preprocess.jitter_mm`, one run per
`preprocess.jitter_seed`). One run of a real sequence is one sample of a chaotic figure: a
difference between two trackers inside that spread is not theirs.

Usage: track_spread.py PLAIN_OUT JITTERED_OUT [JITTERED_OUT ...] --out FILE
  Each OUT: a `handtrack track` output folder (its diagnostics.csv). The figures: frames
  re-initialised, the silhouette IoU's median, and with hand masks the mask IoU's median
  and share of frames >= 0.3, with object masks the visible mask IoU's median and share
  >= 0.6 (the report's and tests/real_sequences_test.cc's). Writes a markdown table to FILE
  and FILE with .json for .md; a missing file or column is an error naming it (exit 1)."""

import argparse
import csv
import json
import os
import statistics
import sys


def fail(message):
    sys.exit(f"track_spread.py: {message}")


def figures(folder):
    """Per sequence: figure name -> value, of one run."""
    path = os.path.join(folder, "diagnostics.csv")
    if not os.path.isfile(path):
        fail(f"{path} does not exist (not a `handtrack track` output?)")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(f"{path} has no rows")
    for column in ("sequence", "reinitialised", "silhouette_iou", "mask_iou", "visible_mask_iou"):
        if column not in rows[0]:
            fail(f"{path} has no column {column}")
    out = {}
    for name in dict.fromkeys(r["sequence"] for r in rows):
        seq = [r for r in rows if r["sequence"] == name]
        f = {"re-initialised frames": sum(r["reinitialised"] == "1" for r in seq),
             "IoU median": statistics.median(float(r["silhouette_iou"]) for r in seq)}
        for column, label, good in (("mask_iou", "mask IoU", 0.3),
                                    ("visible_mask_iou", "visible mask IoU", 0.6)):
            values = [float(r[column]) for r in seq if r[column] != ""]
            if values:
                f[f"{label} median"] = statistics.median(values)
                f[f"{label} >= {good}"] = sum(v >= good for v in values) / len(seq)
        out[name] = f
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("plain")
    parser.add_argument("jittered", nargs="+")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    plain = figures(args.plain)
    runs = [figures(folder) for folder in args.jittered]
    for folder, run in zip(args.jittered, runs):
        if set(run) != set(plain):
            fail(f"{folder} has sequences {sorted(run)}, the plain run {sorted(plain)}")
    table = []
    for name, plain_figures in plain.items():
        for figure, value in plain_figures.items():
            values = [run[name][figure] for run in runs]
            table.append({"sequence": name, "figure": figure, "plain": value,
                          "mean": statistics.mean(values), "min": min(values),
                          "max": max(values), "runs": len(values)})

    def show(figure, v):
        return f"{100 * v:.1f}%" if ">=" in figure else (f"{v:.0f}" if "frames" in figure
                                                        else f"{v:.3f}")

    lines = ["# How stable are the figures", "",
             f"The plain run (`{args.plain}`) and {len(runs)} runs with the depth jittered "
             "(`preprocess.jitter_mm`, one `preprocess.jitter_seed` each): per sequence, each "
             "figure's plain value and its mean, lowest and highest over the jittered runs. "
             "A difference between two trackers inside that spread is not theirs.", "",
             "| sequence | figure | plain | jittered mean | lowest | highest | runs |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for row in table:
        f = row["figure"]
        lines.append(f"| {row['sequence']} | {f} | {show(f, row['plain'])} | "
                     f"{show(f, row['mean'])} | {show(f, row['min'])} | "
                     f"{show(f, row['max'])} | {row['runs']} |")
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    json_path = args.out[:-3] + ".json" if args.out.endswith(".md") else args.out + ".json"
    with open(json_path, "w") as f:
        json.dump({"plain": args.plain, "jittered": args.jittered, "figures": table}, f,
                  indent=2)
    print(f"track_spread.py: {args.out}")


if __name__ == "__main__":
    main()
