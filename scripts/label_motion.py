#!/usr/bin/env python3
"""How fast the labelled hands of datasets move: per dataset, the palm centre's and the
fingertips' motion from one frame to the next (mm; median, 95th and 99th percentile over
every pair of consecutive frames with the point annotated in both), read from the labels
of the Dexter 1 layout (<root>/<seq>/annotations/Pos3D.txt, or its side folders left/
and right/, each hand on its own) or of a flat folder of them (<root>/<seq>.txt, as
datasets/dexter1_annotations/). A development set whose motion is gentler than its test
set's cannot show what the test needs of the tracker (README, "The benchmark").
Usage: label_motion.py DATASET [DATASET ...] [--out FILE.md]"""

import math
import os
import sys

MISSING = 3.2e7  # datasets/label_text.h: a coordinate this large marks a missing marker


def read_pos3d(path):
    """Frames of 6 points (thumb..little tip, palm centre), None where not annotated."""
    frames, points = [], []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                if points:
                    frames.append(points)
                    points = []
                continue
            try:
                xyz = [float(v) for v in line.split(",")]
            except ValueError:
                sys.exit(f"label_motion: {path}: line {number}: not three numbers: {line!r}")
            if len(xyz) != 3:
                sys.exit(f"label_motion: {path}: line {number}: not three numbers: {line!r}")
            points.append(None if any(abs(v) >= MISSING for v in xyz) else xyz)
    if points:
        frames.append(points)
    for k, frame in enumerate(frames):
        if len(frame) != 6:
            sys.exit(f"label_motion: {path}: frame {k}: {len(frame)} points, not 6")
    return frames


def label_files(root):
    """Every hand's Pos3D.txt of every sequence of a dataset, sorted."""
    files = []
    for seq in sorted(os.listdir(root)):
        annotations = os.path.join(root, seq, "annotations")
        for sub in ("", "right", "left"):
            path = os.path.join(annotations, sub, "Pos3D.txt")
            if os.path.isfile(path):
                files.append(path)
    if not files:
        files = [os.path.join(root, name) for name in sorted(os.listdir(root))
                 if name.endswith(".txt") and os.path.isfile(os.path.join(root, name))]
    return files


def steps(frames, indices):
    out = []
    for a, b in zip(frames, frames[1:]):
        for i in indices:
            if a[i] is not None and b[i] is not None:
                out.append(math.dist(a[i], b[i]))
    return out


def percentile(values, q):
    values = sorted(values)
    position = (len(values) - 1) * q
    lo = math.floor(position)
    hi = min(lo + 1, len(values) - 1)
    return values[lo] + (values[hi] - values[lo]) * (position - lo)


def main(argv):
    out = None
    if "--out" in argv:
        k = argv.index("--out")
        if k + 1 >= len(argv):
            sys.exit("label_motion: --out needs a file")
        out = argv[k + 1]
        argv = argv[:k] + argv[k + 2:]
    if not argv:
        sys.exit(__doc__.split("Usage: ")[1])
    rows = ["| dataset | hands | frames | palm median | palm p95 | palm p99 | tip median | "
            "tip p95 | tip p99 |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for root in argv:
        if not os.path.isdir(root):
            sys.exit(f"label_motion: {root}: no such folder")
        files = label_files(root)
        if not files:
            sys.exit(f"label_motion: {root}: neither <seq>/annotations/Pos3D.txt nor <seq>.txt files")
        palm, tips, frames = [], [], 0
        for path in files:
            labels = read_pos3d(path)
            frames += len(labels)
            palm += steps(labels, [5])
            tips += steps(labels, range(5))
        if not palm or not tips:
            sys.exit(f"label_motion: {root}: no point annotated in two consecutive frames")
        cells = [percentile(v, q) for v in (palm, tips) for q in (0.5, 0.95, 0.99)]
        rows.append(f"| {os.path.basename(os.path.normpath(root))} | {len(files)} | {frames} | "
                    + " | ".join(f"{c:.1f}" for c in cells) + " |")
    text = ("Labelled motion from one frame to the next (mm; scripts/label_motion.py): the palm "
            "centre, and each fingertip.\n\n" + "\n".join(rows) + "\n")
    if out:
        with open(out, "w") as f:
            f.write(text)
    print(text, end="")


if __name__ == "__main__":
    main(sys.argv[1:])
