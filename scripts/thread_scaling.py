#!/usr/bin/env python3
"""How much faster `handtrack eval` runs with 2 threads than with 1.

Runs ROUNDS alternating pairs (1 thread, then 2), prints the wall and CPU time of each run,
the ratio of the wall times and their median, and checks that both thread counts give the
same results (per_frame.csv without its timing columns).

The CPU times show when the machine's two cores slow each other down: on a shared virtual
machine two busy cores are at times each 10-25% slower than one alone (two copies of
tracker_benchmark show the same), and then no program reaches 2x. Compare rounds whose CPU
times agree.

Usage: scripts/thread_scaling.py HANDTRACK DATA [ROUNDS]
"""
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time

TIMING_COLUMNS = {"preprocess_ms", "optimize_ms"}


def run(handtrack, data, out, threads):
    """Wall and CPU seconds of one eval."""
    start = time.monotonic()
    proc = subprocess.Popen([handtrack, "eval", "--data", data, "--out", out,
                             "--threads", str(threads)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.monotonic() - start
    stderr = proc.stderr.read().decode()
    proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{handtrack} eval --threads {threads} failed:\n{stderr}")
    return wall, usage.ru_utime + usage.ru_stime


def results(per_frame_csv):
    with open(per_frame_csv, newline="") as f:
        return [{k: v for k, v in row.items() if k not in TIMING_COLUMNS}
                for row in csv.DictReader(f)]


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__.strip().splitlines()[-1])
    handtrack, data = sys.argv[1], sys.argv[2]
    rounds = int(sys.argv[3]) if len(sys.argv) == 4 else 5
    with tempfile.TemporaryDirectory() as tmp:
        outs = {t: os.path.join(tmp, f"threads{t}") for t in (1, 2)}
        print(f"{'round':>5}  {'1 thread: s, cpu s':>18}  {'2 threads: s, cpu s':>19}  ratio")
        ratios = []
        for r in range(1, rounds + 1):
            (w1, c1), (w2, c2) = (run(handtrack, data, outs[t], t) for t in (1, 2))
            ratios.append(w1 / w2)
            print(f"{r:>5}  {w1:8.2f}, {c1:7.2f}  {w2:9.2f}, {c2:7.2f}  {w1 / w2:5.2f}")
        print(f"median ratio: {statistics.median(ratios):.2f}")
        same = (results(os.path.join(outs[1], "per_frame.csv")) ==
                results(os.path.join(outs[2], "per_frame.csv")))
        print("results: " + ("identical at 1 and 2 threads" if same else "DIFFER between 1 and 2 threads"))
        sys.exit(0 if same else 1)


if __name__ == "__main__":
    main()
