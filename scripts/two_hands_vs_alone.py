#!/usr/bin/env python3
"""Two hands against each hand alone, on the same motion and the same frames.

Usage: two_hands_vs_alone.py TWO_HAND_OUT ALONE_OUT [ALONE_OUT ...] [--two-hand-method NAME]
                             [--alone-method NAME] [--paired-time JSON]

TWO_HAND_OUT: a `handtrack eval` output of a two-hand set (synthtwohands or
synthtwohands_dev), whose per_frame.csv has the two-hand columns (right_error_mm,
left_error_mm, hands_overlap_px; eval/report.cc); the rows of the two-hand tracker
(method `tracker` in `make eval-two-hands`, eval/configs/two_hands.json).
ALONE_OUT: a `handtrack eval` output of the same set with each hand alone
(synthtwohands_alone, `handtrack synth --two-hands --alone`): sequence S of the two-hand set
is S_right and S_left there; the rows of the single-hand tracker (method `tracker`). Several
ALONE_OUTs are read as one (a sequence in two of them is an error): `make eval-two-hands`
tracks the right hands alone with hands.side = right and the left ones with left, as the
two-hand tracker knows its sides.

Per two-hand sequence S and hand h, frame k of S (the two-hand tracker's error of hand h)
against frame k of S_h (the single-hand tracker's error), over the frames both scored,
split into apart frames (hands_overlap_px = 0: the hands do not meet in the image) and
overlap frames; each part's mean errors and their ratio two hands / alone. Overall, per
hand and for both: the mean over sequences of each part's means, and their ratio. And the
median frame time (preprocess_ms + optimize_ms, over every frame) of the two-hand tracker
against that of the single-hand tracker on the alone sequences; with --paired-time, the
frame time target is judged on the ratio that `handtrack time-two-hands` timed in one
process instead (eval/run_time_two_hands.h), both reported. Targets: apart ratio
<= 1.2, overlap ratio <= 2, frame time ratio <= 2.2 (each hand's overall ratio must meet
its target). Writes TWO_HAND_OUT/vs_alone.md and TWO_HAND_OUT/vs_alone.json; any
inconsistency of the input (a missing file, column, method, sequence or frame) is an error
naming it, exit code 1.
"""

import argparse
import csv
import json
import math
import os
import statistics
import sys

SIDES = ("right", "left")
PARTS = ("apart", "overlap")
TARGETS = {"apart": 1.2, "overlap": 2.0, "frame_time": 2.2}


class InputError(Exception):
    pass


def number(text, what, path, line, integer=False):
    """A cell as a number; None when empty."""
    if text is None or text.strip() == "":
        return None
    try:
        value = int(text) if integer else float(text)
    except ValueError:
        raise InputError(f"{path}, line {line}: {what} is '{text}', not a number")
    if not integer and not math.isfinite(value):
        raise InputError(f"{path}, line {line}: {what} is '{text}'")
    return value


