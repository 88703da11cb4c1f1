// orbgpu-eval's estimate labels (tables and figure legends): file names where they differ, run
// folders where orbgpu-slam's runs all write CameraTrajectory.txt.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eval/estimate_labels.hpp"

namespace {

using orbgpu::eval_tool::estimate_labels;
using Paths = std::vector<std::filesystem::path>;
using Labels = std::vector<std::string>;

TEST(EstimateLabels, DistinctFileNamesAreTheLabels) {
  EXPECT_EQ(estimate_labels(Paths{"out/gpu.txt", "/tmp/cpu.tum"}), (Labels{"gpu.txt", "cpu.tum"}));
  EXPECT_EQ(estimate_labels(Paths{"a.txt"}), (Labels{"a.txt"}));
  EXPECT_EQ(estimate_labels(Paths{}), Labels{});
}

TEST(EstimateLabels, RunFoldersNameEstimatesThatShareAFileName) {
  const Paths runs{"eval/runs/room-easy-1/cuda/threaded-2/CameraTrajectory.txt",
                   "eval/runs/room-easy-1/reference/threaded-1/CameraTrajectory.txt",
                   "eval/runs/room-easy-1/reference/sequential/CameraTrajectory.txt"};
  EXPECT_EQ(estimate_labels(runs), (Labels{"cuda/threaded-2", "reference/threaded-1", "reference/sequential"}));
  // Absolute and relative spellings of the folders, and the same label either way.
  const std::filesystem::path here = std::filesystem::current_path();
  EXPECT_EQ(estimate_labels(Paths{here / "r/cuda/CameraTrajectory.txt", "r/./reference/CameraTrajectory.txt"}),
            (Labels{"cuda", "reference"}));
}

TEST(EstimateLabels, OnlyTheSharedNamesTurnIntoFolders) {
  EXPECT_EQ(estimate_labels(Paths{"x/a/t.txt", "gt_like.txt", "x/b/t.txt"}), (Labels{"a", "gt_like.txt", "b"}));
}

TEST(EstimateLabels, WithoutAFolderToNameThePathAsGivenIs) {
  // One estimate lies in the shared folder itself; the other's folder below it still names it.
  EXPECT_EQ(estimate_labels(Paths{"runs/t.txt", "runs/cuda/t.txt"}), (Labels{"runs/t.txt", "cuda"}));
  // The same file twice.
  EXPECT_EQ(estimate_labels(Paths{"runs/cuda/t.txt", "runs/cuda/t.txt", "runs/cpu/t.txt"}),
            (Labels{"runs/cuda/t.txt", "runs/cuda/t.txt", "cpu"}));
}

}  // namespace
