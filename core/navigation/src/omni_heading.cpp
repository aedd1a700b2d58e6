#include "visnav/navigation/omni_heading.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <vector>

#include "visnav/geometry/robot_pose.h"
#include "visnav/vision/matcher.h"

namespace visnav::navigation {

namespace {

/// Azimuth (rad, + left) of an omni pixel: u = c - r sin a, v = c - r cos a (omni_projection.h).
double azimuthOf(const geometry::ParabolicOmniModel& m, float u, float v) {
  return std::atan2(m.centre() - u, m.centre() - v);
}

}  // namespace

std::optional<OmniHeading> omniHeading(const vision::FeatureSet& current,
                                       const vision::FeatureSet& taught,
                                       const geometry::ParabolicOmniModel& model,
                                       const OmniHeadingSettings& s) {
  const auto matches = vision::Matcher({s.ratio, false}).match(current, taught);
  const int n = int(matches.size());
  if (n < std::max(3, s.minInliers)) return std::nullopt;
  // Per match the taught azimuth a and the shift a_taught - a_current. Model: the rotation plus
  // the first-order parallax of a translation (tx, tz) at a mean depth d,
  //   shift(a) = delta + (tx cos a - tz sin a) / d = delta + A cos a + B sin a.
  Eigen::MatrixX3d rows(n, 3);
  Eigen::VectorXd shift(n);
  for (int i = 0; i < n; ++i) {
    const auto& c = current.features[std::size_t(matches[std::size_t(i)].query)];
    const auto& t = taught.features[std::size_t(matches[std::size_t(i)].train)];
    const double a = azimuthOf(model, t.u, t.v);
    rows.row(i) << 1.0, std::cos(a), std::sin(a);
    shift(i) = geometry::wrapAngle(a - azimuthOf(model, c.u, c.v));
  }
  const double band = s.inlierDeg * std::numbers::pi / 180.0;
  auto inliersOf = [&](const Eigen::Vector3d& m) {
    std::vector<int> in;
    for (int i = 0; i < n; ++i)
      if (std::abs(geometry::wrapAngle(shift(i) - rows.row(i).dot(m))) <= band) in.push_back(i);
    return in;
  };
  auto fit = [&](const std::vector<int>& in) -> std::optional<Eigen::Vector3d> {
    Eigen::MatrixX3d a(Eigen::Index(in.size()), 3);
    Eigen::VectorXd b(Eigen::Index(in.size()));
    for (std::size_t k = 0; k < in.size(); ++k) {
      a.row(Eigen::Index(k)) = rows.row(in[k]);
      // unwrapped about the model the inliers were chosen by: within the band of it
      b(Eigen::Index(k)) = shift(in[k]);
    }
    const Eigen::Matrix3d ata = a.transpose() * a;
    if (std::abs(ata.determinant()) < 1e-9) return std::nullopt;
    return Eigen::Vector3d(ata.ldlt().solve(a.transpose() * b));
  };
  // RANSAC over minimal triples with a fixed seed (the same answer every run), then least
  // squares on the consensus, twice.
  cv::RNG rng(0x5eed);
  std::vector<int> best;
  for (int it = 0; it < s.iterations; ++it) {
    std::vector<int> triple{rng.uniform(0, n), rng.uniform(0, n), rng.uniform(0, n)};
    if (triple[0] == triple[1] || triple[1] == triple[2] || triple[0] == triple[2]) continue;
    const auto m = fit(triple);
    if (!m) continue;
    auto in = inliersOf(*m);
    if (in.size() > best.size()) best = std::move(in);
  }
  for (int refine = 0; refine < 2 && best.size() >= 3; ++refine) {
    const auto m = fit(best);
    if (!m) return std::nullopt;
    best = inliersOf(*m);
  }
  if (int(best.size()) < s.minInliers || double(best.size()) < s.minShare * n) return std::nullopt;
  const auto m = fit(best);
  if (!m) return std::nullopt;
  return OmniHeading{geometry::wrapAngle((*m)(0)), n, int(best.size())};
}

}  // namespace visnav::navigation
