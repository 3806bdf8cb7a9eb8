#!/usr/bin/env python3
"""scripts/sweep_across.py on tiny sweep.csv files written to a temp folder: the table of a
known case (with and without the grid points' summary.json and their frame times), and the
error on sweeps of different grids.
Usage: sweep_across_test.py PATH/TO/sweep_across.py"""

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


def sweep(root, name, rows, frame_ms=None):
    """A sweep folder; with frame_ms (config -> median ms) each grid point's summary.json."""
    folder = os.path.join(root, name)
    os.makedirs(folder)
    with open(os.path.join(folder, "sweep.csv"), "w") as f:
        f.write(HEADER + "".join(f'"{c}",{m},90,{t},{m},90\n' for c, m, t in rows))
    for config, ms in (frame_ms or {}).items():
        os.makedirs(os.path.join(folder, config))
        with open(os.path.join(folder, config, "summary.json"), "w") as f:
            json.dump({"overall": {"frame_ms_median": ms}}, f)
    return folder


with tempfile.TemporaryDirectory() as root:
    one = sweep(root, "one", [("x=1", 10.0, 20.0), ("x=2", 9.0, 10.0)])
    two = sweep(root, "two", [("x=1", 12.0, 30.0), ("x=2", 13.0, 20.0)])
    run = subprocess.run([sys.executable, SCRIPT, one, two], capture_output=True, text=True)
    check(run.returncode == 0, f"exit 0 (got {run.returncode}: {run.stderr})")
    check("| x=1 | 10.00 | 12.00 | **11.00** | 25.0% | - | - |" in run.stdout, run.stdout)
    check("| x=2 | 9.00 | 13.00 | **11.00** | 15.0% | - | 1 of 2 |" in run.stdout, run.stdout)
    # With the grid points' summaries: the mean of their median frame times; - when one
    # dataset lacks it.
    timed = [sweep(root, f"timed{i}", [("x=1", 10.0, 20.0), ("x=2", 9.0, 10.0)],
                   {"x=1": 0.5 + i, "x=2": 0.25}) for i in range(2)]
    run = subprocess.run([sys.executable, SCRIPT] + timed, capture_output=True, text=True)
    check("| x=1 | 10.00 | 10.00 | **10.00** | 20.0% | 1.000 | - |" in run.stdout, run.stdout)
    check("| x=2 | 9.00 | 9.00 | **9.00** | 10.0% | 0.250 | 2 of 2 |" in run.stdout, run.stdout)
    run = subprocess.run([sys.executable, SCRIPT, timed[0], one], capture_output=True, text=True)
    check("| x=1 | 10.00 | 10.00 | **10.00** | 20.0% | - | - |" in run.stdout, run.stdout)
    other = sweep(root, "other", [("x=1", 10.0, 20.0), ("x=3", 9.0, 10.0)])
    run = subprocess.run([sys.executable, SCRIPT, one, other], capture_output=True, text=True)
    check(run.returncode != 0 and "other configurations" in run.stderr and "x=3" in run.stderr,
          f"a different grid is refused, naming the configurations: {run.stderr}")
    # Averaged over a key: the points that differ only in it are one configuration.
    jit = sweep(root, "jit", [("x=1,j=1", 10.0, 20.0), ("x=1,j=2", 12.0, 10.0),
                              ("x=2,j=1", 9.0, 10.0), ("x=2,j=2", 10.0, 10.0)])
    run = subprocess.run([sys.executable, SCRIPT, jit, "--average-over", "j"],
                         capture_output=True, text=True)
    check(run.returncode == 0, f"exit 0 (got {run.returncode}: {run.stderr})")
    check("| x=1 | 11.00 | **11.00** | 15.0% | - | - |" in run.stdout, run.stdout)
    check("| x=2 | 9.50 | **9.50** | 10.0% | - | 1 of 1 |" in run.stdout, run.stdout)
    run = subprocess.run([sys.executable, SCRIPT, os.path.join(root, "missing")],
                         capture_output=True, text=True)
    check(run.returncode != 0 and "sweep.csv does not exist" in run.stderr,
          f"a folder without sweep.csv is named: {run.stderr}")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("sweep_across.py: all checks passed")
