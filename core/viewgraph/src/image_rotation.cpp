#include "visnav/viewgraph/image_rotation.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "visnav/vision/orientation_change.h"

namespace visnav::viewgraph {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

ImageRotation measuredRotation(const ViewImage& current, const ViewImage& reference,
                               const std::vector<vision::FeatureMatch>& matches) {
  // Matches whose indices fall outside the feature sets are left out here, where
  // vision::orientationChanges would throw: a stale match costs the check one vote, not the
  // estimate.
  const auto& q = current.features.features;
  const auto& t = reference.features.features;
  std::vector<double> changes;
  changes.reserve(matches.size());
  for (const auto& m : matches)
    if (m.query >= 0 && m.train >= 0 && std::size_t(m.query) < q.size() &&
        std::size_t(m.train) < t.size())
      changes.push_back(double(q[std::size_t(m.query)].phi) - double(t[std::size_t(m.train)].phi));
  ImageRotation out;
  out.matches = int(changes.size());
  if (const auto mean = vision::circularMean(changes)) {
    out.deg = mean->deg;
    out.coherence = mean->resultantLength;
  }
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
