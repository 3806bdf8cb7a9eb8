#!/usr/bin/env python3
"""scripts/label_motion.py on tiny label files written to a temp folder: the percentiles of
a known motion (a missing marker left out, a two-hand sequence's hands each on its own, a
flat folder of label files), and the errors on a bad line and on a folder without labels.
Usage: label_motion_test.py PATH/TO/label_motion.py"""

import os
import subprocess
import sys
import tempfile

SCRIPT = sys.argv[1]
MISSING = "32001000.0000, 32001000.0000, 32001000.0000"
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print(f"FAILED: {what}")


def write_pos3d(path, frames):
    """frames: per frame 6 (x, y, z) or None (not annotated)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        for points in frames:
            for p in points:
                f.write(MISSING + "\n" if p is None else f"{p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}\n")
            f.write("\n")


def moving(frames, palm_step, tip_step):
    """The palm moves palm_step mm along x a frame, every tip tip_step along y."""
    return [[(0, tip_step * k, 300)] * 5 + [(palm_step * k, 0, 300)] for k in range(frames)]


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def row(text, name):
    for line in text.splitlines():
        if line.startswith(f"| {name} |"):
            return [c.strip() for c in line.strip("|").split("|")]
    return None


with tempfile.TemporaryDirectory() as root:
    # One sequence: the palm 2 mm a frame, the tips 3; the palm's marker missing on frame
    # 3, so that its steps into and out of it are not counted.
    one = os.path.join(root, "one")
    frames = moving(6, 2.0, 3.0)
    frames[3][5] = None
    write_pos3d(os.path.join(one, "s", "annotations", "Pos3D.txt"), frames)
    # A two-hand sequence: each hand's steps, not the jump from one hand to the other.
    write_pos3d(os.path.join(one, "t", "annotations", "right", "Pos3D.txt"), moving(3, 2.0, 3.0))
    write_pos3d(os.path.join(one, "t", "annotations", "left", "Pos3D.txt"),
                [[(p[0] + 500, p[1], p[2]) for p in f] for f in moving(3, 2.0, 3.0)])
    flat = os.path.join(root, "flat")
    write_pos3d(os.path.join(flat, "a.txt"), moving(4, 10.0, 1.0))
    out = os.path.join(root, "motion.md")
    r = run(one, flat, "--out", out)
    check(r.returncode == 0, f"runs: {r.stderr}")
    cells = row(r.stdout, "one")
    check(cells == ["one", "3", "12", "2.0", "2.0", "2.0", "3.0", "3.0", "3.0"], f"one: {cells}")
    cells = row(r.stdout, "flat")
    check(cells == ["flat", "1", "4", "10.0", "10.0", "10.0", "1.0", "1.0", "1.0"], f"flat: {cells}")
    check(os.path.exists(out) and open(out).read() == r.stdout, "--out holds the table")

    bad = os.path.join(root, "bad")
    os.makedirs(os.path.join(bad, "s", "annotations"))
    with open(os.path.join(bad, "s", "annotations", "Pos3D.txt"), "w") as f:
        f.write("1, 2\n")
    r = run(bad)
    check(r.returncode != 0 and "line 1: not three numbers" in r.stderr, f"bad line: {r.stderr}")
    empty = os.path.join(root, "empty")
    os.makedirs(empty)
    r = run(empty)
    check(r.returncode != 0 and "neither" in r.stderr, f"no labels: {r.stderr}")

print("label_motion_test: " + ("FAILED" if failures else "passed"))
sys.exit(1 if failures else 0)
