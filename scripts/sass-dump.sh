#!/usr/bin/env bash
# Disassembles the CUDA kernels (sm_90 SASS) into OUT_DIR/<file>.sass for inspection, with a
# count per file of the instructions that matter for bit-exactness: FFMA (expected only inside
# correctly rounded division sequences and the Fused descriptor offsets), MUFU, and the fused
# three-input integer min/max VIMNMX3 that ptxas of CUDA 13.0 miscompiled (arith/fast.hpp).
# nvdisasm is not part of the Debian CUDA packages; this fetches NVIDIA's wheel from PyPI.
#   usage: bash scripts/sass-dump.sh [OUT_DIR]   (default build-sass)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build-sass}
mkdir -p "$out"
nvdisasm=$(command -v nvdisasm || true)
if [[ -z $nvdisasm ]]; then
  python3 -m pip download --quiet --no-deps -d "$out/wheel" nvidia-cuda-nvdisasm
  python3 -m zipfile -e "$out"/wheel/nvidia_cuda_nvdisasm-*.whl "$out/wheel/unpacked"
  nvdisasm=$(find "$out/wheel/unpacked" -name nvdisasm -type f | head -1)
  chmod +x "$nvdisasm"
fi
for cu in src/cuda/*.cu; do
  name=$(basename "$cu" .cu)
  nvcc -O3 -DNDEBUG -arch=sm_90 -cubin -fmad=false -std=c++17 -DORBGPU_WITH_CUDA=1 -Iinclude -Isrc \
    -isystem /usr/include/opencv4 -o "$out/$name.cubin" "$cu"
  "$nvdisasm" -c "$out/$name.cubin" > "$out/$name.sass"
  printf '%-20s FFMA %4d  MUFU %3d  VIMNMX3 %4d\n' "$name" "$(grep -c 'FFMA' "$out/$name.sass" || true)" \
    "$(grep -c 'MUFU' "$out/$name.sass" || true)" "$(grep -c 'VIMNMX3' "$out/$name.sass" || true)"
done
