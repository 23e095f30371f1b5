#!/usr/bin/env bash
# Submits an rgbdbench sweep to Slurm: a job array with one shard of the job list per task
# (array.sbatch), all writing into one shared results folder, and a report job that runs when
# the whole array has ended (report.sbatch). See docs/cluster.md.
#
# Usage: scripts/slurm/submit.sh CONFIG RESULTS [N] [-- SBATCH_OPTION...]
#   CONFIG   experiment config (JSON) on a folder every node sees
#   RESULTS  the shared results folder (created; a previous sweep's finished jobs are kept)
#   N        array tasks (shards); default: one per job of the config, at most the job count
#   after --  options for both sbatch calls, e.g. -- --partition=cpu --time=02:00:00
#             (sbatch's own SBATCH_PARTITION, SBATCH_TIMELIMIT, ... variables work too)
# Environment:
#   RGBDBENCH                 the rgbdbench binary (default: build/rgbdbench of this checkout,
#                             else rgbdbench on PATH); its plugins folder must be visible on
#                             every node (or set RGBDBENCH_PLUGIN_PATH, which sbatch exports)
#   RGBDBENCH_CPUS_PER_TASK   cores per array task (sbatch --cpus-per-task; default 1)
#   RGBDBENCH_JOBS_PER_TASK   parallel jobs inside a task (run -j; default 1)
#   RGBDBENCH_OPENCV_THREADS  OpenCV threads per job (run --opencv-threads; default: cores per
#                             task / jobs per task, at least 1)
#   RGBDBENCH_ARRAY_LIMIT     at most this many tasks at once (sbatch --array=...%LIMIT)
#   RGBDBENCH_RUN_OPTIONS     more options for every shard's `rgbdbench run`, split at spaces,
#                             e.g. "--isolate --frame-timeout 600"
# Prints "ARRAY_JOB_ID REPORT_JOB_ID" on stdout (what happens on stderr). Before submitting it
# runs `rgbdbench plan` here, which checks the config and plugins and renders synthesized
# datasets once, so that the shards only read them.
set -euo pipefail

die() { echo "submit.sh: $*" >&2; exit 2; }

[ $# -ge 2 ] || die "usage: submit.sh CONFIG RESULTS [N] [-- SBATCH_OPTION...]"
config=$1 results=$2
shift 2
shards=""
if [ $# -gt 0 ] && [ "$1" != "--" ]; then
  shards=$1
  shift
  [[ $shards =~ ^[1-9][0-9]*$ ]] || die "N must be a positive number of array tasks, found '$shards'"
fi
if [ $# -gt 0 ]; then
  [ "$1" = "--" ] || die "unexpected argument '$1' (sbatch options go after --)"
  shift
fi
sbatch_options=("$@")

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ -z "${RGBDBENCH:-}" ]; then
  if [ -x "$here/../../build/rgbdbench" ]; then RGBDBENCH=$here/../../build/rgbdbench
  else RGBDBENCH=$(command -v rgbdbench) || die "no rgbdbench binary: build it (scripts/setup.sh) or set RGBDBENCH"
  fi
fi
[ -x "$RGBDBENCH" ] || die "RGBDBENCH=$RGBDBENCH is not an executable"
command -v sbatch > /dev/null || die "sbatch not found: run this on a Slurm submit host"
[ -f "$config" ] || die "$config: no such config file"

# Every node resolves these paths, and the tasks' working folder may differ from ours.
rgbdbench=$(realpath "$RGBDBENCH")
config=$(realpath "$config")
results=$(realpath -m "$results")

cpus=${RGBDBENCH_CPUS_PER_TASK:-1}
jobs=${RGBDBENCH_JOBS_PER_TASK:-1}
for knob in cpus jobs; do
  [[ ${!knob} =~ ^[1-9][0-9]*$ ]] || die "RGBDBENCH_${knob^^}_PER_TASK must be a positive number, found '${!knob}'"
done
opencv_threads=${RGBDBENCH_OPENCV_THREADS:-$(( cpus / jobs > 0 ? cpus / jobs : 1 ))}
[[ $opencv_threads =~ ^[1-9][0-9]*$ ]] || die "RGBDBENCH_OPENCV_THREADS must be a positive number, found '$opencv_threads'"
limit=${RGBDBENCH_ARRAY_LIMIT:-}
read -r -a run_options <<< "${RGBDBENCH_RUN_OPTIONS:-}"
[ -z "$limit" ] || [[ $limit =~ ^[1-9][0-9]*$ ]] || die "RGBDBENCH_ARRAY_LIMIT must be a positive number, found '$limit'"

# The plan's last line reads "<in slice> of <total> jobs in this slice (...), <d> done, <p> pending ...".
plan=$("$rgbdbench" plan "$config" --out "$results") || die "rgbdbench plan $config failed (message above)"
summary=$(tail -n 1 <<< "$plan")
total=$(sed -n 's/^[0-9]* of \([0-9]*\) jobs in this slice.*/\1/p' <<< "$summary")
[ -n "$total" ] || die "cannot read the job count from rgbdbench plan's last line: '$summary'"
[ "$total" -gt 0 ] || die "$config has no jobs"
pending=$(grep -cE '^ *[0-9]+  pending ' <<< "$plan" || true)
if [ -z "$shards" ] || [ "$shards" -gt "$total" ]; then shards=$total; fi

mkdir -p "$results/slurm"
config_sha256=$(sha256sum < "$config" | cut -d' ' -f1)
array_spec="0-$((shards - 1))${limit:+%$limit}"

array_id=$(sbatch --parsable --array="$array_spec" --cpus-per-task="$cpus" \
  --output="$results/slurm/shard-%A_%a.out" ${sbatch_options[@]+"${sbatch_options[@]}"} \
  "$here/array.sbatch" "$rgbdbench" "$config" "$results" "$shards" "$config_sha256" \
  -j "$jobs" --opencv-threads "$opencv_threads" ${run_options[@]+"${run_options[@]}"}) || die "sbatch refused the array (message above)"
array_id=${array_id%%;*}  # --parsable prints "id" or "id;cluster"
report_id=$(sbatch --parsable --dependency="afterany:$array_id" \
  --output="$results/slurm/report-%j.out" ${sbatch_options[@]+"${sbatch_options[@]}"} \
  "$here/report.sbatch" "$rgbdbench" "$config" "$results" "$config_sha256") \
  || die "sbatch refused the report job (message above); the array $array_id runs: afterwards run $rgbdbench report $results"
report_id=${report_id%%;*}

echo "submit.sh: $total jobs ($pending pending) in $shards shards: array job $array_id ($array_spec), report job $report_id after it; logs in $results/slurm/" >&2
echo "$array_id $report_id"
