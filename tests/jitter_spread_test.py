#!/usr/bin/env python3
"""scripts/jitter_spread.py on tiny sweep.csv files written to a temp folder: the spread
of a known case, and the errors on a plain sweep of more than one row and a missing sweep.
Usage: jitter_spread_test.py PATH/TO/jitter_spread.py"""

import json
import os
import subprocess
import sys
import tempfile

SCRIPT = sys.argv[1]
HEADER = "config,mean_error_mm,pct_below_25mm,pct_recovery_tried,a_mean_error_mm,a_pct_below_25mm\n"
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print(f"FAILED: {what}")


def sweep(root, name, means):
    folder = os.path.join(root, name)
    os.makedirs(folder)
    with open(os.path.join(folder, "sweep.csv"), "w") as f:
        f.write(HEADER + "".join(f'"s={i}",{m},90,10,{m + 1},90\n' for i, m in enumerate(means)))
    return folder


with tempfile.TemporaryDirectory() as root:
    plain = sweep(root, "plain", [10.0])
    jittered = sweep(root, "jittered", [11.0, 13.0, 12.0])
    out = os.path.join(root, "spread.md")
    run = subprocess.run([sys.executable, SCRIPT, f"t={plain},{jittered}", "--out", out],
                         capture_output=True, text=True)
    check(run.returncode == 0, f"exit 0 (got {run.returncode}: {run.stderr})")
    check("| t | **all sequences** | 10.00 | 12.00 | 1.00 | 11.00 | 13.00 | 3 |" in run.stdout,
          run.stdout)
    check("| t | a | 11.00 | 13.00 | 1.00 | 12.00 | 14.00 | 3 |" in run.stdout, run.stdout)
    with open(os.path.join(root, "spread.json")) as f:
        table = json.load(f)
    check(table[0]["config"] == "t" and table[0]["rows"][0]["jittered_mean_mm"] == 12.0,
          f"the JSON beside the table: {table}")
    run = subprocess.run([sys.executable, SCRIPT, f"t={jittered},{jittered}"],
                         capture_output=True, text=True)
    check(run.returncode != 0 and "expected one row" in run.stderr,
          f"a plain sweep of several rows is refused: {run.stderr}")
    run = subprocess.run([sys.executable, SCRIPT, f"t={os.path.join(root, 'missing')},{jittered}"],
                         capture_output=True, text=True)
    check(run.returncode != 0 and "sweep.csv does not exist" in run.stderr,
          f"a folder without sweep.csv is named: {run.stderr}")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("jitter_spread.py: all checks passed")
