#!/usr/bin/env bash
# Fuzzes the text parsers (box files, frames.json, our result files and manifests, experiment
# configs) with libFuzzer + AddressSanitizer + UBSan for a bounded time each, starting from the
# corpus in tests/fuzz/corpus/.
#   scripts/fuzz.sh [seconds per target, default 60]
# Builds the targets in build-asan/ with scripts/sanitize.sh (clang and libclang-rt: Debian
# clang, libclang-rt-14-dev). Findings (crash-*, leak-*, timeout-*) land in
# build-asan/fuzz-findings/<target>/ and make the script exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
targets=(FuzzBoxText:box_text FuzzFramesJson:frames_json FuzzResultJson:result_json FuzzExperimentConfig:experiment_config)
mkdir -p build-asan
scripts/sanitize.sh address --build "${targets[@]%%:*}" > build-asan/fuzz-build.log
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
status=0
for entry in "${targets[@]}"; do
  target=${entry%%:*}; seeds=tests/fuzz/corpus/${entry##*:}
  corpus=build-asan/fuzz-corpus/$target; findings=build-asan/fuzz-findings/$target
  mkdir -p "$corpus" "$findings"
  echo "fuzz: $target for ${seconds}s"
  if ! build-asan/"$target" "$corpus" "$seeds" -max_total_time="$seconds" -max_len=4096 \
        -artifact_prefix="$findings/" -print_final_stats=1 2> "build-asan/$target.log"; then
    echo "fuzz: $target FOUND A PROBLEM, see $findings/ and build-asan/$target.log"; status=1
    grep -m1 -A12 "ERROR\|runtime error\|terminate called" "build-asan/$target.log" || true
  fi
  grep -E "stat::number_of_executed_units|cov:" "build-asan/$target.log" | tail -2 || true
done
exit $status