def read_rows(path, method, columns):
    """The rows of `method` in per_frame.csv: {sequence: {frame: row dict}} in file order."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (run handtrack eval into that folder first)")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        missing = [c for c in ("method", "sequence", "frame") + tuple(columns) if c not in header]
        if missing:
            raise InputError(f"{path}: no column {', '.join(missing)} (columns: {', '.join(header)})")
        sequences, methods = {}, []
        for line, row in enumerate(reader, start=2):
            if row["method"] not in methods:
                methods.append(row["method"])
            if row["method"] != method:
                continue
            frame = number(row["frame"], "frame", path, line, integer=True)
            if frame is None:
                raise InputError(f"{path}, line {line}: empty frame")
            frames = sequences.setdefault(row["sequence"], {})
            if frame in frames:
                raise InputError(
                    f"{path}, line {line}: method {method}, sequence {row['sequence']}: frame "
                    f"{frame} twice")
            row["_line"] = line
            frames[frame] = row
    if not sequences:
        raise InputError(f"{path}: no rows of method '{method}' (methods: "
                         f"{', '.join(methods) if methods else 'none, the file has no rows'})")
    return sequences


def frame_ms(row, path):
    pre = number(row["preprocess_ms"], "preprocess_ms", path, row["_line"])
    opt = number(row["optimize_ms"], "optimize_ms", path, row["_line"])
    if pre is None or opt is None:
        raise InputError(f"{path}, line {row['_line']}: empty preprocess_ms or optimize_ms")
    return pre + opt


def mean(values):
    return sum(values) / len(values) if values else None


def ratio(a, b):
    return a / b if a is not None and b is not None and b > 0 else None


def part_json(two, alone, count_name="frames"):
    t, a = mean(two), mean(alone)
    return {count_name: len(two), "two_hands_mm": t, "alone_mm": a, "ratio": ratio(t, a)}


def overall_of(sequences, keep=lambda seq, side: True):
    """Per hand and for both: the mean over sequences of each part's means, and their ratio."""
    overall = {}
    for who in SIDES + ("both",):
        sides = SIDES if who == "both" else (who,)
        entry = {}
        for part in PARTS + ("all",):
            cells = [sequences[s][h][part] for s in sequences for h in sides if keep(s, h)]
            cells = [c for c in cells if c["frames"] > 0]
            entry[part] = part_json([c["two_hands_mm"] for c in cells],
                                    [c["alone_mm"] for c in cells], "sequences")
        overall[who] = entry
    return overall


def ratio_target(overall, part):
    """Met when each hand's overall ratio is known and within the target."""
    values = {h: overall[h][part]["ratio"] for h in SIDES}
    return {"target": TARGETS[part], "right": values["right"], "left": values["left"],
            "both": overall["both"][part]["ratio"],
            "met": all(v is not None and v <= TARGETS[part] for v in values.values())}


def alone_sides(alone_dir, method):
    """Per alone sequence the side the single-hand tracker tracked, from summary.json (if any)."""
    path = os.path.join(alone_dir, "summary.json")
    try:
        with open(path) as f:
            summary = json.load(f)
    except (OSError, ValueError):
        return {}
    sequences = summary.get("methods", {}).get(method, {}).get("sequences", {})
    if not sequences and summary.get("method") == method:
        sequences = summary.get("sequences", {})
    return {name: s.get("tracked_side") for name, s in sequences.items() if isinstance(s, dict)}


