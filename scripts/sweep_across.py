#!/usr/bin/env python3
"""One sweep on several datasets (e.g. synthdev and its other seeds, `make dev-seeds`),
side by side: a difference of 1-2 mm on one development set is often noise (a sequence
that fails or not), so a setting is worth taking when it wins on most of them.

Usage: sweep_across.py SWEEP_DIR [SWEEP_DIR ...] [--average-over KEY ...] [--out FILE]
  each SWEEP_DIR the output of `handtrack sweep` (its sweep.csv) on one dataset, all with
  the same grid. Writes a markdown table (to FILE, else stdout): per configuration its
  mean fingertip error on each dataset, the mean over them, the mean share of frames that
  tried recovery, the mean of its runs' median frame times (from each grid point's
  summary.json; - when one is missing), and on how many datasets it beats the first
  configuration (the grid's first point: put the current setting first). With
  --average-over (repeatable), the grid points that differ only in those keys are one
  configuration, its figures their mean (e.g. over preprocess.jitter_seed: `make
  sweep-dev SWEEP_JITTER=...`)."""

import argparse
import csv
import json
import os
import sys


def without_keys(config, keys):
    """The grid point's name without the settings of these keys."""
    return ",".join(p for p in config.split(",") if p.split("=", 1)[0] not in keys)


def read_sweep(folder, average_over=()):
    path = os.path.join(folder, "sweep.csv")
    if not os.path.isfile(path):
        sys.exit(f"sweep_across.py: {path} does not exist (not a `handtrack sweep` output?)")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "mean_error_mm" not in rows[0]:
        sys.exit(f"sweep_across.py: {path} has no rows or no mean_error_mm column")
    groups = {}  # name -> (means, tried, frame_ms), in the grid's order
    for r in rows:
        try:
            mean = float(r["mean_error_mm"])
        except ValueError:
            sys.exit(f"sweep_across.py: {path}: config {r['config']!r}: mean_error_mm "
                     f"{r['mean_error_mm']!r} is not a number")
        tried = r.get("pct_recovery_tried", "")
        name = without_keys(r["config"], average_over) or "(as it is)"
        means, tries, times = groups.setdefault(name, ([], [], []))
        means.append(mean)
        if tried:
            tries.append(float(tried))
        times.append(median_frame_ms(os.path.join(folder, r["config"], "summary.json")))
    table = {name: (sum(m) / len(m), sum(t) / len(t) if t else None,
                    sum(ms) / len(ms) if None not in ms else None)
             for name, (m, t, ms) in groups.items()}
    return list(groups), table


def median_frame_ms(summary_path):
    """A grid point's median frame time (overall.frame_ms_median), None without one."""
    try:
        with open(summary_path) as f:
            value = json.load(f)["overall"]["frame_ms_median"]
        return float(value)
    except (OSError, ValueError, KeyError, TypeError):
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dirs", nargs="+")
    parser.add_argument("--average-over", action="append", default=[], metavar="KEY")
    parser.add_argument("--out")
    args = parser.parse_args()
    order, tables = None, []
    for d in args.dirs:
        names, table = read_sweep(d, set(args.average_over))
        if order is None:
            order = names
        elif set(names) != set(order):
            sys.exit(f"sweep_across.py: {d} has other configurations than {args.dirs[0]} "
                     f"(only in one of them: {sorted(set(names) ^ set(order))})")
        tables.append(table)
    labels = [os.path.basename(os.path.normpath(d)) for d in args.dirs]
    first = order[0]
    lines = ["| config | " + " | ".join(labels) + " | mean | recovery tried | frame ms | "
             f"beats `{first}` |", "|---|" + "---:|" * (len(labels) + 4)]
    for name in order:
        means = [t[name][0] for t in tables]
        tried = [t[name][1] for t in tables if t[name][1] is not None]
        times = [t[name][2] for t in tables]
        wins = sum(t[name][0] < t[first][0] for t in tables)
        lines.append(f"| {name} | " + " | ".join(f"{m:.2f}" for m in means) +
                     f" | **{sum(means) / len(means):.2f}** | " +
                     (f"{sum(tried) / len(tried):.1f}%" if tried else "-") + " | " +
                     (f"{sum(times) / len(times):.3f}" if None not in times else "-") +
                     (" | - |" if name == first else f" | {wins} of {len(tables)} |"))
    averaged = (" Each the mean over the grid points that differ only in " +
                ", ".join(f"`{k}`" for k in args.average_over) + "."
                if args.average_over else "")
    text = ("Mean fingertip error (mm) per dataset; recovery tried: the mean over the "
            "datasets of the share of frames that tried recovery; frame ms: the mean of the "
            "runs' median frame times (the grid points are the methods of one evaluation, "
            "each frame handed to each in turn, the order rotating, the sequences in "
            "parallel on every core: "
            "comparable with each other, but time a choice on one core, README's Speed)." +
            averaged + "\n\n" +
            "\n".join(lines) + "\n")
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
