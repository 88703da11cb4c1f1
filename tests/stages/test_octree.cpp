// arith::distribute_octree: its properties, equality with ORB-SLAM3's DistributeOctTree written
// out with std::list and std::sort as the original is, and the whole Portable extraction against
// the Reference one on random images and configurations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <numeric>
#include <set>
#include <vector>

#include "orbgpu/arith/cell_grid.hpp"
#include "orbgpu/arith/octree.hpp"
#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "stages/stage_test_support.hpp"
#include "support/golden.hpp"

namespace orbgpu::test {
namespace {

// ---- ORB-SLAM3's DistributeOctTree (ORBextractor.cc), on indexed keypoints -----------------

struct IndexedKeypoint {
  float x, y, response;
  int index;
};

struct ExtractorNode {
  cv::Point2i ul, ur, bl, br;
  std::vector<IndexedKeypoint> keys;
  std::list<ExtractorNode>::iterator self;
  bool no_more = false;

  void divide(ExtractorNode& n1, ExtractorNode& n2, ExtractorNode& n3, ExtractorNode& n4) const {
    const int half_x = static_cast<int>(std::ceil(static_cast<float>(ur.x - ul.x) / 2));
    const int half_y = static_cast<int>(std::ceil(static_cast<float>(br.y - ul.y) / 2));
    n1.ul = ul;
    n1.ur = {ul.x + half_x, ul.y};
    n1.bl = {ul.x, ul.y + half_y};
    n1.br = {ul.x + half_x, ul.y + half_y};
    n2.ul = n1.ur;
    n2.ur = ur;
    n2.bl = n1.br;
    n2.br = {ur.x, ul.y + half_y};
    n3.ul = n1.bl;
    n3.ur = n1.br;
    n3.bl = bl;
    n3.br = {n1.br.x, bl.y};
    n4.ul = n3.ur;
    n4.ur = n2.br;
    n4.bl = n3.br;
    n4.br = br;
    for (const IndexedKeypoint& kp : keys) {
      if (kp.x < n1.ur.x) {
        if (kp.y < n1.br.y) n1.keys.push_back(kp);
        else n3.keys.push_back(kp);
      } else if (kp.y < n1.br.y) {
        n2.keys.push_back(kp);
      } else {
        n4.keys.push_back(kp);
      }
    }
    for (ExtractorNode* n : {&n1, &n2, &n3, &n4})
      if (n->keys.size() == 1) n->no_more = true;
  }
};

using SizeAndNode = std::pair<int, ExtractorNode*>;

bool compare_nodes(const SizeAndNode& a, const SizeAndNode& b) {
  if (a.first < b.first) return true;
  if (a.first > b.first) return false;
  return a.second->ul.x < b.second->ul.x;
}

std::vector<int> orbslam3_distribute(const std::vector<IndexedKeypoint>& to_distribute, int min_x,
                                     int max_x, int min_y, int max_y, int N) {
  const int n_ini = static_cast<int>(std::round(static_cast<float>(max_x - min_x) / (max_y - min_y)));
  const float hX = static_cast<float>(max_x - min_x) / n_ini;
  std::list<ExtractorNode> nodes;
  std::vector<ExtractorNode*> ini_nodes(n_ini);
  for (int i = 0; i < n_ini; ++i) {
    ExtractorNode ni;
    ni.ul = cv::Point2i(static_cast<int>(hX * static_cast<float>(i)), 0);
    ni.ur = cv::Point2i(static_cast<int>(hX * static_cast<float>(i + 1)), 0);
    ni.bl = cv::Point2i(ni.ul.x, max_y - min_y);
    ni.br = cv::Point2i(ni.ur.x, max_y - min_y);
    nodes.push_back(ni);
    ini_nodes[i] = &nodes.back();
  }
  for (const IndexedKeypoint& kp : to_distribute) ini_nodes[static_cast<size_t>(kp.x / hX)]->keys.push_back(kp);

  for (auto lit = nodes.begin(); lit != nodes.end();) {
    if (lit->keys.size() == 1) {
      lit->no_more = true;
      ++lit;
    } else if (lit->keys.empty()) {
      lit = nodes.erase(lit);
    } else {
      ++lit;
    }
  }

  auto add_children = [&](ExtractorNode& parent, std::vector<SizeAndNode>& expand) {
    ExtractorNode n1, n2, n3, n4;
    parent.divide(n1, n2, n3, n4);
    int added = 0;
    for (ExtractorNode* n : {&n1, &n2, &n3, &n4}) {
      if (n->keys.empty()) continue;
      nodes.push_front(*n);
      if (n->keys.size() > 1) {
        ++added;
        expand.emplace_back(static_cast<int>(n->keys.size()), &nodes.front());
        nodes.front().self = nodes.begin();
      }
    }
    return added;
  };

  bool finish = false;
  std::vector<SizeAndNode> size_and_node;
  while (!finish) {
    int prev_size = static_cast<int>(nodes.size());
    int to_expand = 0;
    size_and_node.clear();
    for (auto lit = nodes.begin(); lit != nodes.end();) {
      if (lit->no_more) {
        ++lit;
        continue;
      }
      to_expand += add_children(*lit, size_and_node);
      lit = nodes.erase(lit);
    }
    if (static_cast<int>(nodes.size()) >= N || static_cast<int>(nodes.size()) == prev_size) {
      finish = true;
    } else if (static_cast<int>(nodes.size()) + to_expand * 3 > N) {
      while (!finish) {
        prev_size = static_cast<int>(nodes.size());
        std::vector<SizeAndNode> prev = size_and_node;
        size_and_node.clear();
        std::sort(prev.begin(), prev.end(), compare_nodes);
        for (int j = static_cast<int>(prev.size()) - 1; j >= 0; --j) {
          add_children(*prev[j].second, size_and_node);
          nodes.erase(prev[j].second->self);
          if (static_cast<int>(nodes.size()) >= N) break;
        }
        if (static_cast<int>(nodes.size()) >= N || static_cast<int>(nodes.size()) == prev_size) finish = true;
      }
    }
  }

  std::vector<int> kept;
  for (const ExtractorNode& node : nodes) {
    const IndexedKeypoint* best = &node.keys[0];
    for (size_t k = 1; k < node.keys.size(); ++k)
      if (node.keys[k].response > best->response) best = &node.keys[k];
    kept.push_back(best->index);
  }
  return kept;
}

// ---- arith::distribute_octree with its buffers -------------------------------------------

std::vector<int> arith_distribute(const std::vector<arith::Candidate>& cands, int min_x, int max_x,
                                  int min_y, int max_y, int target) {
  const int n = static_cast<int>(cands.size());
  const int n_ini = arith::octree_initial_nodes(max_x - min_x, max_y - min_y);
  std::vector<arith::OctreeNode> nodes(arith::octree_node_capacity(n, n_ini));
  std::vector<int> free_nodes(nodes.size()), keys(n), scratch(n), selected(n);
  std::vector<arith::OctreeExpansion> expand(arith::octree_expansion_capacity(n)), pending(expand.size());
  const arith::OctreeWorkspace ws{nodes.data(), free_nodes.data(), keys.data(),
                                  scratch.data(), expand.data(), pending.data()};
  const int kept =
      arith::distribute_octree(cands.data(), n, min_x, max_x, min_y, max_y, target, ws, selected.data());
  selected.resize(kept);
  return selected;
}

struct OctreeCase {
  int width, height;  // detection area (max - min)
  int target;
  std::vector<arith::Candidate> cands;
};

// Candidates as the pipeline makes them: integer positions in [3, size-4], integer responses,
// many ties of both; sometimes clustered, sometimes with duplicate positions.
OctreeCase random_case(Rng& rng) {
  OctreeCase c;
  c.height = uniform_int(rng, 35, uniform_int(rng, 0, 3) ? 500 : 1500);
  c.width = uniform_int(rng, std::max(35, c.height / 2 + 1), uniform_int(rng, 0, 3) ? 1000 : 3000);
  const int n = uniform_int(rng, 0, uniform_int(rng, 0, 1) ? 200 : 5000);
  c.target = uniform_int(rng, 1, uniform_int(rng, 0, 1) ? 50 : 5000);
  const int responses = uniform_int(rng, 1, uniform_int(rng, 0, 1) ? 3 : 250);
  const bool clustered = uniform_int(rng, 0, 3) == 0;
  const int cx = uniform_int(rng, 3, c.width - 4), cy = uniform_int(rng, 3, c.height - 4);
  for (int i = 0; i < n; ++i) {
    int x = uniform_int(rng, 3, c.width - 4), y = uniform_int(rng, 3, c.height - 4);
    if (clustered) {
      x = std::clamp(cx + uniform_int(rng, -6, 6), 3, c.width - 4);
      y = std::clamp(cy + uniform_int(rng, -6, 6), 3, c.height - 4);
    }
    if (i > 0 && uniform_int(rng, 0, 9) == 0) {  // the same position again
      x = static_cast<int>(c.cands[i - 1].x);
      y = static_cast<int>(c.cands[i - 1].y);
    }
    c.cands.push_back({static_cast<float>(x), static_cast<float>(y),
                       static_cast<float>(uniform_int(rng, 7, 7 + responses - 1))});
  }
  return c;
}

std::vector<int> orbslam3_distribute(const OctreeCase& c) {
  std::vector<IndexedKeypoint> kps;
  for (size_t i = 0; i < c.cands.size(); ++i)
    kps.push_back({c.cands[i].x, c.cands[i].y, c.cands[i].response, static_cast<int>(i)});
  if (kps.empty()) return {};
  return orbslam3_distribute(kps, 16, 16 + c.width, 16, 16 + c.height, c.target);
}

std::vector<int> arith_distribute(const OctreeCase& c) {
  return arith_distribute(c.cands, 16, 16 + c.width, 16, 16 + c.height, c.target);
}

TEST(Octree, EqualsOrbSlam3DistributeOctTree) {
  Rng rng(81);
  long long kept = 0;
  for (int i = 0; i < 1200; ++i) {
    const OctreeCase c = random_case(rng);
    const std::vector<int> actual = arith_distribute(c);
    ASSERT_EQ(orbslam3_distribute(c), actual)
        << "case " << i << ": area " << c.width << "x" << c.height << ", " << c.cands.size()
        << " candidates, target " << c.target;
    kept += static_cast<long long>(actual.size());
  }
  EXPECT_GT(kept, 200000);
}

TEST(Octree, Properties) {
  Rng rng(82);
  for (int i = 0; i < 1500; ++i) {
    const OctreeCase c = random_case(rng);
    const int n = static_cast<int>(c.cands.size());
    const std::vector<int> kept = arith_distribute(c);
    const int n_ini = arith::octree_initial_nodes(c.width, c.height);
    ASSERT_LE(static_cast<int>(kept.size()), n);
    if (n > 0) {
      ASSERT_GE(kept.size(), 1u);
    }
    // Overshoot: at most 2 past the target, unless the first pass from n_ini nodes did it.
    ASSERT_LE(static_cast<int>(kept.size()), std::max(c.target + 2, 4 * n_ini)) << "case " << i;
    const std::set<int> unique(kept.begin(), kept.end());
    ASSERT_EQ(unique.size(), kept.size()) << "case " << i;
    for (const int k : kept) ASSERT_TRUE(k >= 0 && k < n);
    if (n == 0) continue;
    // The first candidate of the greatest response wins every node it can be in.
    int best = 0;
    for (int k = 1; k < n; ++k)
      if (c.cands[k].response > c.cands[best].response) best = k;
    ASSERT_EQ(unique.count(best), 1u) << "case " << i;
    // Kept candidates are node maxima: no kept candidate shares a node with a better one, so
    // at most one of several candidates at one position is kept.
    std::set<std::pair<float, float>> positions;
    for (const int k : kept) ASSERT_TRUE(positions.insert({c.cands[k].x, c.cands[k].y}).second) << "case " << i;
  }
}

TEST(Octree, SmallInputs) {
  const std::vector<arith::Candidate> one = {{10.f, 10.f, 30.f}};
  EXPECT_EQ(arith_distribute(one, 16, 100, 16, 100, 5), std::vector<int>{0});
  EXPECT_TRUE(arith_distribute({}, 16, 100, 16, 100, 5).empty());
  // Well separated candidates, generous target: every one is kept.
  std::vector<arith::Candidate> grid;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) grid.push_back({5.f + 20.f * x, 5.f + 20.f * y, 10.f});
  std::vector<int> kept = arith_distribute(grid, 16, 96, 16, 96, 100);
  std::sort(kept.begin(), kept.end());
  std::vector<int> all(16);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(kept, all);
  // Inseparable duplicates: one survives, the first of the greatest response.
  const std::vector<arith::Candidate> same = {{9.f, 9.f, 5.f}, {9.f, 9.f, 8.f}, {9.f, 9.f, 8.f}};
  EXPECT_EQ(arith_distribute(same, 16, 100, 16, 100, 10), std::vector<int>{1});
}

// ---- the whole extraction: Portable against Reference --------------------------------------

// Random settings for an image of `size`, keeping levels that still have pixels (levels that
// round to 0x0 are covered by ZeroSizedLevelsContributeNothing).
ExtractorConfig random_config(Rng& rng, cv::Size size) {
  ExtractorConfig c;
  c.nfeatures = uniform_int(rng, 0, 3) == 0 ? uniform_int(rng, 1, 50) : uniform_int(rng, 1, 5000);
  c.scale_factor = uniform_float(rng, 1.1f, 2.0f);
  if (uniform_int(rng, 0, 2) == 0) c.scale_factor = uniform_int(rng, 0, 1) ? 1.2f : 1.3f;
  c.nlevels = uniform_int(rng, 1, 12);
  while (c.nlevels > 1 && ScaleTables::compute(c).level_size(size, c.nlevels - 1).area() == 0) --c.nlevels;
  c.ini_th_fast = uniform_int(rng, 0, 60);
  c.min_th_fast = uniform_int(rng, 0, c.ini_th_fast);
  c.rounding = uniform_int(rng, 0, 1) ? DescriptorRounding::Fused : DescriptorRounding::Separate;
  return c;
}

LappingArea random_lapping(Rng& rng, int width) {
  switch (uniform_int(rng, 0, 3)) {
    case 0: return LappingArea::none();
    case 1: return LappingArea{0, 0};
    case 2: return LappingArea::monocular();
    default: {
      const int a = uniform_int(rng, 0, width);
      return LappingArea{a, uniform_int(rng, a, width)};
    }
  }
}

std::string describe(const ExtractorConfig& c, cv::Size size, LappingArea lap) {
  std::ostringstream os;
  os << size.width << "x" << size.height << " nfeatures " << c.nfeatures << " scale " << c.scale_factor
     << " nlevels " << c.nlevels << " thresholds " << c.ini_th_fast << "/" << c.min_th_fast << " lapping ["
     << lap.begin << "," << lap.end << "]" << (c.rounding == DescriptorRounding::Fused ? " fused" : "");
  return os.str();
}

// Textured enough for FAST everywhere: blocks or blurred noise, at random sizes.
cv::Mat textured_image(Rng& rng, int w, int h) {
  const int pick = uniform_int(rng, 0, 3);
  if (pick == 0) return random_image(rng, w, h, Texture::Smooth);
  if (pick == 1) return random_image(rng, w, h, Texture::FewLevels);
  return random_image(rng, w, h, Texture::Blocky);
}

size_t compare_backends(const cv::Mat& img, const ExtractorConfig& config, LappingArea lap) {
  Extractor reference(config, Backend::Reference);
  Extractor portable(config, Backend::Portable);
  Features expected, actual;
  try {
    expected = reference.extract(img, lap);
    actual = portable.extract(img, lap);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what() << " with " << describe(config, img.size(), lap);
    return 0;
  }
  EXPECT_EQ(first_difference(format_dump(expected, img.size()), format_dump(actual, img.size())), "")
      << describe(config, img.size(), lap);
  const std::vector<cv::Mat> ep = reference.pyramid(), ap = portable.pyramid();
  EXPECT_EQ(ep.size(), ap.size());
  for (size_t l = 0; l < std::min(ep.size(), ap.size()); ++l) {
    EXPECT_EQ(image_difference(ep[l], ap[l]), "") << "pyramid level " << l;
    // The padded buffers, frame included (what ORB-SLAM3's stereo matching may read).
    cv::Mat e = ep[l], a = ap[l];
    constexpr int pad = arith::kEdgeThreshold;
    e.adjustROI(pad, pad, pad, pad);
    a.adjustROI(pad, pad, pad, pad);
    EXPECT_EQ(image_difference(e, a), "") << "padded pyramid level " << l;
  }
  return expected.keypoints.size();
}

TEST(Extraction, PortableEqualsReferenceOnRandomImagesAndConfigs) {
  Rng rng(83);
  const std::vector<cv::Size> sizes = {{67, 67},   {68, 71},    {99, 67},    {67, 301},  {160, 120},
                                       {333, 251}, {401, 97},   {97, 401},   {640, 480}, {752, 480},
                                       {1241, 376}, {511, 512}, {1023, 767}, {300, 1300}, {2000, 1500}};
  size_t keypoints = 0;
  for (const cv::Size size : sizes) {
    const int runs = size.area() > 1000000 ? 1 : 3;
    for (int r = 0; r < runs; ++r) {
      const cv::Mat img = textured_image(rng, size.width, size.height);
      const ExtractorConfig config = random_config(rng, size);
      keypoints += compare_backends(img, config, random_lapping(rng, size.width));
    }
  }
  for (int i = 0; i < 40; ++i) {
    const int w = uniform_int(rng, 67, 900), h = uniform_int(rng, 67, 700);
    keypoints += compare_backends(textured_image(rng, w, h), random_config(rng, {w, h}), random_lapping(rng, w));
  }
  EXPECT_GT(keypoints, 10000u);
}

TEST(Extraction, PortableEqualsReferenceOnRealImageRois) {
  // A sub-view of a larger image: level 0's frame takes the parent's real pixels.
  Rng rng(84);
  int images = 0;
  for (const std::string& name : real_image_names()) {
    const cv::Mat img = load_image(name);
    if (img.empty() || img.cols < 100 || img.rows < 100) continue;
    ++images;
    const int w = uniform_int(rng, 67, img.cols), h = uniform_int(rng, 67, img.rows);
    const cv::Mat roi = img(cv::Rect(uniform_int(rng, 0, img.cols - w), uniform_int(rng, 0, img.rows - h), w, h));
    compare_backends(roi, random_config(rng, roi.size()), random_lapping(rng, w));
  }
  EXPECT_GE(images, 8);
}

// Valid settings whose upper levels round to 0x0 pixels (324x276, scale 1.98, 12 levels): such
// levels contribute no keypoints, and both backends agree on the rest.
TEST(Extraction, ZeroSizedLevelsContributeNothing) {
  Rng rng(85);
  ExtractorConfig config;
  config.nfeatures = 1291;
  config.scale_factor = 1.98455f;
  config.nlevels = 12;
  const cv::Mat img = textured_image(rng, 324, 276);
  ASSERT_EQ(ScaleTables::compute(config).level_size(img.size(), 11).area(), 0);
  EXPECT_GT(compare_backends(img, config, LappingArea::none()), 0u);
}

}  // namespace
}  // namespace orbgpu::test
