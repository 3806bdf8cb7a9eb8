#!/usr/bin/python3
"""Plots and an HTML report for the output folder of `handtrack eval`.

Usage: scripts/plot_results.py RESULTS_DIR

For the output folder of `handtrack track` (a diagnostics.csv and no per_frame.csv) it
writes fig_mask_iou.png alone: per sequence with hand masks, the model silhouette's IoU
against the mask over the frames (the diagnostics' mask_iou column), and with object
masks the same outside the held object (visible_mask_iou).

Reads from RESULTS_DIR:
  summary.json        (required) per-method, per-sequence accuracy and timing
  per_frame.csv       (required) one row per method, sequence and frame
  report.md           (optional) the markdown report written by handtrack
  contact_sheet.png   (optional) embedded in the HTML report as it is
  ablation/NAME/per_frame.csv, ablation/NAME/summary.json   (optional) one
                      folder per ablation configuration; in its per_frame.csv
                      the method column holds the configuration name
  ablation/order.txt  (optional) the configurations to plot in Fig. 6, in order
                      (the others, e.g. leave-one-out, are only in the table)
  ablation/ablation.md (optional) the markdown ablation table
  ablation_paper/...  (optional) the same for the paper's method as published
                      (`make ablation`: eval/configs/paper.json)

Writes into RESULTS_DIR:
  fig_mean_error.png       mean fingertip error per sequence and method (Fig. 5)
  fig_pct_below.png        % of frames below an error threshold (Table 1)
  fig_error_over_time.png  per-frame error of every sequence
  fig_frame_time.png       histograms of the per-frame time
  fig_failure_kinds.png    per method, the mean error split by how the failed frames failed
  fig_two_hands.png        of a two-hand dataset: per method, per sequence and hand, the
                           mean error on the frames where the hands overlap in the image
                           and on the others (summary.json's "hands")
  fig_ablation_flexex1.png error on flexex1 per configuration (Fig. 6), one panel
                           per ablation folder, only when there is one
  report.html              report.md (with its pictures), the figures and ablation.md
                           in one page

Reads from the source tree:
  results/paper_dexter1.json  the paper's figures (Table 1, the overall mean, the
                              timings): the one place they are written


Needs the standard library, numpy, matplotlib and Markdown (Debian's
/usr/bin/python3 with python3-matplotlib and python3-markdown). The galleries and
animations that report.md shows (pictures/, written by handtrack eval) are linked
from report.html by their relative paths, not embedded.
"""

import base64
import csv
import html
import json
import math
import os
import sys

import markdown
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.transforms as mtransforms  # noqa: E402
import numpy as np  # noqa: E402

DPI = 110
PAPER_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results",
                          "paper_dexter1.json")
SLOW_FAST_FRAME = 250
THRESHOLDS_MM = (15, 20, 25, 30)
ABLATION_SEQUENCE = "flexex1"
# The rows of `make eval` (eval/configs/README.md). Red is the paper's published figures.
FIXED_COLOURS = {"tracker": "tab:blue", "paper": "tab:purple", "baseline": "tab:gray"}
OTHER_COLOURS = [c for c in ["tab:orange", "tab:green", "tab:brown", "tab:pink", "tab:olive",
                             "tab:cyan", "tab:red"]
                 if c not in FIXED_COLOURS.values()]
# Legend labels: the primary row is the project's default tracker, "paper" the paper's method
# run here (not the paper's published figures, which are drawn in red).
METHOD_LABELS = {"tracker": "tracker (project default)", "paper": "paper (as published, run here)"}
# Ablation folders (`make ablation`) and what their base config is, one Fig. 6 panel each.
ABLATION_DIRS = [("ablation", "the project's default tracker"),
                 ("ablation_paper", "the paper's method as published")]

plt.rcParams.update({
    "font.size": 10,
    "axes.titlesize": 12,
    "axes.labelsize": 10,
    "legend.fontsize": 9,
    "figure.titlesize": 13,
    "axes.grid": True,
    "grid.alpha": 0.35,
})


class InputError(Exception):
    """A required input file is missing or unreadable."""


class Paper:
    """The paper's figures from results/paper_dexter1.json (all None when it is missing)."""

    def __init__(self, data):
        self.mean_mm = data.get("overall_mean_error_mm")
        timing = data.get("timing", {})
        self.preprocess_ms = timing.get("preprocess_ms")
        optimize = timing.get("optimize_ms", {})
        self.optimize_ms = (optimize.get("min"), optimize.get("max"))
        # {sequence: {threshold mm: % of frames below}}, Table 1
        self.pct_below = {}
        for seq, entry in data.get("sequences", {}).items():
            pct = {int(t): v for t, v in entry.get("pct_below_mm", {}).items() if v is not None}
            if pct:
                self.pct_below[seq] = pct

    def has_timing(self):
        return self.preprocess_ms is not None and None not in self.optimize_ms

    def time_note(self):
        if not self.has_timing():
            return "paper: no timings in results/paper_dexter1.json"
        low, high = self.optimize_ms
        return f"paper: {self.preprocess_ms:g} ms + {low:g}-{high:g} ms"

    def mean_label(self):
        return f"paper (Dexter 1): {self.mean_mm:.2f} mm"


