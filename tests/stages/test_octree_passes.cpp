// The data-parallel quadtree (octree_parallel.hpp, the CUDA kernel's host twin) keeps exactly
// the keypoints, in exactly the order, of the sequential distribution.
#include <random>

#include <gtest/gtest.h>

#include "orbgpu/arith/octree.hpp"
#include "orbgpu/arith/octree_parallel.hpp"

namespace orbgpu::arith {
namespace {

std::vector<int> sequential(const std::vector<Candidate>& c, int w, int h, int target) {
  const int n = static_cast<int>(c.size());
  const int n_ini = octree_initial_nodes(w, h);
  std::vector<OctreeNode> nodes(octree_node_capacity(n, n_ini));
  std::vector<int> free_nodes(nodes.size()), keys(n), scratch(n), selected(n);
  std::vector<OctreeExpansion> e(octree_expansion_capacity(n)), p(e.size());
  const int kept = distribute_octree(c.data(), n, 16, 16 + w, 16, 16 + h, target,
                                     {nodes.data(), free_nodes.data(), keys.data(), scratch.data(), e.data(), p.data()},
                                     selected.data());
  return std::vector<int>(selected.begin(), selected.begin() + kept);
}

std::vector<int> passes(const std::vector<Candidate>& c, int w, int h, int target) {
  const int n = static_cast<int>(c.size());
  const int L = octree_list_capacity(n, octree_initial_nodes(w, h), target);
  std::vector<PassNode> list(L), next(L), children(4 * L);
  std::vector<int> child_position(4 * L), position(L), pending_index(L), node_of(n), child_of(n), selected(n);
  std::vector<OctreeExpansion> expand(L), pending(L);
  std::vector<unsigned long long> best(L);
  const PassBuffers b{list.data(), next.data(), children.data(), child_position.data(), position.data(),
                      pending_index.data(), expand.data(), pending.data(), node_of.data(), child_of.data(),
                      best.data()};
  const int kept = distribute_octree_passes(c.data(), n, 16, 16 + w, 16, 16 + h, target, b, selected.data());
  return std::vector<int>(selected.begin(), selected.begin() + kept);
}

// Distinct integer positions inside the detection area, as FAST candidates are, with few
// distinct responses so ties are common; sometimes clustered.
std::vector<Candidate> random_candidates(std::mt19937& rng, int w, int h, int n) {
  std::vector<Candidate> out;
  std::vector<char> used(static_cast<size_t>(w) * h, 0);
  const bool clustered = rng() % 3 == 0;
  const int levels = 1 + static_cast<int>(rng() % 40);
  std::normal_distribution<float> g(0.f, static_cast<float>(std::min(w, h)) / 10.f);
  const float cx = static_cast<float>(rng() % w), cy = static_cast<float>(rng() % h);
  for (int tries = 0; static_cast<int>(out.size()) < n && tries < 50 * n; ++tries) {
    int x, y;
    if (clustered) {
      x = static_cast<int>(cx + g(rng));
      y = static_cast<int>(cy + g(rng));
    } else {
      x = static_cast<int>(rng() % w);
      y = static_cast<int>(rng() % h);
    }
    if (x < 3 || y < 3 || x > w - 4 || y > h - 4 || used[y * w + x]) continue;
    used[y * w + x] = 1;
    out.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(7 + rng() % levels)});
  }
  return out;
}

TEST(OctreePasses, EqualsTheSequentialDistribution) {
  std::mt19937 rng(4242);
  int cases = 0;
  for (int i = 0; i < 1500; ++i) {
    const int w = 35 + static_cast<int>(rng() % 1200), h = 35 + static_cast<int>(rng() % 900);
    const int n = static_cast<int>(rng() % (i % 10 == 0 ? 20000 : 3000));
    const int target = i % 7 == 0 ? static_cast<int>(rng() % 5) : static_cast<int>(1 + rng() % 2500);
    const std::vector<Candidate> c = random_candidates(rng, w, h, n);
    ASSERT_EQ(passes(c, w, h, target), sequential(c, w, h, target))
        << "case " << i << ": " << w << "x" << h << " n=" << c.size() << " N=" << target;
    ++cases;
  }
  EXPECT_EQ(cases, 1500);
}

TEST(OctreePasses, WideAndTallAreasAndTinyInputs) {
  std::mt19937 rng(7);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{2000, 35}, {35, 900}, {400, 35}, {35, 35}, {4000, 120}}) {
    for (int n : {1, 2, 3, 50, 700}) {
      for (int target : {0, 1, 5, 100, 1000}) {
        const std::vector<Candidate> c = random_candidates(rng, w, h, n);
        ASSERT_EQ(passes(c, w, h, target), sequential(c, w, h, target)) << w << "x" << h << " n=" << n << " N=" << target;
      }
    }
  }
}

TEST(OctreePasses, SelectionKeyOrdersByResponseThenIndex) {
  EXPECT_GT(selection_key(5.f, 10), selection_key(4.f, 0));
  EXPECT_GT(selection_key(5.f, 1), selection_key(5.f, 2));
  EXPECT_EQ(selection_index(selection_key(3.f, 12345)), 12345);
  EXPECT_GT(selection_key(0.5f, 0), selection_key(-0.5f, 0));
}

}  // namespace
}  // namespace orbgpu::arith
