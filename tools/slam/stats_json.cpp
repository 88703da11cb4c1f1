#include "stats_json.hpp"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/tool_error.hpp"

namespace orbgpu::tools {

void write_stats_json(const std::filesystem::path& file, const SlamOptions& options, const RunSummary& summary) {
  nlohmann::ordered_json j;
  j["sequence"] = summary.sequence_description;
  j["backend"] = to_string(options.backend);
  j["sequential"] = options.slam.sequential;
  j["pipelined_extraction"] = summary.pipelined;
  j["warnings"] = summary.warnings;
  j["settings"] = {{"nfeatures", options.extractor.nfeatures},
                   {"scale_factor", options.extractor.scale_factor},
                   {"nlevels", options.extractor.nlevels},
                   {"ini_th_fast", options.extractor.ini_th_fast},
                   {"min_th_fast", options.extractor.min_th_fast},
                   {"th_depth_baselines", options.slam.th_depth_baselines}};
  j["camera"] = {{"fx", summary.camera.fx}, {"fy", summary.camera.fy}, {"cx", summary.camera.cx},
                 {"cy", summary.camera.cy}, {"bf", summary.camera.bf}, {"rectified_here", summary.rectified_here}};
  auto& frames = j["frames"];
  frames = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < summary.frames.size(); ++i) {
    const FrameStats& f = summary.frames[i];
    nlohmann::ordered_json o;
    o["index"] = i;
    o["timestamp"] = f.report.timestamp_ns;
    if (f.skipped) {
      o["state"] = "skipped";
      o["reason"] = f.skip_reason;
    } else {
      o["state"] = slam::to_string(f.report.state);
      o["tracked_points"] = f.report.tracked_points;
      o["stereo_points"] = f.report.stereo_points;
      o["keyframe"] = f.report.keyframe;
      o["new_map"] = f.report.new_map;
      o["relocalized"] = f.report.relocalized;
      o["features_ms"] = f.features_ms;  // extraction of both images and stereo matching
      const auto optional_ms = [](const std::optional<double>& ms) {
        return ms ? nlohmann::ordered_json(*ms) : nlohmann::ordered_json(nullptr);
      };
      o["left_extraction_ms"] = optional_ms(f.left_extraction_ms);  // null: Cuda (one submission per pair)
      o["right_extraction_ms"] = optional_ms(f.right_extraction_ms);
      o["stereo_matching_ms"] = optional_ms(f.stereo_matching_ms);
      o["tracking_ms"] = f.report.tracking_ms;
      o["tracking_cpu_ms"] = f.report.tracking_cpu_ms;
      o["local_mapping_ms"] = f.report.local_mapping_ms;
      o["loop_closing_ms"] = f.report.loop_closing_ms;
      o["map_keyframes"] = f.report.map_keyframes;
      o["map_points"] = f.report.map_points;
      if (summary.mode == "stereo-inertial") {
        o["imu_initialized"] = f.report.imu_initialized;
        if (f.report.has_nav) {
          const auto v3 = [](const Eigen::Vector3d& v) { return nlohmann::ordered_json::array({v.x(), v.y(), v.z()}); };
          o["velocity"] = v3(f.report.nav.v_wb);
          o["gyro_bias"] = v3(f.report.nav.bias.gyro);
          o["accel_bias"] = v3(f.report.nav.bias.accel);
        }
        if (!f.report.imu_note.empty()) o["imu_note"] = f.report.imu_note;
      }
    }
    frames.push_back(o);
  }
  if (summary.mode == "stereo-inertial") {
    auto& events = j["inertial_events"];
    events = nlohmann::ordered_json::array();
    for (const auto& e : summary.inertial_events)
      events.push_back({{"timestamp", e.timestamp_ns}, {"kind", e.kind}, {"detail", e.detail}});
  }
  auto& loops = j["loops"];
  loops = nlohmann::ordered_json::array();
  for (const slam::LoopEvent& e : summary.loops.events)
    loops.push_back({{"frame", e.frame}, {"keyframe", e.keyframe}, {"loop_keyframe", e.loop_keyframe},
                     {"bow_matches", e.bow_matches}, {"ransac_inliers", e.ransac_inliers}, {"inliers", e.inliers},
                     {"confirmations", e.confirmations}, {"retry", e.retry}, {"jump_m", e.jump_m}, {"implausible", e.implausible},
                     {"tilt_rad", e.tilt_rad}, {"tilted", e.tilted}, {"accepted", e.accepted}, {"ms", e.ms},
                     {"snapshot_ms", e.snapshot_ms}, {"correction_ms", e.correction_ms}, {"fuse_ms", e.fuse_ms},
                     {"move_ms", e.move_ms}, {"merge_ms", e.merge_ms}, {"connections_ms", e.connections_ms},
                     {"essential_graph_ms", e.essential_graph_ms},
                     {"essential_graph_solve_ms", e.essential_graph_solve_ms}});
  // --place-recognition: the CNN retriever's queries and the gate's thresholds.
  {
    const slam::RetrieverStats& r = summary.loops.retriever;
    auto& p = j["place_recognition"];
    p["method"] = options.place_recognition;
    if (r.enabled) {
      p["model"] = r.model;
      p["dimension"] = r.dimension;
      p["exclude_recent"] = r.exclude_recent;
      p["top_k"] = r.top_k;
      p["keyframes_described"] = r.described;
      p["keyframes_without_descriptor"] = r.without_descriptor;
      p["descriptor_errors"] = r.descriptor_errors;
      if (r.descriptor_errors > 0)
        p["first_descriptor_error"] = r.first_descriptor_error;
      else
        p["first_descriptor_error"] = nullptr;
      p["descriptor_ms_per_keyframe"] = r.described > 0 ? r.descriptor_ms / r.described : 0.0;
      double low = 0, high = 0, sum = 0;
      std::size_t judged = 0;
      auto& queries = p["queries"];
      queries = nlohmann::ordered_json::array();
      for (const slam::RetrieverQuery& q : r.queries) {
        nlohmann::ordered_json survivors = nlohmann::ordered_json::array();
        for (const place::RetrievalMatch& m : q.survivors) survivors.push_back({{"keyframe", m.id}, {"score", m.score}});
        queries.push_back({{"keyframe", q.keyframe}, {"scored", q.scored}, {"threshold", q.threshold},
                           {"best_score", q.best_score}, {"survivors", survivors}, {"descriptor_ms", q.descriptor_ms}});
        if (q.scored == 0) continue;
        low = judged == 0 ? q.threshold : std::min(low, q.threshold);
        high = judged == 0 ? q.threshold : std::max(high, q.threshold);
        sum += q.threshold;
        ++judged;
      }
      p["threshold"] = {{"queries", judged}, {"min", low}, {"max", high},
                        {"mean", judged > 0 ? sum / static_cast<double>(judged) : 0.0},
                        {"last", r.queries.empty() ? 0.0 : r.queries.back().threshold}};
      p["survivors"] = r.survivors;
      p["candidates"] = r.candidates;
      p["loops_accepted"] = r.accepted;
      p["relocalization_queries"] = r.relocalization_queries;
      p["relocalization_candidates"] = r.relocalization_candidates;
    }
  }
  auto& s = j["summary"];
  s["mode"] = summary.mode;
  s["frames"] = summary.frames.size();
  s["tracked"] = summary.tracked;
  s["lost"] = summary.lost;
  s["imu_carried"] = summary.imu_carried;
  s["relocalizing"] = summary.relocalizing;
  s["relocalizations"] = summary.relocalizations;
  s["skipped"] = summary.skipped;
  s["not_initialized"] = summary.uninitialized;
  s["keyframes"] = summary.keyframes;
  s["map_points"] = summary.map_points;
  s["maps"] = summary.maps;
  s["loop_closing"] = summary.loop_closing;
  s["loop_candidates"] = summary.loops.candidates;
  s["loops_detected"] = summary.loops.detected;
  s["loops_accepted"] = summary.loops.accepted;
  s["verifications_redone"] = summary.loops.verifications_redone;
  s["essential_graphs_redone"] = summary.loops.essential_graphs_redone;
  s["wall_s"] = summary.wall_s;
  s["mean_fps"] = summary.wall_s > 0 ? static_cast<double>(summary.frames.size()) / summary.wall_s : 0.0;
  s["mean_features_ms"] = summary.mean_features_ms;
  s["mean_tracking_ms"] = summary.mean_tracking_ms;
  s["mean_tracking_cpu_ms"] = summary.mean_tracking_cpu_ms;
  s["mean_local_mapping_ms"] = summary.mean_local_mapping_ms;
  if (summary.kitti_trajectory) s["kitti_frames_without_pose"] = summary.kitti_frames_without_pose;
  if (summary.ate_rmse_m) s["ate_rmse_m"] = *summary.ate_rmse_m;
  if (summary.kitti_t_rel) s["kitti_t_rel_percent"] = *summary.kitti_t_rel;
  if (summary.kitti_r_rel) s["kitti_r_rel_deg_per_100m"] = *summary.kitti_r_rel;
  if (!summary.ate_note.empty()) s["ate_note"] = summary.ate_note;
  const auto map_file = [](const std::optional<RunSummary::MapFile>& m) {
    return m ? nlohmann::ordered_json{{"file", m->file}, {"keyframes", m->keyframes}, {"points", m->points},
                                      {"bytes", m->bytes}, {"seconds", m->seconds}}
             : nlohmann::ordered_json(nullptr);
  };
  j["map"] = {{"loaded_from", map_file(summary.loaded_map)},
              {"localize", options.localize},
              {"keyframes", summary.final_map_keyframes},
              {"points", summary.final_map_points},
              {"saved_to", map_file(summary.saved_map)}};
  std::ofstream out(file);
  out << j.dump(1) << '\n';
  if (!out) usage_error("cannot write " + file.string());
}

}  // namespace orbgpu::tools