def load_paper(path=PAPER_FILE):
    if not os.path.isfile(path):
        print(f"note: {path} not found, the paper's figures are left out")
        return Paper({})
    try:
        with open(path, encoding="utf-8") as f:
            return Paper(json.load(f))
    except (OSError, ValueError) as e:
        raise InputError(f"cannot read {path}: {e}") from e


# --------------------------------------------------------------------------
# Reading the inputs

def load_summary(path):
    if not os.path.isfile(path):
        raise InputError(f"{path} not found")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"cannot read {path}: {e}") from e


def _float_or_nan(text):
    text = (text or "").strip()
    if not text:
        return math.nan
    try:
        return float(text)
    except ValueError:
        return math.nan


def load_per_frame(path):
    """Returns {method: {sequence: {column: numpy array}}}, rows sorted by frame."""
    if not os.path.isfile(path):
        raise InputError(f"{path} not found")
    raw = {}
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            needed = {"method", "sequence", "frame", "error_mm"}
            if not reader.fieldnames or not needed <= set(reader.fieldnames):
                raise InputError(f"{path}: expected columns {sorted(needed)}, "
                                 f"got {reader.fieldnames}")
            for row in reader:
                key = (row["method"], row["sequence"])
                raw.setdefault(key, []).append(row)
    except OSError as e:
        raise InputError(f"cannot read {path}: {e}") from e

    data = {}
    for (method, seq), rows in raw.items():
        rows.sort(key=lambda r: int(r["frame"]))
        columns = {
            "frame": np.array([int(r["frame"]) for r in rows]),
            "error_mm": np.array([_float_or_nan(r.get("error_mm")) for r in rows]),
            "preprocess_ms": np.array([_float_or_nan(r.get("preprocess_ms")) for r in rows]),
            "optimize_ms": np.array([_float_or_nan(r.get("optimize_ms")) for r in rows]),
            "reinitialised": np.array([_float_or_nan(r.get("reinitialised")) == 1 for r in rows]),
            "lost": np.array([_float_or_nan(r.get("lost")) == 1 for r in rows]),
        }
        data.setdefault(method, {})[seq] = columns
    return data


def method_order(summary, per_frame):
    """Primary method first, then the others in report order (per_frame.csv's: summary.json
    sorts its methods by name), then any that only summary.json has."""
    primary = summary.get("method", "tracker")
    names = [primary] + list(per_frame) + list(summary.get("methods", {}))
    return list(dict.fromkeys(names))


def method_sequences(summary, method):
    """The per-sequence summary of one method ({} when unknown)."""
    entry = summary.get("methods", {}).get(method)
    if entry is not None:
        return entry.get("sequences", {})
    if method == summary.get("method", "tracker"):
        return summary.get("sequences", {})
    return {}


def colour_for(method, index):
    return FIXED_COLOURS.get(method, OTHER_COLOURS[index % len(OTHER_COLOURS)])


def method_label(method):
    return METHOD_LABELS.get(method, method)


def method_colours(methods):
    others = [m for m in methods if m not in FIXED_COLOURS]
    return {m: colour_for(m, others.index(m) if m in others else 0) for m in methods}


# --------------------------------------------------------------------------
# Figures

def save_figure(fig, path):
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(f"wrote {path}")
    return path


def add_slow_fast_line(ax, label=True):
    ax.axvline(SLOW_FAST_FRAME, color="k", linestyle="--", linewidth=0.9, alpha=0.7)
    if label:
        trans = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
        ax.text(SLOW_FAST_FRAME, 0.97, "slow | fast", transform=trans, ha="center",
                va="top", fontsize=8,
                bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.8))


