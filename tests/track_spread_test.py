#!/usr/bin/env python3
"""scripts/track_spread.py on tiny diagnostics.csv files written to a temp folder: the
spread of a known case, and the errors on a missing run, a missing column and runs of other
sequences. Usage: track_spread_test.py PATH/TO/track_spread.py"""

import json
import os
import subprocess
import sys
import tempfile

SCRIPT = sys.argv[1]
HEADER = "sequence,frame,lost,recovery_tried,reinitialised,silhouette_iou,mask_iou,visible_mask_iou\n"
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print(f"FAILED: {what}")


def run_folder(root, name, visible, sequence="s", header=HEADER):
    """A run of one sequence of 4 frames: visible mask IoUs `visible`, one re-initialisation."""
    folder = os.path.join(root, name)
    os.makedirs(folder)
    with open(os.path.join(folder, "diagnostics.csv"), "w") as f:
        f.write(header + "".join(f"{sequence},{i},0,0,{int(i == 1)},0.7,0.4,{v}\n"
                                 for i, v in enumerate(visible)))
    return folder


def spread(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


with tempfile.TemporaryDirectory() as root:
    plain = run_folder(root, "plain", [0.7, 0.7, 0.5, 0.5])          # 50% >= 0.6
    a = run_folder(root, "a", [0.7, 0.5, 0.5, 0.5])                  # 25%
    b = run_folder(root, "b", [0.7, 0.7, 0.7, 0.5])                  # 75%
    out = os.path.join(root, "spread.md")
    r = spread(plain, a, b, "--out", out)
    check(r.returncode == 0, f"exit 0 (got {r.returncode}: {r.stderr})")
    with open(out) as f:
        table = f.read()
    check("| s | visible mask IoU >= 0.6 | 50.0% | 50.0% | 25.0% | 75.0% | 2 |" in table, table)
    check("| s | visible mask IoU median | 0.600 | 0.600 | 0.500 | 0.700 | 2 |" in table, table)
    check("| s | re-initialised frames | 1 | 1 | 1 | 1 | 2 |" in table, table)
    check("| s | mask IoU >= 0.3 | 100.0% |" in table, table)
    with open(os.path.join(root, "spread.json")) as f:
        data = json.load(f)
    check(any(row["figure"] == "visible mask IoU >= 0.6" and row["max"] == 0.75
              for row in data["figures"]), f"the JSON beside the table: {data}")
    r = spread(plain, os.path.join(root, "missing"), "--out", out)
    check(r.returncode != 0 and "diagnostics.csv does not exist" in r.stderr,
          f"a folder without diagnostics.csv is named: {r.stderr}")
    bad = run_folder(root, "bad", [0.5], header=HEADER.replace(",visible_mask_iou", ",other"))
    r = spread(plain, bad, "--out", out)
    check(r.returncode != 0 and "no column visible_mask_iou" in r.stderr,
          f"a missing column is named: {r.stderr}")
    other = run_folder(root, "other", [0.5, 0.5, 0.5, 0.5], sequence="t")
    r = spread(plain, other, "--out", out)
    check(r.returncode != 0 and "has sequences" in r.stderr,
          f"runs of other sequences are refused: {r.stderr}")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("track_spread.py: all checks passed")
