#include "orbgpu/slam/trajectory_io.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace orbgpu::slam {

std::string tum_line(const PoseStamped& pose) {
  Eigen::Quaterniond q(pose.T_wc.R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;  // one sign for the same rotation
  // + 0.0 turns -0.0 into 0.0: one spelling for the same pose.
  const auto z = [](double v) { return v + 0.0; };
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%lld %.9f %.9f %.9f %.9f %.9f %.9f %.9f", static_cast<long long>(pose.timestamp_ns),
                z(pose.T_wc.t.x()), z(pose.T_wc.t.y()), z(pose.T_wc.t.z()), z(q.x()), z(q.y()), z(q.z()), z(q.w()));
  return buf;
}

void write_tum(const std::filesystem::path& file, const std::vector<PoseStamped>& poses) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  for (const PoseStamped& p : poses) out << tum_line(p) << '\n';
  if (!out) throw std::runtime_error("error writing " + file.string());
}

}  // namespace orbgpu::slam