def plot_mean_error(summary, methods, paper, out_path):
    """Fig. 5: grouped bars of the mean error per sequence, plus 'overall'."""
    sequences = sorted(summary.get("sequences", {}))
    methods = [m for m in methods if method_sequences(summary, m)]
    if not sequences or not methods:
        print("note: no per-sequence means in summary.json, skipping fig_mean_error.png")
        return None
    groups = sequences + ["overall"]
    colours = method_colours(methods)
    width = 0.8 / len(methods)
    x = np.arange(len(groups))

    fig, ax = plt.subplots(figsize=(max(8, 1.1 * len(groups) + 2), 5))
    top = 0.0
    for i, method in enumerate(methods):
        per_seq = method_sequences(summary, method)
        values = [per_seq.get(s, {}).get("mean_error_mm", math.nan) for s in sequences]
        values.append(float(np.nanmean(values)) if not all(map(math.isnan, values)) else math.nan)
        bars = ax.bar(x - 0.4 + width * (i + 0.5), values, width, label=method_label(method),
                      color=colours[method], edgecolor="black", linewidth=0.4)
        if i == 0 or method == "paper":  # the primary, and the reproduction beside it
            ax.bar_label(bars, fmt="%.1f", padding=2, fontsize=8,
                         bbox=dict(fc="white", ec="none", alpha=0.8, pad=0.5))
        top = max(top, np.nanmax(values))
    if paper.mean_mm is not None:
        ax.axhline(paper.mean_mm, color="tab:red", linestyle="--", linewidth=1.2,
                   label=paper.mean_label())
    ax.axvline(len(sequences) - 0.5, color="k", linewidth=0.6, alpha=0.5)
    ax.set_xticks(x)
    ax.set_xticklabels(groups)
    ax.set_ylabel("mean fingertip error (mm)")
    ax.set_ylim(0, max(top, paper.mean_mm or 0) * 1.25)
    ax.set_title(f"Mean fingertip error per sequence ({summary.get('dataset', '?')}); "
                 "overall = mean of sequences")
    ax.grid(axis="x", visible=False)
    ax.legend(loc="upper center", ncol=min(len(methods) + 1, 3), frameon=True)
    fig.tight_layout()
    return save_figure(fig, out_path)


FAILURE_KINDS = [("mirrored", "tab:red"), ("misnamed", "tab:orange"),
                 ("displaced", "tab:olive"), ("other", "tab:purple")]


def plot_failure_kinds(summary, methods, out_path):
    """Per method a panel: per sequence (and overall, over all frames) the mean error split
    into the frames under 25 mm and each kind of failed frame (eval/failure_kinds.h):
    which failures cost what. The baseline, which never tracks, is left out."""
    sequences = sorted(summary.get("sequences", {}))
    panels = []
    for method in methods:
        per_seq = method_sequences(summary, method)
        if method == "baseline" or not all("failure_detection" in per_seq.get(s, {})
                                           for s in sequences):
            continue
        panels.append((method, per_seq))
    if not sequences or not panels:
        print("note: no failure kinds in summary.json, skipping fig_failure_kinds.png")
        return None
    overall = {m: summary.get("methods", {}).get(m, {}).get("overall", {}) for m, _ in panels}
    groups = sequences + ["all frames"]
    fig, axes = plt.subplots(1, len(panels), figsize=(max(7, 4.5 * len(panels)), 4.5),
                             squeeze=False)
    for ax, (method, per_seq) in zip(axes[0], panels):
        entries = [per_seq[s] for s in sequences]
        totals = [e["mean_error_mm"] for e in entries]
        kinds = [e["failure_detection"]["failed_kinds"] for e in entries]
        whole = overall[method]
        if "failure_detection" in whole:
            totals.append(whole.get("mean_error_mm_all_frames", math.nan))
            kinds.append(whole["failure_detection"]["failed_kinds"])
        x = np.arange(len(totals))
        failed = [sum(k[name]["mean_error_part_mm"] for name, _ in FAILURE_KINDS) for k in kinds]
        bottom = np.array([t - f for t, f in zip(totals, failed)])
        ax.bar(x, bottom, 0.7, color="lightsteelblue", edgecolor="black", linewidth=0.4,
               label="frames under 25 mm")
        for name, colour in FAILURE_KINDS:
            part = np.array([k[name]["mean_error_part_mm"] for k in kinds])
            ax.bar(x, part, 0.7, bottom=bottom, color=colour, edgecolor="black",
                   linewidth=0.4, label=name)
            bottom = bottom + part
        ax.set_xticks(x)
        ax.set_xticklabels(groups[:len(totals)], rotation=45, ha="right")
        ax.set_ylabel("mean fingertip error (mm)")
        ax.set_title(method_label(method))
        ax.grid(axis="x", visible=False)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=9)
    fig.suptitle(f"How the failed frames failed ({summary.get('dataset', '?')}): each "
                 "kind's part of the mean error")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return save_figure(fig, out_path)


HAND_COLOURS = {"right": "tab:blue", "left": "tab:orange"}


