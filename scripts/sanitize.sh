#!/usr/bin/env bash
# Builds rgbdbench with sanitizers (clang) into a folder of its own and runs tests there:
#   scripts/sanitize.sh address   AddressSanitizer + UndefinedBehaviorSanitizer, build-asan/:
#                                 the whole test suite (bench/ and tools/ are not built); the
#                                 same build holds the libFuzzer targets that scripts/fuzz.sh runs
#   scripts/sanitize.sh thread    ThreadSanitizer, build-tsan/: the tests of the parts that run
#                                 threads (parallel runner, frame prefetcher, isolated jobs,
#                                 shards on one results folder, suite rendering)
# Warnings are errors in both builds (RGBDBENCH_WERROR). Any sanitizer report fails its test
# (halt_on_error), so a red run names the test and the report is in its output. Needs clang and
# libclang-rt-14-dev (.ci/run installs them with scripts/install-packages.sh). Extra arguments
# go to ctest; with --build TARGET... only those targets are built and no test runs
# (scripts/fuzz.sh does that).
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:?usage: scripts/sanitize.sh address|thread [ctest arguments]}
shift
jobs=${RGBDBENCH_JOBS:-$(nproc 2>/dev/null || echo 2)}  # RGBDBENCH_JOBS: parallel compiles and tests
common="-O1 -g1 -fno-omit-frame-pointer"
case "$kind" in
  address)
    folder=build-asan
    # fuzzer-no-link: coverage instrumentation, so that scripts/fuzz.sh links its targets from
    # this same build instead of compiling the harness a third time.
    flags="$common -fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined"
    link="-fsanitize=address,undefined"
    extra=(-DRGBDBENCH_FUZZ=ON)
    # Leaks: OpenCV, TBB and dlopen'ed plugins keep what they allocate once until exit on
    # purpose; the suppressions name them, anything else leaking fails.
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0"
    export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$PWD/tests/sanitizers/ubsan.supp"
    # Building the example plugin against an installed tree tests the install, not memory; the
    # Slurm test installs and starts daemons. Both run in the plain build only.
    exclude='plugins.OutOfTreeExampleBuild|slurm\.'
    # To keep CI near 30 minutes on 2 cores (docs/ci.md): the longest end-to-end tests (15-47 s
    # each in Release, 1.5 to more than 10 minutes each under ASan: the 640-frame model-size test,
    # the turning-target box test, the long revisit sequences) run in the Release stage only.
    # Their code stays covered here by shorter tests: OTR by trackers.otr.OtrTracker.*, the
    # pre-image's fusion and pruning by trackers.preimage.Preimage.* and ModelPruning.*, the
    # renderer by synth.RenderSmokeSuite and the other synth.RevisitSequences.*; and the synth
    # ones run under TSan. RGBDBENCH_ASAN_ALL=1 runs them too.
    if [ "${RGBDBENCH_ASAN_ALL:-0}" != 1 ]; then
      exclude+='|^trackers\.otr\.OtrTracker\.ATwinPassing'
      exclude+='|^trackers\.preimage\.(OtrTrackerSnapshots\.|SurfelFusion\.ATurningBox|OtrTrackerPreimage\.Learns)'
      exclude+='|^trackers\.preimage\.(LongSequence\.|OtrTrackerBoxFromModel\.TheBoxNarrows)'
      exclude+='|^synth\.SynthCache\.(Reuses|ReRendering|ARenderRemoves)|^synth\.SynthSuite\.SameSeed'
      exclude+='|^synth\.RevisitSequences\.LongSequences|^synth\.RenderExactSmokeSuite'
      exclude+='|^harness\.SharedResultsFolder\.ShardsFinding'
    fi
    only=''
    build_only=()
    ;;
  thread)
    folder=build-tsan
    flags="$common -fsanitize=thread"
    link="-fsanitize=thread"
    extra=()
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/sanitizers/tsan.supp"
    exclude=''
    # Only what those tests run: the CLI, the plugins it loads and the two test programs.
    build_only=(rgbdbench harness_tests synth_tests)
    # The runner (parallel jobs), the prefetcher, isolation (threads driving child processes),
    # shards writing one folder, resume after interruption, and the parallel suite renderer.
    only='^harness\.(Runner|Resume|Isolate|SharedResultsFolder|FrameLoader|FramePrefetcher|HostileInput)|^synth\.(SynthCache|SynthSuite)'
    ;;
  *)
    echo "sanitize.sh: unknown kind '$kind' (address or thread)" >&2
    exit 2
    ;;
esac

targets=()
[ ${#build_only[@]} -gt 0 ] && targets=(--target "${build_only[@]}")
build_only_then_stop=false
if [ "${1:-}" = "--build" ]; then
  shift
  targets=(--target "$@")
  build_only_then_stop=true
  set --
fi

start=$SECONDS
mkdir -p "$folder"
source scripts/ccache-env.sh
cmake -S . -B "$folder" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRGBDBENCH_WERROR=ON "${ccache_launcher[@]}" \
  -DRGBDBENCH_BUILD_BENCH=OFF -DRGBDBENCH_BUILD_TOOLS=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$link" -DCMAKE_SHARED_LINKER_FLAGS="$link" \
  -DCMAKE_MODULE_LINKER_FLAGS="$link" "${extra[@]}" > "$folder/configure.log"
cmake --build "$folder" -j "$jobs" "${targets[@]}"
echo "sanitize.sh: $kind build took $((SECONDS - start)) s"
$build_only_then_stop && exit 0
start=$SECONDS
args=(--test-dir "$folder" --output-on-failure -j "$jobs")
[ -n "$exclude" ] && args+=(-E "$exclude")
[ -n "$only" ] && args+=(-R "$only")
ctest "${args[@]}" "$@"
echo "sanitize.sh: $kind tests took $((SECONDS - start)) s"
