// On a GPU: every golden image and parameter set, byte-identical to the golden dump and to the
// Reference backend.
#include <map>
#include <memory>

#include "cuda_test_support.hpp"
#include "support/golden.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

struct Case {
  std::string folder, name;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const GoldenSet& s : golden_sets())
    for (const std::string& n : golden_names(s.folder)) out.push_back({s.folder, n});
  return out;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.folder << "/" << c.name; }

class CudaGolden : public ::testing::TestWithParam<Case> {};

TEST_P(CudaGolden, ByteIdenticalToGoldenAndReference) {
  ORBGPU_REQUIRE_GPU();
  const Case& c = GetParam();
  const cv::Mat img = load_image(c.name);
  if (img.empty()) GTEST_SKIP() << "image " << c.name << " not in " << image_dir();
  const GoldenSet& set = golden_set(c.folder);
  static std::map<std::string, std::unique_ptr<Extractor>> gpu;  // one per set: reuses plans
  auto& ex = gpu[c.folder];
  if (!ex) ex = std::make_unique<Extractor>(set.config, Backend::Cuda);
  const std::string actual = dump_of(ex->extract(img, set.lapping), img.size());
  EXPECT_EQ(first_difference(read_file(golden_path(c.folder, c.name)), actual), "");
  Extractor ref(set.config, Backend::Reference);
  EXPECT_EQ(first_difference(dump_of(ref.extract(img, set.lapping), img.size()), actual), "");
}

INSTANTIATE_TEST_SUITE_P(All, CudaGolden, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string n = info.param.folder + "_" + info.param.name;
                           for (char& ch : n)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace orbgpu::test
