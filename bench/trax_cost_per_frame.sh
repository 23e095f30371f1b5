#!/usr/bin/env bash
# The TraX client's cost per frame (docs/trax.md, "Cost per frame"): the example tracker in
# process, served by `rgbdbench trax-server` through the trax plugin with path, memory and
# buffer images, and the Python example with path and memory images, on one sequence (default
# PTB's bag1). Prints the CPU time of each run's whole process tree (perf stat task-clock; the
# machine needs no hardware counters) and the median update() time, REPS times each.
#
# usage: bench/trax_cost_per_frame.sh [SEQUENCE_DIR] [REPS]      (from the repository root)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sequence=${1:-$root/../data/ptb/bag1}  # where the configs find bag1
reps=${2:-3}
rgbdbench=$root/build/rgbdbench
python=""
for candidate in python3 /usr/bin/python3; do
  if "$candidate" -c "import cv2, numpy" 2> /dev/null; then python=$(command -v "$candidate"); break; fi
done
[[ -n $python ]] || { echo "no python3 imports cv2 (scripts/setup.sh installs python3-opencv)" >&2; exit 2; }
command -v perf > /dev/null || { echo "perf is not installed (apt-get install linux-perf)" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/rgbdbench-trax-cost.XXXXXX")
trap 'rm -rf "$work"' EXIT

server='["'$rgbdbench'", "trax-server", "--plugin", "example", "--type", "template_matcher"]'
ncc='["'$python'", "'$root'/python/examples/ncc_tracker.py"]'
declare -A tracker=(
  [direct]='{"name": "v", "plugin": "example", "type": "template_matcher"}'
  [path]='{"name": "v", "plugin": "trax", "type": "trax", "parameters": {"command": '$server', "image_format": "path"}}'
  [memory]='{"name": "v", "plugin": "trax", "type": "trax", "parameters": {"command": '$server', "image_format": "memory"}}'
  [buffer]='{"name": "v", "plugin": "trax", "type": "trax", "parameters": {"command": '$server', "image_format": "buffer"}}'
  [python_path]='{"name": "v", "plugin": "trax", "type": "trax", "parameters": {"command": '$ncc', "image_format": "path"}}'
  [python_memory]='{"name": "v", "plugin": "trax", "type": "trax", "parameters": {"command": '$ncc', "image_format": "memory"}}'
)
rows=(direct path memory buffer python_path python_memory)
for row in "${rows[@]}"; do
  cat > "$work/$row.json" <<JSON
{"name": "cost_$row", "output": "out_$row", "jobs": 1, "profiles": ["ptb"],
 "datasets": [{"path": "$sequence"}], "trackers": [${tracker[$row]}]}
JSON
done
echo "commit $(git -C "$root" rev-parse --short HEAD), $(date -u +%Y-%m-%d), $(nproc) cores"
for rep in $(seq "$reps"); do
  for row in "${rows[@]}"; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    perf stat -x, -e task-clock "$rgbdbench" run "$work/$row.json" --force --no-report \
      > "$work/run.log" 2> "$work/perf.txt" || { cat "$work/run.log"; exit 1; }
    python3 - "$work" "$row" "$rep" "$load" <<'PY'
import glob, json, statistics, sys
work, row, rep, load = sys.argv[1:]
doc = json.load(open(glob.glob("%s/out_%s/jobs/*/*/*.json" % (work, row))[0]))
times = doc["frames"]["time_s"]
cpu = float([l for l in open(work + "/perf.txt") if "task-clock" in l][0].split(",")[0])
print("%-14s rep %s: CPU %7.0f ms for %d frames, update() median %7.2f ms, load %s"
      % (row, rep, cpu, len(times), 1000 * statistics.median(times[1:]), load))
PY
  done
done
