// PoseEstimator's image rotation check (PoseEstimationSettings::rotationConsistency): the
// rotations measured against the most similar views, an estimate's disagreement with them, and
// where the interpolation starts again when it disagrees.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "visnav/viewgraph/image_rotation.h"
#include "visnav/viewgraph/pose_estimation.h"

namespace visnav::viewgraph {

std::vector<PoseEstimator::RotationEvidence> PoseEstimator::rotationEvidence(
    const ViewImage& current, const CurrentMatches& m, const PoseEstimationSettings& s) const {
  constexpr int kMinMatches = 5;
  std::vector<int> order(views_.size());
  std::iota(order.begin(), order.end(), 0);
  const std::size_t k = std::min(order.size(), std::size_t(std::max(0, s.rotationViews)));
  std::partial_sort(
      order.begin(), order.begin() + std::ptrdiff_t(k), order.end(),
      [&](int a, int b) { return m.similarity[std::size_t(a)] > m.similarity[std::size_t(b)]; });
  std::vector<RotationEvidence> out;
  for (std::size_t i = 0; i < k; ++i) {
    const int v = order[i];
    const auto r =
        measuredRotation(current, views_[std::size_t(v)].image, m.matches[std::size_t(v)]);
    if (r.matches >= kMinMatches && r.coherence >= s.minRotationCoherence)
      out.push_back({v, r.deg});
  }
  return out;
}

double PoseEstimator::rotationResidualDeg(const std::vector<RotationEvidence>& evidence,
                                          const Eigen::Matrix3d& r) const {
  if (evidence.empty()) return 0.0;
  double squares = 0.0;
  for (const auto& e : evidence) {
    const double d = azimuthDifferenceDeg(
        e.deg, predictedRotationDeg(r, views_[std::size_t(e.view)].pose->linear()));
    squares += d * d;
  }
  return std::sqrt(squares / double(evidence.size()));
}

std::optional<std::array<int, 3>> PoseEstimator::rotationRestart(
    const std::vector<int>& ranked, const std::vector<RotationEvidence>& evidence, int level,
    double minNeighbourAngleDeg) const {
  // The most similar direction (of 12) whose own camera explains the rotations best, with the
  // two most similar of its 8 nearest directions that span a region.
  constexpr std::size_t kCandidates = 12, kNearest = 8;
  int seed = -1;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < std::min(kCandidates, ranked.size()); ++k) {
    const int d = ranked[k];
    const int v = directionViews_[std::size_t(d)][std::size_t(level)];
    const double r = rotationResidualDeg(evidence, views_[std::size_t(v)].pose->linear());
    if (r < best) best = r, seed = d;
  }
  if (seed < 0) return std::nullopt;
  std::vector<std::pair<double, int>> near;
  for (const int d : ranked)
    if (d != seed)
      near.emplace_back(-directions_[std::size_t(d)].dot(directions_[std::size_t(seed)]), d);
  std::sort(near.begin(), near.end());
  if (near.size() > kNearest) near.resize(kNearest);
  std::array<int, 3> again{seed, -1, -1};
  for (const int d : ranked) {  // by similarity, among the seed's nearest
    if (std::none_of(near.begin(), near.end(), [d](const auto& x) { return x.second == d; }))
      continue;
    if (again[1] < 0) {
      again[1] = d;
    } else {
      const ViewTriangle t{directions_[std::size_t(again[0])], directions_[std::size_t(again[1])],
                           directions_[std::size_t(d)]};
      if (smallestAngleDeg(t) >= minNeighbourAngleDeg) {
        again[2] = d;
        return again;
      }
    }
  }
  return std::nullopt;
}

}  // namespace visnav::viewgraph