def plot_two_hands(summary, methods, out_path):
    """Per method with per-hand scores, a panel: per sequence (and overall) and hand, the
    mean error on the frames apart and on the overlap frames (hatched); None without any."""
    panels = []
    for method in methods:
        per_seq = method_sequences(summary, method)
        if any("hands" in v for v in per_seq.values()):
            panels.append((method, per_seq))
    if not panels:
        return None
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 3.6 * len(panels)), squeeze=False)
    for ax, (method, per_seq) in zip(axes[:, 0], panels):
        sequences = sorted(s for s, v in per_seq.items() if "hands" in v)
        overall = (summary.get("methods", {}).get(method, {}).get("overall", {}).get("hands", {}))
        groups = sequences + ["overall"]
        x = np.arange(len(groups))
        width = 0.2
        top = 0.0
        for h, hand in enumerate(("right", "left")):
            for p, part in enumerate(("apart", "overlap")):
                values = []
                for seq in sequences:
                    v = per_seq[seq]["hands"].get(hand, {})
                    frames = v.get(part, {}).get("frames", 0) if v.get("reported_frames") else 0
                    values.append(v[part]["mean_error_mm"] if frames else math.nan)
                o = overall.get(hand, {})
                values.append(o[part]["mean_error_mm"] if o.get(part, {}).get("frames") else
                              math.nan)
                offset = -0.4 + width * (2 * h + p + 0.5)
                bars = ax.bar(x + offset, values, width, color=HAND_COLOURS[hand],
                              hatch="//" if part == "overlap" else None, edgecolor="black",
                              linewidth=0.4, label=f"{hand} hand, {part}")
                ax.bar_label(bars, fmt="%.0f", padding=1, fontsize=7)
                if not all(map(math.isnan, values)):
                    top = max(top, np.nanmax(values))
            for i, seq in enumerate(sequences):
                if not per_seq[seq]["hands"].get(hand, {}).get("reported_frames"):
                    ax.text(x[i] - 0.4 + width * (2 * h + 1), 1, "unscored", rotation=90,
                            ha="center", va="bottom", fontsize=7)
        ax.axvline(len(sequences) - 0.5, color="k", linewidth=0.6, alpha=0.5)
        ax.set_xticks(x)
        ax.set_xticklabels(groups)
        ax.set_ylabel("mean fingertip error (mm)")
        ax.set_ylim(0, max(top, 1) * 1.25)
        ax.set_title(f"{method}: each hand on the frames apart and where the "
                     "hands overlap (hatched)", fontsize=10)
        ax.grid(axis="x", visible=False)
        ax.legend(loc="upper left", ncol=4, fontsize=8, frameon=True)
    fig.tight_layout()
    return save_figure(fig, out_path)


def plot_pct_below(per_frame, primary, paper, out_path):
    """Table 1 as a curve: % of frames with error below x mm, per sequence; the paper's
    Table 1 as points in the colour of the same sequence's curve."""
    sequences = per_frame.get(primary, {})
    if not sequences:
        print(f"note: no rows for method '{primary}' in per_frame.csv, skipping fig_pct_below.png")
        return None
    xs = np.arange(0.0, 50.0 + 1e-9, 0.5)
    fig, ax = plt.subplots(figsize=(9, 5.5))
    everything = []
    for i, seq in enumerate(sorted(sequences)):
        errors = sequences[seq]["error_mm"]
        errors = errors[~np.isnan(errors)]
        if errors.size == 0:
            continue
        everything.append(errors)
        # Explicit colours: the paper's points must not advance the colour cycle.
        colour = f"C{i % 10}"
        ax.plot(xs, [100.0 * np.mean(errors < x) for x in xs], linewidth=1.4, color=colour,
                label=f"{seq} (n={errors.size})")
        if seq in paper.pct_below:
            points = sorted(paper.pct_below[seq].items())
            ax.plot([t for t, _ in points], [v for _, v in points], linestyle="none",
                    marker="o", markersize=6, markerfacecolor="white",
                    markeredgecolor=colour, markeredgewidth=1.6, zorder=5)
    if paper.pct_below:
        ax.plot([], [], linestyle="none", marker="o", markerfacecolor="white",
                markeredgecolor="black", markeredgewidth=1.6,
                label="paper's Table 1 (real Dexter 1), same colour")
    if everything:
        errors = np.concatenate(everything)
        ax.plot(xs, [100.0 * np.mean(errors < x) for x in xs], color="black",
                linewidth=2.4, label="all frames")
    for t in THRESHOLDS_MM:
        ax.axvline(t, color="k", linestyle=":", linewidth=1.0)
    trans = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
    for t in THRESHOLDS_MM:
        ax.text(t, 0.01, f"{t}", transform=trans, ha="center", va="bottom", fontsize=8,
                bbox=dict(fc="white", ec="none", pad=1))
    ax.set_xlim(0, 50)
    ax.set_ylim(0, 101)
    ax.set_xlabel("error threshold x (mm)")
    ax.set_ylabel("% of labelled frames with error < x")
    ax.set_title(f"{primary}: share of frames below an error threshold")
    ax.legend(loc="lower right")
    fig.tight_layout()
    return save_figure(fig, out_path)


def error_ylim(per_frame, methods):
    values = [cols["error_mm"] for m in methods for cols in per_frame.get(m, {}).values()]
    values = np.concatenate(values) if values else np.array([])
    values = values[~np.isnan(values)]
    if values.size == 0:
        return 100.0
    return float(min(100.0, np.percentile(values, 99))) * 1.05


