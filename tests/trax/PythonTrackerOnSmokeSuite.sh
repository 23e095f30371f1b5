#!/usr/bin/env bash
# A Python TraX tracker (python/examples/ncc_tracker.py, through the "trax" plugin) beside C++
# plugins in one sweep on the smoke suite: every job succeeds, the Python tracker tracks (its
# success rate is that of a working tracker, close to the C++ template matcher it mirrors), and
# -j 2 in process and --isolate give the same boxes; and on the same suite written in VOT layout
# (`rgbdbench convert`) the Python tracker gives the same boxes as on the PTB layout.
#
# usage: PythonTrackerOnSmokeSuite.sh <rgbdbench> <source dir> <smoke suite dir>
set -euo pipefail
rgbdbench=$1
source_dir=$2
smoke=$3

fail() { echo "FAIL: $*" >&2; exit 1; }
# Debian's python3-opencv is for Debian's interpreter; a python3 first on PATH (pyenv, conda)
# may not see it.
python=""
for candidate in python3 /usr/bin/python3; do
  if "$candidate" -c "import cv2, numpy" 2> /dev/null; then python=$(command -v "$candidate"); break; fi
done
[[ -n $python ]] || fail "no python3 imports cv2: python3-opencv is not installed (scripts/setup.sh installs it)"
[[ -d $smoke ]] || fail "no smoke suite at $smoke (the synth.RenderSmokeSuite fixture writes it)"

work=$(mktemp -d "${TMPDIR:-/tmp}/rgbdbench-python-tracker.XXXXXX")
trap 'rm -rf "$work"' EXIT

"$rgbdbench" convert "$smoke" --out "$work/vot" > "$work/convert.log" 2>&1 \
  || { cat "$work/convert.log"; fail "rgbdbench convert failed"; }

cat > "$work/sweep.json" <<JSON
{
  "name": "python_beside_cpp",
  "output": "out",
  "profiles": ["ptb", "vot_lt"],
  "datasets": [{"path": "$smoke", "name": "ptb"}, {"path": "$work/vot", "name": "vot", "layout": "vot"}],
  "trackers": [
    {"name": "NCC (Python)", "plugin": "trax", "type": "trax",
     "parameters": {"command": ["$python", "$source_dir/python/examples/ncc_tracker.py"], "timeout_s": 60}},
    {"name": "TM (C++)", "plugin": "example", "type": "template_matcher"},
    {"name": "KCF", "plugin": "opencv", "type": "kcf"}
  ]
}
JSON

"$rgbdbench" run "$work/sweep.json" -j 2 --no-report > "$work/run.log" 2>&1 \
  || { cat "$work/run.log"; fail "rgbdbench run -j 2 failed"; }
"$rgbdbench" eval --results "$work/out" --profile ptb --json > "$work/eval.json" \
  || fail "rgbdbench eval failed"

python3 - "$work/eval.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
trackers = (doc["profiles"][0] if "profiles" in doc else doc)["trackers"]
for name, t in trackers.items():
    assert t["failed_jobs"] == 0, "%s: %d failed jobs" % (name, t["failed_jobs"])
python, cpp = trackers["NCC (Python)"], trackers["TM (C++)"]
print("success@0.5: NCC (Python) %.3f, TM (C++) %.3f, KCF %.3f"
      % (python["success50"], cpp["success50"], trackers["KCF"]["success50"]))
assert python["success50"] > 0.3, "the Python tracker does not track: %s" % python
assert abs(python["success50"] - cpp["success50"]) < 0.15, "far from the C++ matcher it mirrors"
PY

# The same sweep with every job in its own process: the Python tracker's boxes are the same.
"$rgbdbench" run "$work/sweep.json" --isolate -j 2 --no-report --out "$work/isolated" > "$work/isolated.log" 2>&1 \
  || { cat "$work/isolated.log"; fail "rgbdbench run --isolate failed"; }
python3 - "$work/out" "$work/isolated" <<'PY'
import glob, json, os, sys
def boxes(folder):
    found = {}
    for path in glob.glob(os.path.join(folder, "**", "*.json"), recursive=True):
        doc = json.load(open(path))
        if isinstance(doc, dict) and doc.get("variant") == "NCC (Python)" and "frames" in doc:
            found[os.path.relpath(path, folder)] = (doc["frames"]["box"], doc["frames"]["confidence"])
    return found
a, b = boxes(sys.argv[1]), boxes(sys.argv[2])
assert a and a.keys() == b.keys(), "sequences differ: %s vs %s" % (sorted(a), sorted(b))
for sequence in a:
    assert a[sequence] == b[sequence], "%s: --isolate gave other boxes" % sequence
print("isolated run: the same boxes on %d sequences" % len(a))
ptb = {k.replace(os.sep + "ptb" + os.sep, "/"): v for k, v in a.items() if os.sep + "ptb" + os.sep in k}
vot = {k.replace(os.sep + "vot" + os.sep, "/"): v for k, v in a.items() if os.sep + "vot" + os.sep in k}
assert ptb and ptb.keys() == vot.keys(), "PTB and VOT layouts ran other sequences: %s vs %s" % (sorted(ptb), sorted(vot))
for sequence in ptb:
    assert ptb[sequence] == vot[sequence], "%s: the VOT layout gave other boxes than the PTB layout" % sequence
print("VOT layout: the same boxes as the PTB layout on %d sequences" % len(ptb))
PY
echo "Python TraX tracker beside C++ plugins on the smoke suite: OK"
