#pragma once
// The SLAM system: tracking in the caller's thread and local mapping in its own thread, or
// in-line after each keyframe with SlamConfig::sequential (then the result depends only on the
// input: byte-identical run to run and across feature backends).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "orbgpu/features.hpp"
#include "orbgpu/slam/frame_features.hpp"
#include "orbgpu/slam/imu_types.hpp"
#include "orbgpu/slam/inertial_event.hpp"
#include "orbgpu/slam/local_mapper.hpp"
#include "orbgpu/slam/loop_closer.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/map_file.hpp"
#include "orbgpu/slam/relocalizer.hpp"
#include "orbgpu/slam/slam_config.hpp"
#include "orbgpu/slam/tracker.hpp"

namespace orbgpu::slam {

struct FrameReport {
  std::uint64_t frame = 0;
  std::int64_t timestamp_ns = 0;
  TrackingState state = TrackingState::NotInitialized;
  int tracked_points = 0;
  int stereo_points = 0;
  bool keyframe = false;
  bool new_map = false;            // a map was (re-)initialized at this frame
  bool relocalized = false;        // placed in the map again after a loss
  double tracking_ms = 0;          // wall clock
  double tracking_cpu_ms = 0;      // CPU time of the tracking thread (robust to a loaded machine)
  double local_mapping_ms = 0;     // sequential mode: local mapping of this frame's keyframe
  // Sequential mode with loop closing: its detection, verification and (for a loop) correction
  // with the global BA, for this frame's keyframe (threaded, the closer runs on its own thread).
  double loop_closing_ms = 0;
  int map_keyframes = 0, map_points = 0;
  // Stereo-inertial.
  bool imu_initialized = false;
  bool has_nav = false;  // nav holds the frame's estimated state (velocity, biases)
  NavState nav;
  std::string imu_note;  // why this frame's IMU interval is missing or degraded, empty when fine
};

struct PoseStamped {
  std::int64_t timestamp_ns = 0;
  Rigid3 T_wc;  // camera in world
};

namespace detail {
class InertialMapping;
class LostFrameDescriber;
}

class SlamSystem {
 public:
  // `place_descriptor` (--place-recognition cnn): loop candidates come from the CNN retriever
  // (LoopCloser) instead of the keyframe database; needs a vocabulary and loop closing, else
  // std::invalid_argument. Null: bag of words. `relocalization_descriptor`: a second instance of
  // the same model, for the relocalization candidates of lost frames (null: BoW's). Sequential, it
  // describes each lost frame in process(); threaded, it describes a lost frame that relocalization
  // left lost on a thread of its own while tracking goes on, and a later lost frame is relocalized
  // with the candidates of the newest descriptor finished since the previous one.
  SlamSystem(FrameContext context, SlamConfig config, std::unique_ptr<vpr::GlobalDescriptor> place_descriptor = nullptr,
             std::unique_ptr<vpr::GlobalDescriptor> relocalization_descriptor = nullptr);
  ~SlamSystem();
  SlamSystem(const SlamSystem&) = delete;
  SlamSystem& operator=(const SlamSystem&) = delete;

