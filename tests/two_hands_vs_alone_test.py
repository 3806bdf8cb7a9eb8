#!/usr/bin/env python3
"""scripts/two_hands_vs_alone.py on tiny per_frame.csv files written to a temp folder: the
figures of a known case, and the error messages on bad input.
Usage: two_hands_vs_alone_test.py PATH/TO/two_hands_vs_alone.py"""

import json
import math
import os
import subprocess
import sys
import tempfile

SCRIPT = sys.argv[1]
TWO_HEADER = ("method,sequence,frame,error_mm,thumb_mm,index_mm,middle_mm,ring_mm,little_mm,"
              "preprocess_ms,optimize_ms,lost,reinitialised,recovery_tried,silhouette_iou,side,"
              "right_error_mm,left_error_mm,hands_overlap_px")
ALONE_HEADER = ("method,sequence,frame,error_mm,thumb_mm,index_mm,middle_mm,ring_mm,little_mm,"
                "preprocess_ms,optimize_ms,lost,reinitialised,recovery_tried,silhouette_iou")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print(f"FAILED: {what}")


def near(a, b):
    return a is not None and math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-9)


def two_row(method, seq, frame, right, left, overlap, ms=(1.0, 9.0)):
    return (f"{method},{seq},{frame},{right},,,,,,{ms[0]},{ms[1]},0,0,0,0.7,right,{right},{left},"
            f"{overlap}")


def alone_row(method, seq, frame, error, ms=(2.0, 2.0)):
    return f"{method},{seq},{frame},{error},,,,,,{ms[0]},{ms[1]},0,0,0,0.7"


# Sequence s1: frames 0, 1 and 4 apart, 2 and 3 overlapping; frame 4's right hand unscored.
TWO_ROWS = [two_row("tracker", "s1", 0, 10, 8, 0), two_row("tracker", "s1", 1, 12, 8, 0),
            two_row("tracker", "s1", 2, 20, 16, 5), two_row("tracker", "s1", 3, 30, 16, 5),
            two_row("tracker", "s1", 4, "", 8, 0),
            two_row("default", "s1", 0, 99, 99, 0)]  # another method: ignored
ALONE_ROWS = ([alone_row("tracker", "s1_right", k, e) for k, e in enumerate([10, 10, 10, 10, 7])] +
              [alone_row("tracker", "s1_left", k, 8) for k in range(5)] +
              [alone_row("default", "s1_right", 0, 50)])


def run(tmp, two_lines, alone_lines, *extra):
    two_dir, alone_dir = os.path.join(tmp, "two"), os.path.join(tmp, "alone")
    for d, lines in ((two_dir, two_lines), (alone_dir, alone_lines)):
        os.makedirs(d, exist_ok=True)
        path = os.path.join(d, "per_frame.csv")
        if lines is None:
            if os.path.exists(path):
                os.remove(path)
            continue
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")
    for name in ("vs_alone.json", "vs_alone.md"):
        if os.path.exists(os.path.join(two_dir, name)):
            os.remove(os.path.join(two_dir, name))
    p = subprocess.run([sys.executable, SCRIPT, two_dir, alone_dir, *extra],
                       capture_output=True, text=True)
    return p, two_dir, alone_dir