def compare(two_dir, alone_dirs, two_method, alone_method):
    two_csv = os.path.join(two_dir, "per_frame.csv")
    two = read_rows(two_csv, two_method, ("preprocess_ms", "optimize_ms", "right_error_mm",
                                          "left_error_mm", "hands_overlap_px"))
    alone, tracked, alone_csv_of = {}, {}, {}
    for alone_dir in alone_dirs:
        csv_path = os.path.join(alone_dir, "per_frame.csv")
        for name, frames in read_rows(csv_path, alone_method,
                                      ("error_mm", "preprocess_ms", "optimize_ms")).items():
            if name in alone:
                raise InputError(f"sequence {name} is in both {alone_csv_of[name]} and {csv_path}")
            alone[name], alone_csv_of[name] = frames, csv_path
        tracked.update(alone_sides(alone_dir, alone_method))
    alone_csv = " and ".join(os.path.join(d, "per_frame.csv") for d in alone_dirs)

    result = {"two_hands": {"out": two_dir, "method": two_method},
              "alone": {"out": ", ".join(alone_dirs), "method": alone_method},
              "sequences": {}}
    alone_used = []
    for seq, frames in two.items():
        overlap = {}
        for k, row in frames.items():
            px = number(row["hands_overlap_px"], "hands_overlap_px", two_csv, row["_line"], True)
            if px is None:
                raise InputError(
                    f"{two_csv}, line {row['_line']}: sequence {seq}, frame {k}: no "
                    "hands_overlap_px (is it a two-hand set, with annotations/hands_overlap.txt?)")
            overlap[k] = px
        seq_result = {}
        for side in SIDES:
            name = f"{seq}_{side}"
            if name not in alone:
                raise InputError(
                    f"{alone_csv}: no sequence {name} of method '{alone_method}' (the {side} hand "
                    f"of the two-hand sequence {seq} alone; sequences there: "
                    f"{', '.join(sorted(alone))})")
            alone_frames = alone[name]
            seq_csv = alone_csv_of[name]
            for k in sorted(frames):
                if k not in alone_frames:
                    raise InputError(f"{seq_csv}: sequence {name} has no frame {k} "
                                     f"(sequence {seq} of {two_csv} has it)")
            for k in sorted(alone_frames):
                if k not in frames:
                    raise InputError(f"{two_csv}: sequence {seq} has no frame {k} "
                                     f"(sequence {name} of {seq_csv} has it)")
            alone_used.append(name)
            pairs = {p: ([], []) for p in PARTS}
            unpaired = 0
            for k in sorted(frames):
                e2 = number(frames[k][f"{side}_error_mm"], f"{side}_error_mm", two_csv,
                            frames[k]["_line"])
                e1 = number(alone_frames[k]["error_mm"], "error_mm", seq_csv,
                            alone_frames[k]["_line"])
                if e2 is None or e1 is None:
                    unpaired += (e2 is None) != (e1 is None)
                    continue
                part = "overlap" if overlap[k] > 0 else "apart"
                pairs[part][0].append(e2)
                pairs[part][1].append(e1)
            hand = {p: part_json(*pairs[p]) for p in PARTS}
            hand["all"] = part_json(pairs["apart"][0] + pairs["overlap"][0],
                                    pairs["apart"][1] + pairs["overlap"][1])
            hand["alone_sequence"] = name
            hand["frames_scored_in_one_only"] = unpaired
            if name in tracked:
                hand["alone_tracked_side"] = tracked[name]
            seq_result[side] = hand
        result["sequences"][seq] = seq_result

    result["overall"] = overall_of(result["sequences"])
    # The single-hand tracker may track an alone hand as the other side (hands.side auto):
    # its error there is no single-hand reference. The overall figures without those too.
    wrong = [(s, h) for s, hands in result["sequences"].items() for h in SIDES
             if hands[h].get("alone_tracked_side") not in (None, h)]
    result["alone_wrong_side"] = [result["sequences"][s][h]["alone_sequence"] for s, h in wrong]
    if wrong:
        result["overall_without_alone_wrong_side"] = overall_of(
            result["sequences"], lambda s, h: (s, h) not in wrong)

    two_ms = [frame_ms(r, two_csv) for frames in two.values() for r in frames.values()]
    alone_ms = [frame_ms(r, alone_csv_of[name]) for name in alone_used
                for r in alone[name].values()]
    t, a = statistics.median(two_ms), statistics.median(alone_ms)
    result["frame_ms"] = {"two_hands_median": t, "alone_median": a, "ratio": ratio(t, a),
                          "two_hands_frames": len(two_ms), "alone_frames": len(alone_ms)}

    targets = {f"{part}_ratio": ratio_target(result["overall"], part) for part in PARTS}
    if wrong:
        for part in PARTS:
            targets[f"{part}_ratio"]["without_alone_wrong_side"] = ratio_target(
                result["overall_without_alone_wrong_side"], part)
    fr = result["frame_ms"]["ratio"]
    targets["frame_time_ratio"] = {"target": TARGETS["frame_time"], "value": fr,
                                   "met": fr is not None and fr <= TARGETS["frame_time"]}
    result["targets"] = targets
    return result


def cell(v, digits=2):
    return "–" if v is None else f"{v:.{digits}f}"


