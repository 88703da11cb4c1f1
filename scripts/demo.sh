#!/usr/bin/env bash
# The main job on the embedded default data: builds orbgpu, generates the synthetic stereo
# EuRoC-format sequence, extracts every frame of both cameras with the GPU backend (or the
# Portable CPU backend where no GPU exists) and reports agreement with the Reference backend
# and timing; then extracts the opencv-doc sample images and prints per-octave summaries.
#   scripts/demo.sh [OUT_DIR]        (default: demo-out)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/demo-out}
build=$here/build
"$here/scripts/setup.sh" "$build"
bin=$build/bin
mkdir -p "$out"
seq=$out/synthetic
if [ ! -d "$seq/mav0" ]; then
  echo "== generating the default synthetic sequence (10 s, stereo, 752x480) in $seq"
  "$bin/orbgpu-synth" --out "$seq" --duration 10 --seed 1 --preset handheld
fi
if [ -x "$bin/orbgpu-agree" ]; then
  echo "== agreement of every frame of both cameras"
  "$bin/orbgpu-agree" "$seq" --camera both --json "$out/agreement.json" --out-dir "$out/report"
  echo "   report: $out/report/report.md"
fi
echo "== opencv-doc samples, EuRoC settings (dumps in $out/dumps)"
mkdir -p "$out/samples" "$out/dumps"
for f in box.png graf1.png left01.jpg; do cp "/usr/share/doc/opencv-doc/examples/data/$f" "$out/samples/"; done
backend=reference
"$bin/orbgpu-extract" "$out/samples" --dump-dir "$out/dumps" --backend "$backend" --lapping 0 0
if [ -x "$bin/orbgpu-slam" ] && [ -x "$bin/orbgpu-eval" ]; then
  # Stereo SLAM on the same sequence with two backends, in the deterministic sequential mode:
  # bit-identical features must give byte-identical trajectories; then their error against the
  # ground truth in one table.
  slam_backend=portable
  if command -v nvidia-smi >/dev/null 2>&1 && nvidia-smi >/dev/null 2>&1; then
    slam_backend=cuda
  fi
  echo "== orbgpu-slam (reference and $slam_backend backends, --sequential) on the sequence"
  "$bin/orbgpu-slam" "$seq" --out "$out/slam-reference" --sequential --backend reference --quiet
  "$bin/orbgpu-slam" "$seq" --out "$out/slam-$slam_backend" --sequential --backend "$slam_backend" --quiet
  if cmp -s "$out/slam-reference/CameraTrajectory.txt" "$out/slam-$slam_backend/CameraTrajectory.txt"; then
    echo "   trajectories byte-identical (reference vs $slam_backend)"
  else
    echo "   trajectories DIFFER (reference vs $slam_backend)"
    exit 1
  fi
  "$bin/orbgpu-eval" "$seq" "$out/slam-reference/CameraTrajectory.txt" \
    "$out/slam-$slam_backend/CameraTrajectory.txt" --body-frame --json "$out/slam-eval.json"
fi
