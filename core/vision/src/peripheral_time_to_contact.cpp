#include "visnav/vision/peripheral_time_to_contact.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace visnav::vision {

PeripheralTimeToContact peripheralTimeToContact(const FlowField& flow,
                                                const geometry::CameraIntrinsics& view,
                                                const Eigen::Matrix3d& oRv,
                                                const PeripheralTimeToContactSettings& s) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  PeripheralTimeToContact out;
  if (!(flow.dt > 0)) return out;
  auto bearing = [&](cv::Point2f p) {
    const Eigen::Vector3d r =
        oRv * Eigen::Vector3d((p.x - view.cx) / view.fx, (p.y - view.cy) / view.fy, 1);
    return std::atan2(r.x(), r.z());  // azimuth from the driving direction, + = left
  };
  std::vector<double> est;
  for (const auto& f : flow.vectors) {
    const double a = bearing(f.from), b = bearing(f.to);
    const double phi = 0.5 * (a + b), rate = (b - a) / flow.dt;
    const double mag = std::abs(phi);
    if (mag < s.minBearingDeg * kDeg || mag > s.maxBearingDeg * kDeg) continue;
    // Approaching: the bearing grows away from the driving direction (rate has phi's sign).
    if (!(rate * phi > 0)) continue;
    const double ttc = std::cos(phi) * std::sin(phi) / rate;  // eq. 3.4
    if (std::isfinite(ttc)) est.push_back(std::min(ttc, s.maxTtc));
  }
  out.estimates = int(est.size());
  if (out.estimates < s.minEstimates) {
    out.estimates = 0;
    return out;
  }
  std::vector<double> sorted = est;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2),
                   sorted.end());
  out.ttc = sorted[sorted.size() / 2];
  double mu = 0, sigma = 0;
  for (double t : est) mu += t;
  mu /= double(est.size());
  for (double t : est) sigma += (t - mu) * (t - mu);
  sigma = std::sqrt(sigma / double(est.size() - 1));
  double conf = 0;
  for (double t : est)
    conf += sigma <= 0 ? 1.0 : (std::abs(t - mu) < sigma ? 1.0 - std::abs(t - mu) / sigma : 0.0);
  out.confidence = conf / double(est.size());  // eq. 3.5 fixed
  return out;
}

}  // namespace visnav::vision