  // Tracks one stereo frame (features with stereo matches) with the IMU samples since the
  // previous frame (timestamps increasing, none after timestamp_ns; empty without an IMU). After
  // a loss the tracker relocalizes in the same map when the context has a vocabulary (frames
  // until then are TrackingState::Relocalizing, without a pose); without one, or when that takes
  // longer than SlamConfig::relocalization_timeout_s, the map is reset and the next frame starts a
  // new one (FrameReport::new_map).
  // `left_image`: the frame's left image (CV_8UC1), needed with a place descriptor (a keyframe
  // without one gets no global descriptor) and not kept otherwise.
  // Throws std::invalid_argument for timestamps that do not increase or a left image that is
  // not CV_8UC1. Threaded, an exception that escaped the lost frames' describer thread is rethrown
  // here, once, before the frame is looked at (nothing changed: the frame can be passed again); the
  // network's own errors (std::exception) do not escape it: they are counted in the loop-closing
  // stats and the frame goes on with BoW's candidates, as in sequential mode.
  FrameReport process(std::int64_t timestamp_ns, StereoFeatures features, const ImuMeasurements& imu = {},
                      const cv::Mat& left_image = cv::Mat());
  // Waits until local mapping has processed every keyframe.
  void flush();
  // Map reuse, before the first frame: loads a map file (map_file.hpp) and relocalizes the first
  // frames in it instead of initializing a new map. `localize` (ORB-SLAM3's localization mode):
  // no keyframes or map points are added, local mapping stays idle and a loss relocalizes in the
  // loaded map however long it takes; otherwise new keyframes extend the loaded map. Needs a
  // vocabulary (std::invalid_argument; std::logic_error after the first frame); MapFileError for
  // the file. Stereo-inertial: a map saved with its IMU initialized goes on inertially (bias
  // estimate and refinements restored, the velocity found again after relocalization); any
  // other map starts the inertial initialization anew. A stereo run ignores a map's IMU state.
  MapFileSummary load_map(const std::filesystem::path& file, bool localize);
  // flush(), then writes the active map (map_file.hpp's save_map), in stereo-inertial runs with
  // the inertial state.
  MapFileSummary save_map(const std::filesystem::path& file);
  // Stereo-inertial: what the initialization did and waited for (after flush()).
  std::vector<InertialEvent> inertial_events() const;
  // Local mapping's time per keyframe so far (both modes).
  LocalMappingTimes local_mapping_times() const { return mapper_.times(); }
  // Loop closing so far (empty without a vocabulary or with SlamConfig::loop_closing off).
  LoopClosingStats loop_closing_stats() const;
  bool loop_closing() const { return loop_closer_ != nullptr; }

  // Poses after flush(): every tracked frame (lost or uninitialized frames are left out, as
  // ORB-SLAM does) and every keyframe of this run that was not culled (a loaded map's are left
  // out), oldest first.
  std::vector<PoseStamped> camera_trajectory();
  std::vector<PoseStamped> keyframe_trajectory();
  int maps() const { return map_.map_count(); }
  // The active map's size (after flush()).
  std::size_t active_keyframes();
  std::size_t active_points();
  std::shared_ptr<const FrameContext> context() const { return context_; }
  // The map's mutex: held while a frame is tracked and while local mapping or loop closing
  // changes the map (for a look at the map from another thread).
  std::mutex& map_mutex() { return map_.mutex(); }

 private:
  struct Record {
    std::int64_t timestamp_ns;
    KeyFrame* reference;
    Rigid3 T_cr;
  };
  std::shared_ptr<const FrameContext> context_;
  SlamConfig config_;
  Map map_;
  std::unique_ptr<Relocalizer> relocalizer_;  // the keyframe database; null without a vocabulary
  Tracker tracker_;
  LocalMapper mapper_;
  std::unique_ptr<detail::InertialMapping> inertial_;
  std::unique_ptr<LoopCloser> loop_closer_;  // with a vocabulary and SlamConfig::loop_closing
  // Threaded with a relocalization descriptor: lost frames are described on its thread; the
  // newest descriptor it finished, for the next lost frame with features.
  std::unique_ptr<detail::LostFrameDescriber> lost_frame_describer_;
  std::vector<float> lost_descriptor_;
  void forget_lost_descriptors();  // tracking recovered or the map was reset
  std::shared_ptr<const ImuPreintegration> preintegrate(std::int64_t t0, std::int64_t t1, std::string& note) const;

  std::vector<Record> records_;
  std::uint64_t next_frame_id_ = 0;
  std::uint64_t loaded_keyframes_ = 0;  // keyframes 0 .. loaded_keyframes_ - 1 came from a map file
  std::int64_t last_timestamp_ns_ = 0;
  ImuMeasurements imu_;  // samples not yet consumed, with the last one before the previous frame
};

}  // namespace orbgpu::slam