def plot_error_over_time(per_frame, methods, primary, out_path):
    """Per-frame error, one subplot per sequence, re-initialisations marked."""
    methods = [m for m in methods if m in per_frame]
    sequences = sorted({s for m in methods for s in per_frame[m]})
    if not sequences:
        print("note: per_frame.csv has no rows, skipping fig_error_over_time.png")
        return None
    ncols = 2 if len(sequences) > 1 else 1
    nrows = math.ceil(len(sequences) / ncols)
    height = 2.6 * nrows + 0.6
    fig, axes = plt.subplots(nrows, ncols, figsize=(7 * ncols, height),
                             sharey=True, squeeze=False)
    colours = method_colours(methods)
    ytop = error_ylim(per_frame, methods)
    for ax, seq in zip(axes.flat, sequences):
        for method in methods:
            cols = per_frame[method].get(seq)
            if cols is None:
                continue
            ax.plot(cols["frame"], cols["error_mm"], color=colours[method],
                    linewidth=0.9 if method == primary else 0.8, label=method_label(method),
                    zorder=3 if method == primary else 2)
        cols = per_frame.get(primary, {}).get(seq)
        if cols is not None and cols["reinitialised"].any():
            trans = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
            frames = cols["frame"][cols["reinitialised"]]
            ax.plot(frames, np.full(frames.size, 0.03), linestyle="none", marker="|",
                    markersize=7, color="red", transform=trans,
                    label=f"{primary} re-initialised", zorder=4)
        add_slow_fast_line(ax)
        ax.set_title(seq, fontsize=11)
        ax.set_ylim(0, ytop)
        ax.set_xlim(left=0)
        ax.set_xlabel("frame")
        ax.set_ylabel("error (mm)")
    for ax in list(axes.flat)[len(sequences):]:
        ax.set_visible(False)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    ncol = min(len(labels), 3)
    legend_rows = math.ceil(len(labels) / ncol)
    fig.legend(handles, labels, loc="upper right", ncol=ncol, frameon=True)
    fig.suptitle("Per-frame fingertip error (y clipped at the 99th percentile, max 100 mm)",
                 x=0.01, ha="left")
    fig.tight_layout(rect=(0, 0, 1, 1 - (0.15 + 0.25 * legend_rows) / height))
    return save_figure(fig, out_path)


def log_bins(values, count=60):
    low, high = max(values.min(), 1e-3), values.max()
    if high <= low:
        high = low * 10
    return np.logspace(np.log10(low), np.log10(high), count)


def plot_frame_time(per_frame, primary, summary, paper, out_path):
    """Histograms of the per-frame time: total, and preprocessing vs optimisation."""
    sequences = per_frame.get(primary, {})
    if not sequences:
        print(f"note: no rows for method '{primary}' in per_frame.csv, skipping fig_frame_time.png")
        return None
    pre = np.concatenate([c["preprocess_ms"] for c in sequences.values()])
    opt = np.concatenate([c["optimize_ms"] for c in sequences.values()])
    total = pre + opt
    total = total[np.isfinite(total) & (total > 0)]
    if total.size == 0:
        print(f"note: method '{primary}' has no positive frame times, skipping fig_frame_time.png")
        return None

    fig, (ax_total, ax_parts) = plt.subplots(1, 2, figsize=(13, 5))
    median, p95 = np.median(total), np.percentile(total, 95)
    ax_total.hist(total, bins=log_bins(total), color="tab:blue", alpha=0.8)
    ax_total.axvline(median, color="black", linestyle="--", label=f"median {median:.2f} ms")
    ax_total.axvline(p95, color="tab:red", linestyle="--", label=f"p95 {p95:.2f} ms")
    ax_total.set_xscale("log")
    ax_total.set_xlabel("preprocess + optimise time per frame (ms, log scale)")
    ax_total.set_ylabel("frames")
    ax_total.set_title(f"{primary}: time per frame ({total.size} frames)")
    ax_total.legend(loc="upper right")

    for values, colour, name in ((pre, "tab:green", "preprocess"),
                                 (opt, "tab:orange", "optimise")):
        values = values[np.isfinite(values) & (values > 0)]
        if values.size == 0:
            continue
        ax_parts.hist(values, bins=log_bins(np.concatenate([pre[pre > 0], opt[opt > 0]])),
                      color=colour, alpha=0.6,
                      label=f"{name}: median {np.median(values):.2f} ms, "
                            f"p95 {np.percentile(values, 95):.2f} ms")
    if paper.has_timing():
        low, high = paper.optimize_ms
        ax_parts.axvline(paper.preprocess_ms, color="tab:green", linestyle=":", linewidth=1.5,
                         label=f"paper preprocess: {paper.preprocess_ms:g} ms")
        ax_parts.axvspan(low, high, color="tab:orange", alpha=0.25,
                         label=f"paper optimise: {low:g}-{high:g} ms")
    ax_parts.set_xscale("log")
    ax_parts.set_xlabel("time per frame (ms, log scale)")
    ax_parts.set_ylabel("frames")
    ax_parts.set_title("preprocessing and optimisation")
    ax_parts.legend(loc="upper right")
    for ax in (ax_total, ax_parts):
        ax.text(0.02, 0.97, paper.time_note(), transform=ax.transAxes, ha="left", va="top",
                fontsize=9, bbox=dict(boxstyle="round", fc="lightyellow", ec="0.6"))
    fig.suptitle(f"Frame time ({summary.get('dataset', '?')}, one core)")
    fig.tight_layout()
    return save_figure(fig, out_path)


