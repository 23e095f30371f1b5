#!/usr/bin/env python3
"""Re-detection delays and view-specific snapshot counts of a rgbdbench run folder.

For every tracker variant and sequence of the run (jobs/<variant>/<dataset>/<sequence>.json,
ground truth from manifest.json):
  - re-appearances: frames where the ground-truth box is present again after one or more
    absent frames;
  - delay: frames from a re-appearance to re-acquisition, the first frame at or after it where
    the tracker reports the target with IoU > --iou (0.5) against the ground truth; "never"
    when that does not happen before the target disappears again or the sequence ends;
  - snapshots: the last value of the per-frame diagnostic snapshot_count (OTR), if reported;
  - redetecting: frames with the diagnostic redetecting = 1, if reported;
  - adoptions: frames on which a snapshot took over from the current filter (the diagnostic
    snapshot_adopted >= 0), if reported;
  - fps: updates per second of tracker time (init excluded).

With --json, one object per job with these fields (and variant, dataset, sequence, frames).

Usage: scripts/redetection_delay.py RUN_FOLDER [--iou 0.5] [--json]
"""
import argparse
import json
import math
import pathlib
import sys


def iou(a, b):
    if a is None or b is None:
        return 0.0
    x1, y1 = max(a[0], b[0]), max(a[1], b[1])
    x2, y2 = min(a[0] + a[2], b[0] + b[2]), min(a[1] + a[3], b[1] + b[3])
    inter = max(0.0, x2 - x1) * max(0.0, y2 - y1)
    union = a[2] * a[3] + b[2] * b[3] - inter
    return inter / union if union > 0 else 0.0


def present(box):
    return box is not None and all(v is not None and math.isfinite(v) for v in box)


def delays(gt, boxes, threshold):
    """One entry per re-appearance: (frame, delay or None)."""
    out = []
    n = min(len(gt), len(boxes))
    for i in range(1, n):
        if not (present(gt[i]) and not present(gt[i - 1])):
            continue
        delay = None
        for j in range(i, n):
            if not present(gt[j]):
                break  # gone again before re-acquisition
            if present(boxes[j]) and iou(boxes[j], gt[j]) > threshold:
                delay = j - i
                break
        out.append((i, delay))
    return out


def analyse(run, threshold):
    manifest = json.loads((run / "manifest.json").read_text())
    gt = {(s["dataset"], s["name"]): s["ground_truth"] for s in manifest["sequences"]}
    rows = []
    for path in sorted((run / "jobs").glob("*/*/*.json")):
        job = json.loads(path.read_text())
        if job.get("status") != "ok":
            continue
        key = (job["dataset"], job["sequence"]["name"])
        if key not in gt:
            sys.exit(f"{path}: sequence {key} is not in {run / 'manifest.json'}")
        frames = job["frames"]
        diagnostics = frames.get("diagnostics", {})
        snapshots = [v for v in diagnostics.get("snapshot_count", []) if v is not None]
        redetecting = [v for v in diagnostics.get("redetecting", []) if v is not None]
        adopted = [v for v in diagnostics.get("snapshot_adopted", []) if v is not None]
        update_s = sum(frames["time_s"][1:])
        rows.append({
            "variant": job["variant"],
            "dataset": key[0],
            "sequence": key[1],
            "frames": len(frames["box"]),
            "reappearances": [{"frame": f, "delay": d}
                              for f, d in delays(gt[key], frames["box"], threshold)],
            "snapshots": snapshots[-1] if snapshots else None,
            "redetecting_frames": int(sum(redetecting)) if redetecting else None,
            "adoptions": sum(1 for v in adopted if v >= 0) if adopted else None,
            "fps": (len(frames["box"]) - 1) / update_s if update_s > 0 else None,
        })
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=pathlib.Path, help="run folder (with manifest.json)")
    parser.add_argument("--iou", type=float, default=0.5, help="re-acquisition IoU threshold")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    args = parser.parse_args()
    if not (args.run / "manifest.json").is_file():
        sys.exit(f"{args.run}: no manifest.json (not a rgbdbench run folder)")
    rows = analyse(args.run, args.iou)
    if args.json:
        print(json.dumps(rows, indent=1))
        return
    several = len({r["dataset"] for r in rows}) > 1  # then a sequence is named dataset/sequence
    fmt = "{:<14} {:<24} {:>6} {:>9} {:>9} {:>11} {:>6}  {}"
    print(fmt.format("variant", "sequence", "frames", "snapshots", "adoptions", "redetecting",
                     "fps", "re-appearance@frame: delay"))
    for r in rows:
        events = ", ".join(f"@{e['frame']}: {'never' if e['delay'] is None else e['delay']}"
                           for e in r["reappearances"]) or "-"
        name = f"{r['dataset']}/{r['sequence']}" if several else r["sequence"]
        print(fmt.format(r["variant"], name, r["frames"],
                         "-" if r["snapshots"] is None else f"{r['snapshots']:.0f}",
                         "-" if r["adoptions"] is None else r["adoptions"],
                         "-" if r["redetecting_frames"] is None else r["redetecting_frames"],
                         "-" if r["fps"] is None else f"{r['fps']:.1f}", events))
    for variant in sorted({r["variant"] for r in rows}):
        mine = [r for r in rows if r["variant"] == variant]
        counts = [r["snapshots"] for r in mine if r["snapshots"] is not None]
        found = [e["delay"] for r in mine for e in r["reappearances"] if e["delay"] is not None]
        events = sum(len(r["reappearances"]) for r in mine)
        frames = sum(r["frames"] - 1 for r in mine)
        seconds = sum((r["frames"] - 1) / r["fps"] for r in mine if r["fps"])
        parts = [variant + ":"]
        parts.append(f"mean snapshots per sequence {sum(counts) / len(counts):.2f}" if counts
                     else "no snapshot_count")
        parts.append(f"| re-acquired {len(found)}/{events}" +
                     (f", mean delay {sum(found) / len(found):.1f} frames" if found else ""))
        adoptions = [r["adoptions"] for r in mine if r["adoptions"] is not None]
        if adoptions:
            parts.append(f"| {sum(adoptions)} snapshot adoptions")
        if seconds > 0:
            parts.append(f"| {frames / seconds:.1f} fps over all updates")
        print(" ".join(parts))


if __name__ == "__main__":
    main()
