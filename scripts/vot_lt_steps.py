#!/usr/bin/env python3
"""From our vot_lt to the VOT toolkit's long-term F, one rule at a time (docs/vot.md).

Reads a run folder of `rgbdbench run` (manifest.json + jobs/) and prints, per variant, the
long-term F (Pr / Re) after each step:
  0 vot_lt          our definition (LongTermScores.h)
  1 +frame 1        frame 1 is the toolkit's initialisation: empty region, confidence 0, visible
  2 +all frames     every frame with confidence >= tau is selected, absent reports too
  3 +pixel overlap  boxes rounded to float32 pixels, rasterised and bounded by the image
  4 +98 thresholds  the toolkit's sampled thresholds (= vot_lt_toolkit)
An independent transcription (standard library only) of vot/analysis/longterm.py and
vot/region/raster.py, to cross-check metrics/VotToolkitLongTerm.cpp. Usage:
  scripts/vot_lt_steps.py RUN_DIR [--dataset NAME]
"""
import argparse
import json
import math
import os
import struct
import sys


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def present(box):
    return box is not None and all(v is not None and math.isfinite(v) for v in box)


def iou(a, b):  # continuous IoU (metrics/Overlap.cpp)
    aw, ah, bw, bh = max(0, a[2]), max(0, a[3]), max(0, b[2]), max(0, b[3])
    if aw * ah == 0 or bw * bh == 0:
        return 0.0
    w = max(0.0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    h = max(0.0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    inter = w * h
    return inter / (aw * ah + bw * bh - inter)


def toolkit_overlap(a, b, size):  # vot/region/raster.py _calculate_overlap, rectangles
    def rect(box):
        return [round(f32(v)) for v in box] if present(box) else None

    def bounds(r):
        return (r[0], r[1], r[0] + r[2] - 1, r[1] + r[3] - 1) if r else (0, 0, 0, 0)

    ra, rb = rect(a), rect(b)
    ba, bb = bounds(ra), bounds(rb)
    u = (min(ba[0], bb[0]), min(ba[1], bb[1]), max(ba[2], bb[2]), max(ba[3], bb[3]))
    if u[0] >= u[2] or u[1] >= u[3]:
        return 1.0
    r = (max(0, u[0]), max(0, u[1]), min(size[0] - 1, u[2]), min(size[1] - 1, u[3]))
    if r[0] >= r[2] or r[1] >= r[3]:
        return 0.0

    def pixels(rr):
        if not rr:
            return set()
        x0, y0, x1, y1 = rr[0], rr[1], rr[0] + rr[2] - 1, rr[1] + rr[3] - 1
        if x0 > r[2] or x1 < r[0] or y0 > r[3] or y1 < r[1]:
            return None
        return (max(x0, r[0]), max(y0, r[1]), min(x1, r[2]), min(y1, r[3]))

    def area(p):
        return 0 if not p or p[2] < p[0] or p[3] < p[1] else (p[2] - p[0] + 1) * (p[3] - p[1] + 1)

    pa, pb = pixels(ra), pixels(rb)
    inter = 0
    if area(pa) and area(pb):
        w = min(pa[2], pb[2]) - max(pa[0], pb[0]) + 1
        h = min(pa[3], pb[3]) - max(pa[1], pb[1]) + 1
        inter = w * h if w > 0 and h > 0 else 0
    union = area(pa) + area(pb) - inter
    return inter / union if union > 0 else 0.0


def sampled_thresholds(scores, resolution=100):  # longterm.py determine_thresholds
    scores = sorted([s for s in scores if not math.isnan(s)], reverse=True)
    inner = resolution - 2
    if len(scores) > inner:
        delta = math.floor(len(scores) / inner)
        step = (len(scores) - 2 * delta) / (inner - 1)
        idx = [round(delta + i * step) for i in range(inner - 1)] + [len(scores) - delta]
        scores = [scores[i] for i in idx]
    return [math.inf] + scores + [-math.inf]


def frames_of(gt, boxes, conf, size, step):
    """Per frame (visible, selectable, overlap, confidence) under the rules up to `step`."""
    out = []
    for i, (g, p) in enumerate(zip(gt, boxes)):
        c = conf[i] if conf else (1.0 if present(p) else 0.0)
        if step >= 1 and i == 0:
            p, c = None, 0.0
        visible, reported = present(g), present(p)
        if step >= 3:
            o = toolkit_overlap(p, g, size)
        elif visible and reported:
            o = iou(g, p)
        elif not visible and not reported:
            o = 1.0  # the toolkit's two empty regions (only selected from step 2 on)
        else:
            o = 0.0
        out.append((visible, reported or step >= 2, o, c))
    return out


def curve(sequences, thresholds):
    pr = [0.0] * len(thresholds)
    re = [0.0] * len(thresholds)
    for frames in sequences:
        visible = sum(1 for f in frames if f[0])
        for t, tau in enumerate(thresholds):
            sel = [f[2] for f in frames if f[1] and f[3] >= tau]
            if not sel:
                p, r = 1.0, 0.0
            else:
                p = sum(sel) / len(sel)
                r = sum(sel) / visible if visible else (math.inf if sum(sel) > 0 else math.nan)
            pr[t] += p
            re[t] += r
    n = len(sequences)
    best = None
    for t in range(len(thresholds)):
        p, r = pr[t] / n, re[t] / n
        f = 2 * p * r / (p + r) if p + r != 0 else math.nan
        if not math.isnan(f) and (best is None or f > best[0]):
            best = (f, p, r)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run")
    parser.add_argument("--dataset", help="only the sequences of this dataset of the run")
    args = parser.parse_args()
    manifest = json.load(open(os.path.join(args.run, "manifest.json")))
    sequences = [s for s in manifest["sequences"]
                 if s["ground_truth"] and (not args.dataset or s["dataset"] == args.dataset)]
    names = ["vot_lt", "+frame 1", "+all frames", "+pixel overlap", "+98 thresholds"]
    print("variant".ljust(12) + "".join(n.rjust(22) for n in names))
    for variant in manifest["variants"]:
        per_step = []
        for step in range(5):
            seqs = []
            for s in sequences:
                path = os.path.join(args.run, "jobs", variant["id"], s["dataset"], s["name"] + ".json")
                job = json.load(open(path))["frames"]
                size = s.get("image_size")
                if step >= 3 and not size:
                    sys.exit(f"{path}: the run manifest has no image size (run it again)")
                seqs.append(frames_of(s["ground_truth"], job["box"], job["confidence"], size, step))
            if step < 4:  # ours: every distinct confidence of a selectable frame
                thresholds = sorted({f[3] for q in seqs for f in q if f[1]}, reverse=True)
            else:
                thresholds = sampled_thresholds([f[3] for q in seqs for f in q])
            per_step.append(curve(seqs, thresholds))
        cells = "".join(f"{f:.3f} ({p:.3f}/{r:.3f})".rjust(22) for f, p, r in per_step)
        print(variant["name"].ljust(12) + cells)


if __name__ == "__main__":
    main()
