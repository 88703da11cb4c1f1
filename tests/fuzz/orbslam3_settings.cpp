// Fuzzes orbgpu::load_orbslam3_settings (an ORB-SLAM3 settings YAML read by cv::FileStorage).
// Every input gives a valid ExtractorConfig or throws std::runtime_error / std::invalid_argument
// (as documented); a config read passes validate() and its scale tables are well formed (one
// entry per level, the features per level split as ORB-SLAM3 splits them).
#include <numeric>

#include "fuzz_support.hpp"
#include "orbgpu/extractor_config.hpp"
#include "orbgpu/scale_tables.hpp"

namespace orbgpu::fuzz {

int orbslam3_settings(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file =
      ScratchDir::write("settings.yaml", {reinterpret_cast<const char*>(data), size});
  ExtractorConfig config;
  try {
    config = load_orbslam3_settings(file.string());
  } catch (const std::runtime_error&) {
    return 0;
  } catch (const std::invalid_argument&) {
    return 0;
  }
  config.validate();  // throws (uncaught: a finding) if the loader let a bad value through
  const ScaleTables tables = ScaleTables::compute(config);
  const auto levels = static_cast<std::size_t>(config.nlevels);
  check(tables.scale_factors.size() == levels && tables.features_per_level.size() == levels &&
            tables.patch_sizes.size() == levels,
        "scale tables do not have one entry per level");
  const long total = std::accumulate(tables.features_per_level.begin(),
                                     tables.features_per_level.end(), 0L);
  // As ORB-SLAM3: the last level gets max(nfeatures - sum of the others, 0), so the rounded
  // shares of the other levels may exceed nfeatures (then the last level gets none).
  check(total >= config.nfeatures, "features per level add up to less than nfeatures");
  check(total == config.nfeatures || tables.features_per_level.back() == 0,
        "features beyond nfeatures while the last level still gets some");
  for (const int n : tables.features_per_level) check(n >= 0, "negative features on a level");
  return 0;
}

}  // namespace orbgpu::fuzz

ORBGPU_FUZZ_ENTRY(orbslam3_settings)