def markdown(r):
    out = ["# Two hands against each hand alone", "",
           f"Two hands: `{r['two_hands']['out']}` (method `{r['two_hands']['method']}`); each hand "
           f"alone: `{r['alone']['out']}` (method `{r['alone']['method']}`). Per sequence S and "
           "hand h, the two-hand tracker's mean fingertip error of hand h on frame k of S against "
           "the single-hand tracker's on frame k of S_h (the same scene with the other hand "
           "removed), over the frames both scored; apart: `hands_overlap_px` = 0, overlap: > 0. "
           "Ratio: two hands / alone. Overall: the mean over sequences (both: over every sequence "
           "and hand) of each part's means, and their ratio.", "",
           "| sequence | hand | apart frames | two hands (mm) | alone (mm) | ratio | overlap frames "
           "| two hands (mm) | alone (mm) | ratio |",
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    notes = []
    for seq, hands in r["sequences"].items():
        for side in SIDES:
            h = hands[side]
            a, o = h["apart"], h["overlap"]
            out.append(f"| {seq} | {side} | {a['frames']} | {cell(a['two_hands_mm'])} | "
                       f"{cell(a['alone_mm'])} | {cell(a['ratio'])} | {o['frames']} | "
                       f"{cell(o['two_hands_mm'])} | {cell(o['alone_mm'])} | {cell(o['ratio'])} |")
            if h.get("alone_tracked_side") not in (None, side):
                notes.append(f"{h['alone_sequence']} (a {side} hand) was tracked as a "
                             f"{h['alone_tracked_side']} hand by the single-hand tracker.")
            if h["frames_scored_in_one_only"]:
                notes.append(f"{seq}, {side}: {h['frames_scored_in_one_only']} frame(s) scored "
                             "by one run only, left out.")
    for who in SIDES + ("both",):
        a, o = r["overall"][who]["apart"], r["overall"][who]["overlap"]
        unit = "hand-seq." if who == "both" else "seq."
        out.append(f"| **overall** | {who} | {a['sequences']} {unit} | **{cell(a['two_hands_mm'])}** | "
                   f"**{cell(a['alone_mm'])}** | **{cell(a['ratio'])}** | {o['sequences']} {unit} | "
                   f"**{cell(o['two_hands_mm'])}** | **{cell(o['alone_mm'])}** | "
                   f"**{cell(o['ratio'])}** |")
    fm = r["frame_ms"]
    out += ["", f"Median frame time (preprocess + optimise, every frame): two hands "
                f"{cell(fm['two_hands_median'])} ms ({fm['two_hands_frames']} frames), one hand "
                f"alone {cell(fm['alone_median'])} ms ({fm['alone_frames']} frames): ratio "
                f"{cell(fm['ratio'])}.", ""]
    if "frame_ms_paired" in r:
        pm = r["frame_ms_paired"]
        out[-1:] = [f"These come from two runs made at different times. On a shared machine "
                    f"their difference is more than the effect, so the target is judged on the "
                    f"paired timing: `{pm['file']}` (`handtrack time-two-hands`: the same "
                    f"frames, each tracker in one process, the order rotating frame by frame). "
                    f"There the two hands take {cell(pm['two_hands_median'])} ms "
                    f"({pm['two_hands_frames']} frames) and one hand alone "
                    f"{cell(pm['alone_median'])} ms ({pm['alone_frames']} frames): ratio "
                    f"{cell(pm['ratio'])}.", ""]
        if "both_alone_median" in pm:
            out[-1:] = [f"Two single-hand trackers, one per hand (a frame's right alone plus its "
                        f"left alone), would take {cell(pm['both_alone_median'])} ms: "
                        f"{cell(pm['both_alone_ratio'])}x one hand. The two-hand tracker tried "
                        f"recovery on {100 * pm['tried_two_hands']:.1f}% of the frames (either "
                        f"hand), the hands alone on {100 * pm['tried_alone_either']:.1f}% (either "
                        f"hand).", ""]
    out += [f"Note: {n}" for n in notes] + ([""] if notes else [])
    t = r["targets"]
    out += ["## Targets", "", "| target | right | left | both | met |", "|---|---:|---:|---:|---|"]
    for part, label in (("apart", "apart: two hands / alone"),
                        ("overlap", "overlap: two hands / alone")):
        for x, what in ((t[f"{part}_ratio"], ""),
                        (t[f"{part}_ratio"].get("without_alone_wrong_side"),
                         ", without the alone sequences tracked as the wrong side")):
            if x is None:
                continue
            out.append(f"| {label} <= {x['target']:g} (each hand){what} | {cell(x['right'])} | "
                       f"{cell(x['left'])} | {cell(x['both'])} | "
                       f"{'met' if x['met'] else 'not met'} |")
    x = t["frame_time_ratio"]
    paired = " (paired)" if "frame_ms_paired" in r else ""
    out.append(f"| frame time{paired}: two hands / one hand <= {x['target']:g} | | | "
               f"{cell(x['value'])} | "
               f"{'met' if x['met'] else 'not met'} |")
    if r["alone_wrong_side"]:
        out += ["", f"The single-hand tracker tracked {', '.join(r['alone_wrong_side'])} as the "
                    "wrong side: their alone error is not a single-hand reference for the hand "
                    "(the rows \"without\" leave those sequence-hands out)."]
    return "\n".join(out) + "\n"


def use_paired_time(r, path):
    """Puts the paired timing of `handtrack time-two-hands` (a JSON file) in r and judges
    the frame time target on it."""
    try:
        with open(path) as f:
            paired = json.load(f)
        pm = {"file": path, "two_hands_median": float(paired["two_hands_median_ms"]),
              "alone_median": float(paired["one_hand_median_ms"]),
              "ratio": float(paired["ratio"]), "two_hands_frames": int(paired["two_hands_frames"]),
              "alone_frames": int(paired["one_hand_frames"])}
        if "both_alone_median_ms" in paired:  # older files lack them
            share = paired["recovery_tried_share"]
            pm.update(both_alone_median=float(paired["both_alone_median_ms"]),
                      both_alone_ratio=float(paired["both_alone_ratio"]),
                      tried_two_hands=float(share["two_hands"]),
                      tried_alone_either=float(share["alone_either_hand"]))
    except OSError as e:
        raise InputError(f"{path}: cannot be read ({e.strerror})")
    except (ValueError, KeyError, TypeError) as e:
        raise InputError(f"{path}: not an output of handtrack time-two-hands ({e!r})")
    r["frame_ms_paired"] = pm
    r["targets"]["frame_time_ratio"] = {"target": TARGETS["frame_time"], "value": pm["ratio"],
                                        "met": pm["ratio"] <= TARGETS["frame_time"],
                                        "measure": "paired"}


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("two_hand_out")
    p.add_argument("alone_out", nargs="+")
    p.add_argument("--two-hand-method", default="tracker")
    p.add_argument("--alone-method", default="tracker")
    p.add_argument("--paired-time", metavar="JSON",
                   help="the output of `handtrack time-two-hands`: the frame time target is "
                        "judged on its ratio")
    args = p.parse_args(argv)
    try:
        r = compare(args.two_hand_out, args.alone_out, args.two_hand_method, args.alone_method)
        if args.paired_time:
            use_paired_time(r, args.paired_time)
    except InputError as e:
        print(f"two_hands_vs_alone: {e}", file=sys.stderr)
        return 1
    with open(os.path.join(args.two_hand_out, "vs_alone.json"), "w") as f:
        json.dump(r, f, indent=2)
        f.write("\n")
    md = markdown(r)
    with open(os.path.join(args.two_hand_out, "vs_alone.md"), "w") as f:
        f.write(md)
    t = r["targets"]
    print(f"two_hands_vs_alone: apart {cell(t['apart_ratio']['both'])}x, overlap "
          f"{cell(t['overlap_ratio']['both'])}x, frame time {cell(t['frame_time_ratio']['value'])}x "
          f"-> {os.path.join(args.two_hand_out, 'vs_alone.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
