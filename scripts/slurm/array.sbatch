#!/usr/bin/env bash
# One shard of an rgbdbench sweep per Slurm array task: array task K of an N-task array runs
# `rgbdbench run CONFIG --shard K/N` into the shared results folder. Shards are disjoint slices
# of one fixed job list (positions j with j % N == K), so tasks never write the same job file,
# and every result file is written atomically (temporary file + rename) so readers on other
# nodes never see half of one.
#
# Submitted by scripts/slurm/submit.sh (read that first), which passes:
#   array.sbatch RGBDBENCH CONFIG RESULTS SHARDS CONFIG_SHA256 [RUN_OPTION...]
# RGBDBENCH, CONFIG and RESULTS are absolute paths visible on every node; SHARDS is N (not
# taken from SLURM_ARRAY_TASK_COUNT, so that `--array=0-99%10` throttling cannot change the
# slicing); CONFIG_SHA256 is the config's hash at submission: a config edited while tasks are
# still pending would make later shards run a different experiment, so they refuse instead.
#SBATCH --job-name=rgbdbench-shard
set -euo pipefail

if [ $# -lt 5 ]; then
  echo "array.sbatch: usage: array.sbatch RGBDBENCH CONFIG RESULTS SHARDS CONFIG_SHA256 [RUN_OPTION...]" >&2
  exit 2
fi
rgbdbench=$1 config=$2 results=$3 shards=$4 config_sha256=$5
shift 5

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "array.sbatch: SLURM_ARRAY_TASK_ID is not set: submit this as a job array (scripts/slurm/submit.sh)" >&2
  exit 2
fi
task=$SLURM_ARRAY_TASK_ID
if ! [[ $shards =~ ^[1-9][0-9]*$ ]] || [ "$task" -ge "$shards" ]; then
  echo "array.sbatch: array task $task does not fit $shards shards (the array must be 0-$((shards - 1)))" >&2
  exit 2
fi
if [ ! -x "$rgbdbench" ]; then
  echo "array.sbatch: $rgbdbench: not an executable on $(hostname) (binaries must be on a folder every node sees)" >&2
  exit 2
fi
if [ "$(sha256sum < "$config" | cut -d' ' -f1)" != "$config_sha256" ]; then
  echo "array.sbatch: $config changed since the sweep was submitted; resubmit it (finished jobs are kept)" >&2
  exit 2
fi

echo "array.sbatch: shard $task/$shards on $(hostname) -> $results"
exec "$rgbdbench" run "$config" --out "$results" --shard "$task/$shards" --no-report "$@"
