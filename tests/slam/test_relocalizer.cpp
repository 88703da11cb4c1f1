// Relocalization of a synthetic frame against a small map (Relocalizer: keyframe database,
// search_by_bow, EPnP RANSAC, pose optimization).
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "orbgpu/place/vocabulary.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/relocalizer.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

// Three keyframes along a line seeing one set of points; a vocabulary trained on the points'
// descriptors.
struct RelocScene {
  std::shared_ptr<const FrameContext> ctx = testing::make_context();
  Map map;
  std::vector<KeyFrame*> kfs;
  std::vector<MapPoint*> points;
  std::vector<testing::ObservedPoint> obs;
  std::shared_ptr<const place::Vocabulary> vocabulary;
};

void build(RelocScene& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> octave(0, 2);
  for (const auto& x : testing::random_scene(400, rng, s.ctx->camera))
    s.obs.push_back({x, testing::random_descriptor(rng), octave(rng), 0});
  std::vector<cv::Mat> images;
  for (int k = 0; k < 3; ++k) {
    const Rigid3 T{so3_exp({0, 0.02 * k, 0}), {-0.2 * k, 0, 0}};
    std::vector<int> index_of;
    Frame f(static_cast<std::uint64_t>(k), k, s.ctx, testing::observe(s.obs, T, *s.ctx, 0.0, rng, index_of, 6.0));
    f.T_cw = T;
    KeyFrame* kf = s.map.create_keyframe(f);
    kf->is_root = k == 0;
    if (k > 0) kf->parent = s.kfs[0];
    s.kfs.push_back(kf);
    if (k == 0)
      for (const auto& o : s.obs) s.points.push_back(s.map.create_point(o.position, kf, o.descriptor));
    for (std::size_t i = 0; i < s.obs.size(); ++i) {
      if (index_of[i] < 0) continue;
      s.points[i]->add_observation(kf, index_of[i]);
      kf->add_point(s.points[i], index_of[i]);
    }
  }
  for (MapPoint* p : s.points) {
    p->update_normal_and_depth(s.ctx->scales);
    s.map.add(p);
  }
  for (KeyFrame* kf : s.kfs) {
    kf->update_connections();
    s.map.add(kf);
  }
  // One training image per point: a word seen in every image would weigh nothing (idf 0).
  for (const auto& o : s.obs) images.push_back(o.descriptor);
  place::TrainingParams params;
  params.branching = 10;
  params.depth = 3;
  s.vocabulary = std::make_shared<const place::Vocabulary>(place::Vocabulary::train(images, params));
}

// A frame at T_cw seeing the scene's points with `flipped` descriptor bits changed.
Frame query(const RelocScene& s, const Rigid3& T_cw, int flipped, std::mt19937& rng, std::vector<int>& index_of) {
  std::vector<testing::ObservedPoint> seen = s.obs;
  for (auto& o : seen) o.descriptor = testing::flip_bits(o.descriptor, flipped, rng);
  return Frame(100, 100, s.ctx, testing::observe(seen, T_cw, *s.ctx, 0.5, rng, index_of, 6.0));
}

const Rigid3 kQueryPose{so3_exp({0.01, 0.05, -0.02}), {-0.3, 0.05, 0.1}};

// --place-recognition cnn: the retriever's candidates are tried before BoW's; ids that are not
// in the database (another map, unknown) are skipped.
TEST(Relocalizer, TriesTheGlobalCandidatesFirst) {
  for (const std::uint64_t first : {0u, 2u}) {
    RelocScene s;
    build(s, 3);
    Relocalizer reloc(s.map, s.vocabulary);
    for (KeyFrame* kf : s.kfs) reloc.add(*kf);
    int calls = 0;
    reloc.set_global_candidates([&](const Frame&) {
      ++calls;
      return std::vector<place::KeyframeId>{99, s.kfs[first]->id};
    });
    std::mt19937 rng(4);
    std::vector<int> index_of;
    Frame f = query(s, kQueryPose, 3, rng, index_of);
    ASSERT_TRUE(reloc.relocalize(f));
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(f.reference, s.kfs[first]);
  }
}

