#include "visnav/viewgraph/image_rotation.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace visnav::viewgraph {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

ImageRotation measuredRotation(const ViewImage& current, const ViewImage& reference,
                               const std::vector<vision::FeatureMatch>& matches) {
  ImageRotation out;
  double c = 0.0, s = 0.0;
  const auto& q = current.features.features;
  const auto& t = reference.features.features;
  for (const auto& m : matches) {
    if (m.query < 0 || m.train < 0 || std::size_t(m.query) >= q.size() ||
        std::size_t(m.train) >= t.size())
      continue;
    const double d =
        (double(q[std::size_t(m.query)].phi) - double(t[std::size_t(m.train)].phi)) * kDeg;
    c += std::cos(d), s += std::sin(d);
    ++out.matches;
  }
  if (out.matches == 0) return out;
  out.deg = std::atan2(s, c) / kDeg;
  out.coherence = std::hypot(c, s) / out.matches;
  return out;
}

double predictedRotationDeg(const Eigen::Matrix3d& current, const Eigen::Matrix3d& reference) {
  const Eigen::Vector3d x = current.transpose() * reference.col(0);
  return std::atan2(x.y(), x.x()) / kDeg;
}

std::optional<Eigen::Matrix3d> uprightCameraRotation(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(direction);
  if (!(x.norm() > 1e-9)) return std::nullopt;
  Eigen::Matrix3d r;
  r.col(0) = x.normalized();
  r.col(2) = -direction.normalized();
  r.col(1) = r.col(2).cross(r.col(0));
  return r;
}

}  // namespace visnav::viewgraph
