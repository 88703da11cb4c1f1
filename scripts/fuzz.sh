#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz (clang, ASan + UBSan, own build folder) and runs
# each for a bounded time on a copy of its seed corpus.
#   scripts/fuzz.sh [SECONDS] [HARNESS...]       (default: 60 seconds each, every harness)
#   scripts/fuzz.sh ci                          (CI: a fixed number of runs per harness, seed 1)
# "ci" replaces the clock by a fixed seed and run count on the seed corpus, so a CI run tries
# (nearly) the same inputs every time: it fails where the code changed, not on a lucky search.
# Not exactly: coverage feedback can differ a little between runs where the code under test
# uses threads (OpenCV's in the extractor harness). Open-ended searching is the timed mode's job.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
# Runs per harness in ci mode: about 60 s each on the 2-core development VM.
declare -A ci_runs=([pgm_reader]=200000 [image_loader]=200000 [euroc_csv]=180000 [sensor_yaml]=220000
                    [orbslam3_settings]=200000 [golden_dump]=4000000 [extractor_agreement]=2000
                    [trajectory_file]=280000 [vocabulary_file]=12000 [map_file]=25000)
build=${ORBGPU_FUZZ_BUILD:-$here/build-fuzz}
work=${ORBGPU_FUZZ_WORK:-$build/work}
jobs=${ORBGPU_FUZZ_JOBS:-$(nproc)}
all=(pgm_reader image_loader euroc_csv sensor_yaml orbslam3_settings golden_dump extractor_agreement
     trajectory_file vocabulary_file map_file)
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=("${all[@]}")

flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S "$here" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" -DORBGPU_BUILD_FUZZ=ON \
  -DORBGPU_ENABLE_CUDA=OFF -DORBGPU_BUILD_BENCH=OFF -DORBGPU_BUILD_TOOLS=OFF \
  -DORBGPU_BUILD_SYNTH=OFF >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for h in "${harnesses[@]}"; do
  corpus="$work/$h/corpus"
  crashes="$work/$h/crashes"
  mkdir -p "$corpus" "$crashes"
  if [ "$seconds" = ci ]; then
    budget=(-runs="${ci_runs[$h]}" -seed=1)
    echo "== fuzz_$h: ${ci_runs[$h]} runs, seed 1"
  else
    budget=(-max_total_time="$seconds")
    echo "== fuzz_$h: ${seconds}s"
  fi
  # -rss_limit_mb: a harness that needs more than 2 GiB for a small input is a finding too.
  if ! "$build/tests/fuzz/fuzz_$h" "${budget[@]}" -timeout=30 -rss_limit_mb=2048 \
      -artifact_prefix="$crashes/" -print_final_stats=1 "$corpus" \
      "$here/tests/fuzz/corpus/$h" 2>"$work/$h/last.log"; then
    tail -n 60 "$work/$h/last.log"
    echo "fuzz_$h: FOUND A CRASH, input in $crashes" >&2
    status=1
  else
    grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::new_units_added)' \
      "$work/$h/last.log" || true
  fi
done
exit $status
