// The Portable matcher: the per-keypoint formulation of docs/algorithm.md S.5.3 on the shared
// arithmetic, in the order the CUDA kernels run it (scan, windows, finish; then the median).
#include <stdexcept>
#include <string>

#include "stereo_inputs.hpp"

namespace orbgpu::stereo {

int median_sad(const std::vector<RecordedMatch>& recorded) {
  std::vector<int> coarse(arith::kSadCoarseBins, 0), fine(arith::kSadFineBins, 0);
  for (const RecordedMatch& m : recorded) ++coarse[static_cast<size_t>(arith::stereo_coarse_bin(m.sad))];
  int rank = static_cast<int>(recorded.size()) / 2;
  const int bin = arith::select_histogram_rank(coarse.data(), arith::kSadCoarseBins, &rank);
  for (const RecordedMatch& m : recorded)
    if (arith::stereo_coarse_bin(m.sad) == bin) ++fine[static_cast<size_t>(arith::stereo_fine_bin(m.sad))];
  const int low = arith::select_histogram_rank(fine.data(), arith::kSadFineBins, &rank);
  return (bin << arith::kSadFineBits) | low;
}

void match_portable(const StereoInputs& in, StereoMatches& out) {
  const HostPoints right{&in.right};
  const HostLevels levels{in.left_levels, in.right_levels};
  const int n_right = static_cast<int>(in.right.size());
  std::vector<RecordedMatch> recorded;
  for (size_t i = 0; i < in.left.size(); ++i) {
    const arith::StereoLeft l = arith::stereo_left(in.left[i], in.params.max_d);
    const arith::StereoCandidate best =
        arith::scan_stereo_candidates(l, right, in.right_desc.data(), n_right,
                                      &in.left_desc[i * 8], in.params.scale, 0, 1);
    if (best.index < 0 || best.distance >= arith::kStereoThOrb) continue;
    const arith::StereoWindow w = arith::stereo_window(l, right[best.index], levels, in.params.inv_scale);
    if (w.status == arith::StereoStatus::BadInput)
      throw std::invalid_argument("orbgpu: match_stereo: the SAD windows of left keypoint " +
                                  std::to_string(i) + " leave pyramid level " +
                                  std::to_string(w.level) + " (not extractor output)");
    if (w.status != arith::StereoStatus::Recorded) continue;
    int sads[arith::kSadOffsets];
    for (int k = 0; k < arith::kSadOffsets; ++k)
      sads[k] = arith::stereo_window_sad(w, levels, k - arith::kSadHalf);
    const arith::StereoResult r = arith::finish_stereo_match(l, w, sads, in.params);
    if (r.status != arith::StereoStatus::Recorded) continue;
    out.u_right[i] = r.u_right;
    out.depth[i] = r.depth;
    recorded.push_back({r.sad, static_cast<int>(i)});
  }
  if (recorded.empty()) return;
  const float threshold = arith::stereo_outlier_threshold(median_sad(recorded));
  for (const RecordedMatch& m : recorded)
    if (arith::stereo_outlier(m.sad, threshold)) {
      out.u_right[static_cast<size_t>(m.index)] = -1.0f;
      out.depth[static_cast<size_t>(m.index)] = -1.0f;
    }
}

}  // namespace orbgpu::stereo