# --------------------------------------------------------------------------
# Ablation

def ablation_configurations(ablation_dir):
    """Configuration folders (with a per_frame.csv): those order.txt lists, in its order, or all."""
    found = sorted(d for d in os.listdir(ablation_dir)
                   if os.path.isfile(os.path.join(ablation_dir, d, "per_frame.csv")))
    order_path = os.path.join(ablation_dir, "order.txt")
    if not os.path.isfile(order_path):
        return found
    with open(order_path, encoding="utf-8") as f:
        listed = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    for name in listed:
        if name not in found:
            folder = os.path.basename(ablation_dir)
            print(f"note: {folder}/order.txt lists '{name}' but {folder}/{name}/per_frame.csv "
                  "is missing")
    return [name for name in listed if name in found]


def ablation_rows(ablation_dir, name, sequence):
    """The per-frame columns of one configuration on one sequence, or None."""
    per_frame = load_per_frame(os.path.join(ablation_dir, name, "per_frame.csv"))
    if name in per_frame:
        method = name
    else:
        summary_path = os.path.join(ablation_dir, name, "summary.json")
        primary = load_summary(summary_path).get("method") if os.path.isfile(summary_path) else None
        method = primary if primary in per_frame else next(iter(sorted(per_frame)), None)
        if method is not None:
            print(f"note: {os.path.basename(ablation_dir)}/{name}/per_frame.csv has no method "
                  f"'{name}', using '{method}'")
    if method is None:
        return None
    return per_frame[method].get(sequence)


def plot_ablation_panel(ax, ablation_dir, title, paper):
    """One panel of Fig. 6: per-frame error on flexex1, one line per configuration of one
    ablation folder; returns the errors drawn (None when there are none)."""
    folder = os.path.basename(ablation_dir)
    names = ablation_configurations(ablation_dir)
    if not names:
        print(f"note: {folder}/ has no configuration folders, no panel for it")
        return None
    cmap = plt.get_cmap("tab10" if len(names) <= 10 else "tab20")
    drawn = []
    for i, name in enumerate(names):
        try:
            cols = ablation_rows(ablation_dir, name, ABLATION_SEQUENCE)
        except InputError as e:
            print(f"note: skipping ablation configuration '{name}': {e}")
            continue
        if cols is None:
            print(f"note: {folder}/{name} has no sequence {ABLATION_SEQUENCE}, skipped")
            continue
        errors = cols["error_mm"]
        ax.plot(cols["frame"], errors, color=cmap(i % cmap.N), linewidth=1.0, alpha=0.9,
                label=f"{name} (mean {np.nanmean(errors):.1f} mm)")
        drawn.append(errors[~np.isnan(errors)])
    if not drawn:
        print(f"note: no configuration of {folder}/ has {ABLATION_SEQUENCE}, no panel for it")
        return None
    if paper.mean_mm is not None:
        ax.axhline(paper.mean_mm, color="tab:red", linestyle=":", linewidth=1,
                   label=paper.mean_label())
    add_slow_fast_line(ax)
    ax.set_xlim(left=0)
    ax.set_ylabel("fingertip error (mm)")
    ax.set_title(f"{title} ({folder}/)")
    ax.legend(loc="upper left", ncol=2 if len(drawn) > 5 else 1)
    return np.concatenate(drawn)


def plot_ablation(panels, paper, out_path):
    """Fig. 6: per-frame error on flexex1, one line per configuration, one panel per
    ablation folder; panels = [(folder path, title)]."""
    fig, axes = plt.subplots(len(panels), 1, figsize=(12, 5.5 * len(panels)), sharex=True,
                             sharey=True, squeeze=False)
    values = []
    for ax, (ablation_dir, title) in zip(axes[:, 0], panels):
        drawn = plot_ablation_panel(ax, ablation_dir, title, paper)
        if drawn is None:
            ax.set_visible(False)
        else:
            values.append(drawn)
    if not values:
        plt.close(fig)
        print(f"note: no ablation configuration has {ABLATION_SEQUENCE}, "
              "skipping fig_ablation_flexex1.png")
        return None
    values = np.concatenate(values)
    axes[0, 0].set_ylim(0, min(100.0, np.percentile(values, 99)) * 1.05 if values.size else 100)
    axes[-1, 0].set_xlabel("frame")
    fig.suptitle(f"Ablation: per-frame error on {ABLATION_SEQUENCE}")
    fig.tight_layout()
    return save_figure(fig, out_path)


