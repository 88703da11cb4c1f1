#!/usr/bin/env bash
# One device call of the speed work (issue 23): identity, every kernel variant timed beside a baseline
# build, the SLAM identity checks, the helpers' inbox, then sanitizers and ncu while time is left
# (GPU_BUDGET_S, default 440 seconds; each late step runs only while enough of it is left).
# Prepared here: the bundle and data of scripts/gpu-prepare.sh, and optionally base.tar.xz (base/ with
# the baseline's liborbgpu.so, liborbgpu_orbslam3.so and orbgpu_bench), all in $CARRY (default
# .gpu-h8, carried with the call).   usage (on the GPU machine): bash scripts/gpu-variants.sh RESULT_DIR
set -uo pipefail
o=${1:?result dir}
carry=${CARRY:-.gpu-h8}
export OUT=$o GPU_BUDGET_S=${GPU_BUDGET_S:-440}
source "$(dirname "$0")/gpu-common.sh"
gpu_setup "$o" "$carry"
left_over() { (( $(gpu_left) > $1 )); }
stamp() { gpu_stamp "$@"; }
stamp "identity: tests sequential agree"
bash scripts/gpu-run.sh tests sequential agree
stamp "identity with ORBGPU_PDL=1"
ORBGPU_PDL=1 timeout 40 .device/run orbgpu_cuda_tests --gtest_filter='CudaStages.*:CudaApi.*:CudaGolden*:CudaStereo*' \
  --gtest_brief=1 > "$o/cuda_tests_pdl.log" 2>&1
echo "pdl cuda tests: exit $?"; tail -3 "$o/cuda_tests_pdl.log"
stamp "slam: sequential Cuda vs Reference, then pipelined"
bash scripts/gpu-run.sh slam
stamp "bench: all (default = shared quadtree)"
BENCH_SECONDS=100 bash scripts/gpu-run.sh bench
# The baseline: its library and bench in a copy of the bundle.
have_base=0; gpu_baseline "$carry" && have_base=1
variant() { local v=$1; shift; gpu_variant "$v" 'EndToEnd/Cuda|Throughput/Cuda_streams/752x480_EuRoC/8|CudaStage/.*/752' "$@"; }
(( have_base )) && variant base X=1
variant pdl ORBGPU_PDL=1
variant global ORBGPU_OCTREE=global
variant shared64 ORBGPU_OCTREE_SHARED_KB=64
if [[ -d .gpu-inbox ]]; then
  for n in $(ls .gpu-inbox); do
    [[ -f .gpu-inbox/$n/run.sh ]] || continue
    stamp "inbox $n"; mkdir -p "$o/inbox_$n"
    timeout 150 bash .gpu-inbox/$n/run.sh "$o/inbox_$n" > "$o/inbox_$n/run-sh-output.log" 2>&1; echo "inbox $n exit: $?"
    tail -5 "$o/inbox_$n"/*.log | cut -c1-200
  done
fi
sanitize() {
  local tool=$1
  stamp "compute-sanitizer $tool"
  timeout 30 compute-sanitizer --tool $tool --error-exitcode 9 .device/run orbgpu_cuda_tests \
    --gtest_filter='CudaApi.StereoPair*:CudaApi.DeviceMemoryInput:CudaApi.PyramidOfEveryFrameOnceAsked:CudaStages.TexturedImage:CudaStereoApi.*' \
    --gtest_brief=1 > "$o/sanitizer_$tool.log" 2>&1
  echo "compute-sanitizer $tool exit: $?"; grep -E "ERROR SUMMARY|RACECHECK SUMMARY|PASSED|FAILED" "$o/sanitizer_$tool.log" | head -4
}
left_over 60 && sanitize racecheck
if left_over 70; then
  stamp "ncu: the changed kernels of a 752x480 frame"
  timeout 40 ncu --kernel-name regex:'octree|output_slots|fast_score|blur' --launch-skip 20 --launch-count 8 --section SpeedOfLight \
    --section LaunchStats --section Occupancy .device/run orbgpu_bench --benchmark_filter='EndToEnd/Cuda_frame/752' \
    --benchmark_min_time=0.01 > "$o/ncu_mono.log" 2>&1
  echo "ncu mono: $?"; grep -E "^  [a-z_]+kernel|Duration|Registers Per|Dynamic Shared" "$o/ncu_mono.log" | head -24
fi
left_over 50 && sanitize memcheck
left_over 40 && sanitize synccheck
if left_over 100; then stamp "profile (stereo)"; bash scripts/gpu-run.sh profile > /dev/null; fi
left_over 40 && variant shared X=1
stamp "end"
