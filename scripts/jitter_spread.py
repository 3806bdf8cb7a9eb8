#!/usr/bin/env python3
"""How far a tracker's figures move when its input moves by far less than any sensor's
noise (`make sensitivity`): per configuration, the mean fingertip error of its plain run
beside the mean, standard deviation, lowest and highest over runs whose depth was jittered
(`preprocess.jitter_mm`, one run per `preprocess.jitter_seed`), overall and per sequence.
A difference between two configurations inside that spread is not the configurations'.

Usage: jitter_spread.py NAME=PLAIN_SWEEP,JITTERED_SWEEP [NAME=... ...] [--out FILE]
  PLAIN_SWEEP: `handtrack sweep` output (its sweep.csv) of the configuration as it is (one
  row); JITTERED_SWEEP: the same configuration's sweep over the jitter seeds. Writes a
  markdown table to FILE (else stdout) and FILE with .json for .md."""

import argparse
import csv
import json
import os
import statistics
import sys


def read_rows(folder):
    path = os.path.join(folder, "sweep.csv")
    if not os.path.isfile(path):
        sys.exit(f"jitter_spread.py: {path} does not exist (not a `handtrack sweep` output?)")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "mean_error_mm" not in rows[0]:
        sys.exit(f"jitter_spread.py: {path} has no rows or no mean_error_mm column")
    columns = ["mean_error_mm"] + [c for c in rows[0] if c.endswith("_mean_error_mm")
                                   and c != "mean_error_mm"]
    out = []
    for r in rows:
        try:
            out.append({c: float(r[c]) for c in columns})
        except ValueError:
            sys.exit(f"jitter_spread.py: {path}: config {r['config']!r}: a mean error is not "
                     "a number")
    return columns, out


def spread(name, plain_dir, jittered_dir):
    columns, plain = read_rows(plain_dir)
    jcolumns, jittered = read_rows(jittered_dir)
    if len(plain) != 1:
        sys.exit(f"jitter_spread.py: {plain_dir}: expected one row (the plain run), "
                 f"found {len(plain)}")
    if jcolumns != columns:
        sys.exit(f"jitter_spread.py: {plain_dir} and {jittered_dir} have other sequences")
    if len(jittered) < 2:
        sys.exit(f"jitter_spread.py: {jittered_dir}: needs two jittered runs or more")
    result = []
    for c in columns:
        values = [r[c] for r in jittered]
        result.append({
            "what": "all sequences" if c == "mean_error_mm" else c[:-len("_mean_error_mm")],
            "plain_mm": plain[0][c],
            "jittered_mean_mm": statistics.mean(values),
            "jittered_sd_mm": statistics.stdev(values),
            "jittered_min_mm": min(values),
            "jittered_max_mm": max(values),
            "runs": len(values),
        })
    return {"config": name, "rows": result}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("configs", nargs="+", metavar="NAME=PLAIN_SWEEP,JITTERED_SWEEP")
    parser.add_argument("--out")
    args = parser.parse_args()
    tables = []
    for spec in args.configs:
        name, eq, dirs = spec.partition("=")
        folders = dirs.split(",")
        if not eq or not name or len(folders) != 2:
            sys.exit(f"jitter_spread.py: '{spec}': expected NAME=PLAIN_SWEEP,JITTERED_SWEEP")
        tables.append(spread(name, *folders))
    lines = ["# Sensitivity to the input's last digits", "",
             "Mean fingertip error (mm) of each configuration as it is (plain) and over runs "
             "whose depth was jittered far below any sensor's noise (preprocess.jitter_mm): "
             "their mean, standard deviation and range. A difference between configurations "
             "inside the range is not theirs.", "",
             "| config | sequence | plain | jittered mean | sd | min | max | runs |",
             "|---|---|---:|---:|---:|---:|---:|---:|"]
    for t in tables:
        for r in t["rows"]:
            what = f"**{r['what']}**" if r["what"] == "all sequences" else r["what"]
            lines.append(f"| {t['config']} | {what} | {r['plain_mm']:.2f} | "
                         f"{r['jittered_mean_mm']:.2f} | {r['jittered_sd_mm']:.2f} | "
                         f"{r['jittered_min_mm']:.2f} | {r['jittered_max_mm']:.2f} | "
                         f"{r['runs']} |")
    text = "\n".join(lines) + "\n"
    if args.out:
        os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
        with open(args.out, "w") as f:
            f.write(text)
        with open(os.path.splitext(args.out)[0] + ".json", "w") as f:
            json.dump(tables, f, indent=2)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
