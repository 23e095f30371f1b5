#!/usr/bin/env bash
# The job that runs after every shard of a sweep has ended (submit.sh makes it depend on the
# array with afterany): writes RESULTS/report/ with `rgbdbench report`, then checks with
# `rgbdbench plan` that every job of the config is stored and succeeded.
#
# afterany rather than afterok: a shard exits 1 when one of its tracker jobs failed, and the
# report is most useful exactly then (failed jobs are listed as failed, never scored as 0); with
# afterok this job would wait forever on a dependency that can no longer be satisfied. This job
# itself fails (exit 1) when jobs are missing or failed, naming them, so `sacct`/`scontrol` show
# an incomplete sweep; resubmitting the same command runs only those.
#
# Submitted by scripts/slurm/submit.sh, which passes:
#   report.sbatch RGBDBENCH CONFIG RESULTS CONFIG_SHA256
#SBATCH --job-name=rgbdbench-report
set -euo pipefail

if [ $# -ne 4 ]; then
  echo "report.sbatch: usage: report.sbatch RGBDBENCH CONFIG RESULTS CONFIG_SHA256" >&2
  exit 2
fi
rgbdbench=$1 config=$2 results=$3 config_sha256=$4

if [ "$(sha256sum < "$config" | cut -d' ' -f1)" != "$config_sha256" ]; then
  echo "report.sbatch: $config changed since the sweep was submitted; resubmit it" >&2
  exit 2
fi
if [ ! -f "$results/manifest.json" ]; then
  echo "report.sbatch: $results/manifest.json is missing: no shard started (see the shards' logs in $results/slurm/)" >&2
  exit 1
fi

"$rgbdbench" report "$results"

# `plan` prints one line per job, "<position>  <done|pending> <variant>  <dataset>/<sequence> ...";
# pending means not stored, stale or failed.
plan=$("$rgbdbench" plan "$config" --out "$results")
pending=$(grep -E '^ *[0-9]+  pending ' <<< "$plan" || true)
if [ -n "$pending" ]; then
  echo "report.sbatch: $(wc -l <<< "$pending") jobs of the sweep are missing or failed (see $results/slurm/ and the report):" >&2
  echo "$pending" >&2
  exit 1
fi
echo "report.sbatch: every job of the sweep is done; report in $results/report/"