# --------------------------------------------------------------------------
# Markdown -> HTML

def markdown_to_html(text):
    """Python-Markdown (Debian's python3-markdown) with pipe tables and fenced code."""
    return markdown.markdown(text, extensions=["tables", "fenced_code"], output_format="html")


# --------------------------------------------------------------------------
# HTML report

CSS = """
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; max-width: 1200px;
       margin: 2em auto; padding: 0 1em; color: #222; line-height: 1.45; }
h1, h2, h3 { border-bottom: 1px solid #ddd; padding-bottom: .2em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 4px 8px; vertical-align: top; }
th { background: #f0f0f0; text-align: left; }
tbody tr:nth-child(even) { background: #fafafa; }
code { font-family: Menlo, Consolas, monospace; font-size: 0.85em; background: #f4f4f4;
       padding: 1px 3px; border-radius: 3px; word-break: break-all; }
pre { background: #f4f4f4; padding: 0.8em; overflow: auto; max-height: 30em; border-radius: 4px; }
pre code { background: none; padding: 0; word-break: normal; }
figure { margin: 1.5em 0; }
figure img, p img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #555; margin-top: .3em; }
"""


def read_text(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def figure_html(path, caption):
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode("ascii")
    alt = html.escape(os.path.basename(path))
    return (f'<figure><img src="data:image/png;base64,{data}" alt="{alt}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def write_html(results_dir, figures, ablation_figures, summary):
    """figures / ablation_figures: lists of (png path, caption)."""
    parts = []
    report_md = os.path.join(results_dir, "report.md")
    if os.path.isfile(report_md):
        parts.append(markdown_to_html(read_text(report_md)))
    else:
        print(f"note: {report_md} not found, report.html has the figures only")
        parts.append("<h1>Fingertip accuracy</h1>")
    if figures:
        parts.append("<h2>Figures</h2>")
        parts.extend(figure_html(p, c) for p, c in figures)
    tables = [(os.path.join(folder, "ablation.md"), title)
              for folder, title in ablation_folders(results_dir)]
    tables = [(path, title) for path, title in tables if os.path.isfile(path)]
    if tables or ablation_figures:
        parts.append('<hr>\n<section id="ablation">')
        if not tables:
            parts.append("<h1>Ablation</h1>")
        for path, title in tables:
            # The table's own heading ("# Term ablation") names its base configuration.
            text = read_text(path)
            if text.startswith("# "):
                heading, _, rest = text.partition("\n")
                text = f"{heading} of {title}\n{rest}"
            parts.append(markdown_to_html(text))
        parts.extend(figure_html(p, c) for p, c in ablation_figures)
        parts.append("</section>")
    title = html.escape(f"handtrack results: {summary.get('dataset', '?')} "
                        f"({summary.get('git', '?')})")
    page = ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>{title}</title>\n<style>{CSS}</style>\n</head>\n<body>\n"
            + "\n".join(parts) + "\n</body>\n</html>\n")
    out_path = os.path.join(results_dir, "report.html")
    with open(out_path, "w", encoding="utf-8") as f:
        f.write(page)
    print(f"wrote {out_path}")


# --------------------------------------------------------------------------

def make_figures(results_dir, summary, per_frame, paper):
    """Writes figures 1-4; returns [(path, caption)] of those written."""
    primary = summary.get("method", "tracker")
    methods = method_order(summary, per_frame)
    paper_line = (f" Dashed line: the paper's {paper.mean_mm:.2f} mm on Dexter 1 (cf. the paper's "
                  "Fig. 5)." if paper.mean_mm is not None else "")
    paper_points = (" Circles: the paper's Table 1 on real Dexter 1, in the colour of the same "
                    "sequence." if paper.pct_below else "")
    jobs = [
        (lambda p: plot_mean_error(summary, methods, paper, p), "fig_mean_error.png",
         "Mean fingertip error per sequence and method; the 'overall' group is the mean "
         "over sequences." + paper_line),
        (lambda p: plot_pct_below(per_frame, primary, paper, p), "fig_pct_below.png",
         f"Share of labelled frames of '{primary}' with error below x mm, per sequence; "
         "dotted lines at the thresholds of the paper's Table 1." + paper_points),
        (lambda p: plot_error_over_time(per_frame, methods, primary, p), "fig_error_over_time.png",
         f"Per-frame error over time; red ticks mark frames where '{primary}' re-initialised. "
         f"Frame {SLOW_FAST_FRAME} separates the slow and fast parts."),
        (lambda p: plot_frame_time(per_frame, primary, summary, paper, p), "fig_frame_time.png",
         f"Per-frame time of '{primary}' (preprocess + optimise), and the two parts "
         f"separately. {paper.time_note()}."),
        (lambda p: plot_failure_kinds(summary, methods, p), "fig_failure_kinds.png",
         "Each method's mean error per sequence, split into its frames under 25 mm and its "
         "failed frames by how they failed (report.md's \"How the failed frames failed\", "
         "eval/failure_kinds.h); the last bar is over all frames."),
        (lambda p: plot_two_hands(summary, methods, p), "fig_two_hands.png",
         "Two hands: per method, sequence and hand, the mean error on the frames where the "
         "hands are apart in the image and where they overlap (hatched); overall = over all "
         "those frames. A single-hand method's other hand is unscored."),
    ]
    written = []
    for plot, name, caption in jobs:
        path = plot(os.path.join(results_dir, name))
        if path:
            written.append((path, caption))
    contact_sheet = os.path.join(results_dir, "contact_sheet.png")
    if os.path.isfile(contact_sheet):
        written.append((contact_sheet, "Contact sheet of the dataset."))
    return written


def ablation_folders(results_dir):
    """[(folder path, title)] of the ablation folders present, in ABLATION_DIRS order."""
    return [(os.path.join(results_dir, d), title) for d, title in ABLATION_DIRS
            if os.path.isdir(os.path.join(results_dir, d))]


def make_ablation_figures(results_dir, paper):
    panels = ablation_folders(results_dir)
    if not panels:
        print("note: no ablation/ folder, skipping fig_ablation_flexex1.png")
        return []
    path = plot_ablation(panels, paper, os.path.join(results_dir, "fig_ablation_flexex1.png"))
    if not path:
        return []
    return [(path, f"Per-frame error on {ABLATION_SEQUENCE} for each ablation configuration "
                   f"(cf. the paper's Fig. 6): {'; '.join(t for _, t in panels)}.")]


def plot_mask_iou(diagnostics_path, out_path):
    """Per sequence, the mask IoU (and the visible mask IoU, when there is one) over the
    frames; None when no sequence has masks."""
    columns = {"mask_iou": ("mask IoU", "tab:blue"),
               "visible_mask_iou": ("outside the object", "tab:green")}
    rows = {}
    try:
        with open(diagnostics_path, newline="", encoding="utf-8") as f:
            for row in csv.DictReader(f):
                values = tuple(_float_or_nan(row.get(c)) for c in columns)
                rows.setdefault(row["sequence"], []).append((int(row["frame"]),) + values)
    except (OSError, KeyError, ValueError) as e:
        raise InputError(f"cannot read {diagnostics_path}: {e}") from e
    rows = {k: np.array(sorted(v)) for k, v in rows.items()
            if any(not math.isnan(r[1]) for r in v)}
    if not rows:
        return None
    fig, axes = plt.subplots(len(rows), 1, figsize=(9, 2.4 * len(rows)), squeeze=False)
    for ax, (seq, values) in zip(axes[:, 0], sorted(rows.items())):
        frames = values[:, 0]
        titles = []
        for k, (label, colour) in enumerate(columns.values()):
            iou = values[:, 1 + k]
            if np.all(np.isnan(iou)):
                continue
            good = np.mean(iou >= 0.6) * 100
            ax.plot(frames, iou, lw=0.8, color=colour, label=label)
            titles.append(f"{label} median {np.nanmedian(iou):.3f}, {good:.1f}% >= 0.6")
        ax.axhline(0.6, color="tab:red", lw=0.8, ls="--")
        ax.set_ylim(0, 1)
        ax.set_xlim(frames[0], frames[-1])
        ax.set_ylabel("IoU")
        ax.set_title(f"{seq}: " + "; ".join(titles), fontsize=9)
        if len(titles) > 1:
            ax.legend(loc="lower right", fontsize=8)
    axes[-1, 0].set_xlabel("frame")
    fig.tight_layout()
    return save_figure(fig, out_path)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    results_dir = argv[1]
    try:
        if not os.path.isdir(results_dir):
            raise InputError(f"results folder {results_dir} not found")
        diagnostics = os.path.join(results_dir, "diagnostics.csv")
        if os.path.isfile(diagnostics) and not os.path.isfile(
                os.path.join(results_dir, "per_frame.csv")):
            plot_mask_iou(diagnostics, os.path.join(results_dir, "fig_mask_iou.png"))
            return 0
        if not os.path.isfile(os.path.join(results_dir, "summary.json")) and any(
                os.path.isdir(os.path.join(results_dir, d)) for d, _ in ABLATION_DIRS):
            # `make ablation` before any `make eval` into the folder: its figure alone.
            make_ablation_figures(results_dir, load_paper())
            return 0
        summary = load_summary(os.path.join(results_dir, "summary.json"))
        per_frame = load_per_frame(os.path.join(results_dir, "per_frame.csv"))
        paper = load_paper()
    except InputError as e:
        print(f"plot_results: error: {e}", file=sys.stderr)
        return 1
    figures = make_figures(results_dir, summary, per_frame, paper)
    ablation_figures = make_ablation_figures(results_dir, paper)
    write_html(results_dir, figures, ablation_figures, summary)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