with tempfile.TemporaryDirectory() as tmp:
    # The figures of the known case.
    p, two_dir, _ = run(tmp, [TWO_HEADER] + TWO_ROWS, [ALONE_HEADER] + ALONE_ROWS)
    check(p.returncode == 0, f"a correct input runs (exit {p.returncode}: {p.stderr})")
    r = json.load(open(os.path.join(two_dir, "vs_alone.json")))
    right, left = r["sequences"]["s1"]["right"], r["sequences"]["s1"]["left"]
    check(right["apart"]["frames"] == 2, "right apart: frames 0 and 1 (4 unscored)")
    check(near(right["apart"]["two_hands_mm"], 11) and near(right["apart"]["alone_mm"], 10),
          "right apart: 11 mm against 10 mm")
    check(near(right["apart"]["ratio"], 1.1), "right apart ratio 1.1")
    check(near(right["overlap"]["ratio"], 2.5), "right overlap ratio 25 / 10")
    check(right["frames_scored_in_one_only"] == 1, "right: frame 4 scored alone only")
    check(left["apart"]["frames"] == 3 and near(left["apart"]["ratio"], 1.0), "left apart 8 / 8")
    check(near(left["overlap"]["ratio"], 2.0), "left overlap 16 / 8")
    both = r["overall"]["both"]
    check(near(both["apart"]["ratio"], 9.5 / 9), "both apart: (11 + 8) / (10 + 8)")
    check(near(both["overlap"]["ratio"], 20.5 / 9), "both overlap: (25 + 16) / (10 + 8)")
    check(near(r["frame_ms"]["two_hands_median"], 10) and near(r["frame_ms"]["alone_median"], 4),
          "median frame times 10 ms and 4 ms (the other method's rows left out)")
    check(near(r["frame_ms"]["ratio"], 2.5), "frame time ratio 2.5")
    t = r["targets"]
    check(t["apart_ratio"]["met"] is True, "apart target met (1.1 and 1.0 <= 1.2)")
    check(t["overlap_ratio"]["met"] is False, "overlap target not met (right 2.5 > 2)")
    check(t["frame_time_ratio"]["met"] is False, "frame time target not met (2.5 > 2.2)")
    md = open(os.path.join(two_dir, "vs_alone.md")).read()
    check("| s1 | right | 2 | 11.00 | 10.00 | 1.10 | 2 | 25.00 | 10.00 | 2.50 |" in md,
          "vs_alone.md has the right hand's row")
    check("not met" in md and "| met |" in md, "vs_alone.md says met and not met")

    # A paired timing (handtrack time-two-hands): the frame time target is judged on its
    # ratio, the two runs' figures kept beside it; a file that is not one is an error.
    paired = os.path.join(tmp, "paired.json")
    with open(paired, "w") as f:
        json.dump({"two_hands_median_ms": 4.0, "one_hand_median_ms": 2.0, "ratio": 2.0,
                   "two_hands_frames": 5, "one_hand_frames": 10}, f)
    p, two_dir, _ = run(tmp, [TWO_HEADER] + TWO_ROWS, [ALONE_HEADER] + ALONE_ROWS,
                        "--paired-time", paired)
    check(p.returncode == 0, f"runs with --paired-time (exit {p.returncode}: {p.stderr})")
    r = json.load(open(os.path.join(two_dir, "vs_alone.json")))
    check(near(r["frame_ms"]["ratio"], 2.5), "the two runs' ratio is still reported")
    x = r["targets"]["frame_time_ratio"]
    check(near(x["value"], 2.0) and x["met"] is True and x.get("measure") == "paired",
          "the frame time target is judged on the paired ratio 2.0")
    md = open(os.path.join(two_dir, "vs_alone.md")).read()
    check("| frame time (paired): two hands / one hand <= 2.2 | | | 2.00 | met |" in md,
          "vs_alone.md judges the paired ratio")
    check("Two single-hand trackers" not in md,
          "a paired timing without the hands-alone sum says nothing of it")
    # With the sum of each hand alone and the recovery shares: vs_alone.md gives them.
    with open(paired, "w") as f:
        json.dump({"two_hands_median_ms": 4.0, "one_hand_median_ms": 2.0, "ratio": 2.0,
                   "two_hands_frames": 5, "one_hand_frames": 10, "both_alone_median_ms": 4.4,
                   "both_alone_ratio": 2.2,
                   "recovery_tried_share": {"two_hands": 0.4, "alone_either_hand": 0.2}}, f)
    p, two_dir, _ = run(tmp, [TWO_HEADER] + TWO_ROWS, [ALONE_HEADER] + ALONE_ROWS,
                        "--paired-time", paired)
    check(p.returncode == 0, f"runs with the hands-alone sum (exit {p.returncode}: {p.stderr})")
    md = open(os.path.join(two_dir, "vs_alone.md")).read()
    check("would take 4.40 ms: 2.20x one hand" in md and "on 40.0% of the frames" in md
          and "alone on 20.0%" in md, "vs_alone.md gives the hands-alone sum and the shares")
    with open(paired, "w") as f:
        json.dump({"ratio": 2.0}, f)
    p, two_dir, _ = run(tmp, [TWO_HEADER] + TWO_ROWS, [ALONE_HEADER] + ALONE_ROWS,
                        "--paired-time", paired)
    check(p.returncode == 1 and "not an output of handtrack time-two-hands" in p.stderr,
          f"a file without the medians is an error: {p.stderr.strip()}")

    # An alone hand tracked as the other side (summary.json): named, and the overall figures
    # without it beside the others.
    with open(os.path.join(tmp, "alone", "summary.json"), "w") as f:
        json.dump({"methods": {"tracker": {"sequences": {"s1_right": {"tracked_side": "right"},
                                                        "s1_left": {"tracked_side": "right"}}}}}, f)
    p, two_dir, _ = run(tmp, [TWO_HEADER] + TWO_ROWS, [ALONE_HEADER] + ALONE_ROWS)
    check(p.returncode == 0, f"runs with summary.json (exit {p.returncode}: {p.stderr})")
    r = json.load(open(os.path.join(two_dir, "vs_alone.json")))
    check(r["alone_wrong_side"] == ["s1_left"], "s1_left named as tracked as the wrong side")
    without = r["targets"]["apart_ratio"]["without_alone_wrong_side"]
    check(near(without["both"], 1.1) and without["left"] is None and not without["met"],
          "without s1_left: the right hand's figures alone, left unknown, not met")
    check("tracked as the wrong side" in open(os.path.join(two_dir, "vs_alone.md")).read(),
          "vs_alone.md says so")
    os.remove(os.path.join(tmp, "alone", "summary.json"))

    # Bad input: each error names what is wrong, exit code 1, no output written.
    def expect_error(two_lines, alone_lines, needle, *extra):
        p, two_dir, _ = run(tmp, two_lines, alone_lines, *extra)
        check(p.returncode == 1, f"exit 1 on bad input ({needle}): got {p.returncode}")
        check(needle in p.stderr, f"error names '{needle}': {p.stderr.strip()}")
        check(not os.path.exists(os.path.join(two_dir, "vs_alone.json")),
              f"no vs_alone.json on bad input ({needle})")

    expect_error([TWO_HEADER] + TWO_ROWS,
                 [ALONE_HEADER] + [x for x in ALONE_ROWS if ",s1_left," not in x],
                 "no sequence s1_left of method 'tracker'")
    expect_error([TWO_HEADER] + TWO_ROWS,
                 [ALONE_HEADER] + [x for x in ALONE_ROWS if not x.startswith("tracker,s1_right,3,")],
                 "sequence s1_right has no frame 3")
    expect_error([TWO_HEADER.replace(",hands_overlap_px", "")] +
                 [x.rsplit(",", 1)[0] for x in TWO_ROWS],
                 [ALONE_HEADER] + ALONE_ROWS, "no column hands_overlap_px")
    expect_error([TWO_HEADER] + TWO_ROWS, [ALONE_HEADER] + ALONE_ROWS,
                 "no rows of method 'twohands' (methods: tracker, default)",
                 "--two-hand-method", "twohands")
    expect_error([TWO_HEADER] + [x.replace(",0.7,right,10,8,0", ",0.7,right,10,8,") for x in TWO_ROWS],
                 [ALONE_HEADER] + ALONE_ROWS, "sequence s1, frame 0: no hands_overlap_px")
    expect_error([TWO_HEADER] + TWO_ROWS, None, os.path.join("alone", "per_frame.csv") + ": no such file")

    # The hands alone from two runs (each side told, as make eval-two-hands does): read as
    # one, the same figures; a sequence in both is an error naming both files.
    right_dir, left_dir = os.path.join(tmp, "alone_right"), os.path.join(tmp, "alone_left")
    for d, keep in ((right_dir, ",s1_right,"), (left_dir, ",s1_left,")):
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "per_frame.csv"), "w") as f:
            f.write("\n".join([ALONE_HEADER] + [x for x in ALONE_ROWS if keep in x]) + "\n")
    p, two_dir, _ = run(tmp, [TWO_HEADER] + TWO_ROWS, [ALONE_HEADER] + ALONE_ROWS)
    one = json.load(open(os.path.join(two_dir, "vs_alone.json")))
    p = subprocess.run([sys.executable, SCRIPT, two_dir, right_dir, left_dir],
                       capture_output=True, text=True)
    check(p.returncode == 0, f"two alone folders run (exit {p.returncode}: {p.stderr})")
    two = json.load(open(os.path.join(two_dir, "vs_alone.json")))
    check(two["overall"] == one["overall"] and two["frame_ms"] == one["frame_ms"],
          "two alone folders give the figures of one holding both")
    check(two["alone"]["out"] == f"{right_dir}, {left_dir}", "both alone folders are named")
    p = subprocess.run([sys.executable, SCRIPT, two_dir, right_dir, right_dir],
                       capture_output=True, text=True)
    check(p.returncode == 1 and "sequence s1_right is in both" in p.stderr,
          f"a sequence in two alone folders is an error: {p.stderr.strip()}")

print(f"two_hands_vs_alone_test: {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
