#!/usr/bin/env bash
# Fuzzes the text parsers (box files, frames.json, our result files and manifests, experiment
# configs) with libFuzzer + AddressSanitizer + UBSan for a bounded time each.
#   scripts/fuzz.sh [seconds per target, default 60]
# Needs clang and libclang-rt (Debian: clang, libclang-rt-14-dev). Builds into build-fuzz/.
# Findings (crash-*, leak-*, timeout-*) land in build-fuzz/findings/<target>/ and make the
# script exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
mkdir -p build-fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRGBDBENCH_FUZZ=ON \
  -DRGBDBENCH_BUILD_TESTS=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > build-fuzz/configure.log
targets=(FuzzBoxText:box_text FuzzFramesJson:frames_json FuzzResultJson:result_json FuzzExperimentConfig:experiment_config)
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]%%:*}" >> build-fuzz/configure.log
status=0
for entry in "${targets[@]}"; do
  target=${entry%%:*}; seeds=tests/fuzz/corpus/${entry##*:}
  corpus=build-fuzz/corpus/$target; findings=build-fuzz/findings/$target
  mkdir -p "$corpus" "$findings"
  echo "fuzz: $target for ${seconds}s"
  if ! build-fuzz/"$target" "$corpus" "$seeds" -max_total_time="$seconds" -max_len=4096 \
        -artifact_prefix="$findings/" -print_final_stats=1 2> "build-fuzz/$target.log"; then
    echo "fuzz: $target FOUND A PROBLEM, see $findings/ and build-fuzz/$target.log"; status=1
  fi
  grep -E "stat::number_of_executed_units|cov:" "build-fuzz/$target.log" | tail -2 || true
done
exit $status