TEST(Relocalizer, PlacesAFrameInTheMap) {
  RelocScene s;
  build(s, 3);
  Relocalizer reloc(s.map, s.vocabulary);
  for (KeyFrame* kf : s.kfs) reloc.add(*kf);
  EXPECT_EQ(reloc.size(), 3u);
  EXPECT_FALSE(s.kfs[0]->bow.empty());
  EXPECT_FALSE(s.kfs[0]->feature_vector.empty());

  std::mt19937 rng(9);
  std::vector<int> index_of;
  Frame f = query(s, kQueryPose, 6, rng, index_of);
  ASSERT_TRUE(reloc.relocalize(f));
  EXPECT_LT((f.T_cw.centre() - kQueryPose.centre()).norm(), 0.02);
  EXPECT_LT(testing::rotation_error_deg(f.T_cw, kQueryPose), 0.2);
  ASSERT_NE(f.reference, nullptr);
  // Every match is the point the keypoint observes.
  int matched = 0, wrong = 0;
  for (std::size_t i = 0; i < s.obs.size(); ++i) {
    if (index_of[i] < 0) continue;
    const MapPoint* p = f.points[static_cast<std::size_t>(index_of[i])];
    if (!p) continue;
    ++matched;
    wrong += p != s.points[i] ? 1 : 0;
  }
  EXPECT_GE(matched, 50);
  EXPECT_EQ(wrong, 0);
}

TEST(Relocalizer, IsDeterministic) {
  RelocScene s;
  build(s, 5);
  Relocalizer reloc(s.map, s.vocabulary);
  for (KeyFrame* kf : s.kfs) reloc.add(*kf);
  std::mt19937 rng(1);
  std::vector<int> index_of;
  const Frame f = query(s, kQueryPose, 6, rng, index_of);
  Frame a = f, b = f;
  ASSERT_TRUE(reloc.relocalize(a));
  ASSERT_TRUE(reloc.relocalize(b));
  EXPECT_EQ(a.T_cw.R, b.T_cw.R);
  EXPECT_EQ(a.T_cw.t, b.T_cw.t);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.reference, b.reference);
}

TEST(Relocalizer, UnrelatedFrameIsNotPlaced) {
  RelocScene s;
  build(s, 7);
  Relocalizer reloc(s.map, s.vocabulary);
  for (KeyFrame* kf : s.kfs) reloc.add(*kf);
  std::mt19937 rng(2);
  std::vector<int> index_of;
  RelocScene other;
  build(other, 8);  // other points, other descriptors
  Frame f(100, 100, s.ctx, testing::observe(other.obs, kQueryPose, *s.ctx, 0.5, rng, index_of, 6.0));
  EXPECT_FALSE(reloc.relocalize(f));
  for (const MapPoint* p : f.points) EXPECT_EQ(p, nullptr);
}

TEST(Relocalizer, CulledKeyframesLeaveTheDatabase) {
  RelocScene s;
  build(s, 3);
  Relocalizer reloc(s.map, s.vocabulary);
  for (KeyFrame* kf : s.kfs) reloc.add(*kf);
  s.kfs[2]->set_bad();
  ASSERT_TRUE(s.kfs[2]->bad);
  std::mt19937 rng(9);
  std::vector<int> index_of;
  // Nearest to the culled keyframe: found against another one.
  const Rigid3 near_culled{so3_exp({0, 0.04, 0}), {-0.42, 0, 0}};
  Frame f = query(s, near_culled, 6, rng, index_of);
  ASSERT_TRUE(reloc.relocalize(f));
  EXPECT_EQ(reloc.size(), 2u);
  ASSERT_NE(f.reference, nullptr);
  EXPECT_NE(f.reference, s.kfs[2]);
}

TEST(Relocalizer, NothingToRelocalizeAgainstAfterClear) {
  RelocScene s;
  build(s, 3);
  Relocalizer reloc(s.map, s.vocabulary);
  for (KeyFrame* kf : s.kfs) reloc.add(*kf);
  reloc.clear();
  EXPECT_EQ(reloc.size(), 0u);
  std::mt19937 rng(9);
  std::vector<int> index_of;
  Frame f = query(s, kQueryPose, 6, rng, index_of);
  EXPECT_FALSE(reloc.relocalize(f));
  // The keyframes can come back (a new map reuses nothing, but ids stay unique).
  reloc.add(*s.kfs[0]);
  EXPECT_TRUE(reloc.relocalize(f));
}

TEST(Relocalizer, NullVocabularyIsRejected) {
  Map map;
  EXPECT_THROW(Relocalizer(map, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu::slam
