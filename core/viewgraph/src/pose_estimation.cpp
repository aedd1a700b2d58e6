#include "visnav/viewgraph/pose_estimation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <numeric>

#include "visnav/viewgraph/image_rotation.h"
#include "visnav/viewgraph/view_interpolation.h"
#include "visnav/viewgraph/viewgraph_error.h"

namespace visnav::viewgraph {

namespace {

constexpr double kRadiusTolerance = 1e-3;           // m: views within 1 mm lie on one hemisphere
const double kDirectionTolerance = std::cos(1e-4);  // 0.006 deg: one direction of the grid
constexpr double kUprightTolerance = 0.02;          // about 1 deg of roll

/// The same three directions, in any order.
bool sameTriple(std::array<int, 3> a, std::array<int, 3> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

std::string describe(const Viewpoint& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(azimuth %.2f deg, elevation %.2f deg, radius %.1f mm)",
                v.azimuthDeg, v.elevationDeg, 1000.0 * v.radius);
  return buf;
}

}  // namespace

std::string toString(PoseMethod method) {
  switch (method) {
    case PoseMethod::Snn:
      return "snn";
    case PoseMethod::Wann:
      return "wann";
    case PoseMethod::Fsi:
      return "fsi";
    case PoseMethod::Sii:
      return "sii";
  }
  return "?";
}

PoseEstimator::PoseEstimator(std::vector<ReferenceView> views, FeatureMatcher matcher,
                             PoseEstimationSettings settings)
    : views_(std::move(views)), matcher_(std::move(matcher)), settings_(settings) {
  if (views_.size() < 3)
    throw ViewGraphError("pose estimation needs at least 3 reference views, got " +
                         std::to_string(views_.size()));
  if (!matcher_) throw ViewGraphError("pose estimation: no feature matcher");
  for (std::size_t i = 0; i < views_.size(); ++i) {
    const auto& v = views_[i];
    const std::string name = "reference view " + std::to_string(i) + " '" + v.name + "'";
    if (!v.pose) throw ViewGraphError(name + " has no capture pose");
    const Eigen::Vector3d p = v.pose->translation();
    if (!p.allFinite() || !(p.norm() > 0))
      throw ViewGraphError(name + " is not captured from a point around the object's centre");
    Viewpoint vp = viewpointOf(p);
    vp.radius = p.norm();
    viewpoints_.push_back(vp);
  }
  // The hemispheres' radii, then the grid of directions.
  std::vector<double> r;
  for (const auto& vp : viewpoints_) r.push_back(vp.radius);
  std::sort(r.begin(), r.end());
  for (const double x : r)
    if (radii_.empty() || x - radii_.back() > kRadiusTolerance) radii_.push_back(x);
  viewDirection_.assign(views_.size(), -1);
  viewRadius_.assign(views_.size(), -1);
  for (std::size_t i = 0; i < views_.size(); ++i) {
    const Eigen::Vector3d d = views_[i].pose->translation().normalized();
    int k = 0;
    while (k < int(directions_.size()) && directions_[std::size_t(k)].dot(d) < kDirectionTolerance)
      ++k;
    if (k == int(directions_.size())) {
      directions_.push_back(d);
      directionViews_.emplace_back(radii_.size(), -1);
    }
    const auto level = std::find_if(radii_.begin(), radii_.end(), [&](double x) {
      return std::abs(x - viewpoints_[i].radius) <= kRadiusTolerance;
    });
    const int ri = int(level - radii_.begin());
    auto& slot = directionViews_[std::size_t(k)][std::size_t(ri)];
    if (slot >= 0)
      throw ViewGraphError("reference views " + std::to_string(slot) + " and " + std::to_string(i) +
                           " share the viewpoint " + describe(viewpoints_[i]));
    slot = int(i);
    viewDirection_[i] = k;
    viewRadius_[i] = ri;
  }
  // The image rotation check needs upright reference cameras (rotationConsistency).
  uprightReferences_ = std::all_of(views_.begin(), views_.end(), [](const ReferenceView& v) {
    const auto upright = uprightCameraRotation(v.pose->translation().normalized());
    if (!upright) {  // straight above: any roll about the vertical is upright
      const Eigen::Matrix3d r = v.pose->linear();
      return r.col(2).z() < -1.0 + 1e-6;
    }
    return (*upright - v.pose->linear()).norm() < kUprightTolerance;
  });
  if (directions_.size() < 3)
    throw ViewGraphError("pose estimation needs reference views in at least 3 directions, got " +
                         std::to_string(directions_.size()));
  for (std::size_t k = 0; k < directions_.size(); ++k)
    for (std::size_t ri = 0; ri < radii_.size(); ++ri)
      if (directionViews_[k][ri] < 0) {
        Viewpoint vp = viewpointOf(directions_[k]);
        vp.radius = radii_[ri];
        throw ViewGraphError("no reference view at " + describe(vp) +
                             ": every direction needs a view on every radius");
      }
}

CurrentMatches PoseEstimator::match(const ViewImage& current) const {
  CurrentMatches m;
  m.matches.reserve(views_.size());
  for (const auto& v : views_) {
    m.matches.push_back(matcher_(current, v.image));
    const double n = double(v.image.features.size());
    m.similarity.push_back(n > 0 ? double(m.matches.back().size()) / n : 0.0);  // C_r
  }
  return m;
}

std::vector<int> PoseEstimator::rankedDirections(const CurrentMatches& m) const {
  std::vector<double> best(directions_.size(), 0.0);
  for (std::size_t v = 0; v < views_.size(); ++v)
    best[std::size_t(viewDirection_[v])] =
        std::max(best[std::size_t(viewDirection_[v])], m.similarity[v]);
  std::vector<int> order(directions_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return best[std::size_t(a)] > best[std::size_t(b)]; });
  while (!order.empty() && !(best[std::size_t(order.back())] > 0)) order.pop_back();
  return order;
}

PoseEstimator::Neighbours PoseEstimator::neighboursOf(const std::array<int, 3>& d) const {
  Neighbours n;
  n.directions = d;
  for (int j = 0; j < 3; ++j)
    n.triangle[std::size_t(j)] = directions_[std::size_t(d[std::size_t(j)])];
  return n;
}

PoseEstimate PoseEstimator::nearest(const CurrentMatches& m, PoseMethod method) const {
  PoseEstimate e;
  e.method = method;
  const auto best = std::max_element(m.similarity.begin(), m.similarity.end());
  if (best == m.similarity.end() || !(*best > 0)) {
    e.failure = "the current view shares no feature with any reference view";
    return e;
  }
  const int snn = int(best - m.similarity.begin());
  if (method == PoseMethod::Snn) {
    e.viewpoint = viewpoints_[std::size_t(snn)];
    e.neighbours = {snn, -1, -1};
    return e;
  }
  // eq. 6.8 over the three most similar directions (each by its most similar radius); the
  // azimuth as the weighted mean of unit vectors, correct across +-180 deg.
  const auto ranked = rankedDirections(m);
  double w = 0, c = 0, s = 0, el = 0, r = 0;
  for (std::size_t k = 0; k < std::min<std::size_t>(3, ranked.size()); ++k) {
    int view = -1;
    for (const int v : directionViews_[std::size_t(ranked[k])])
      if (view < 0 || m.similarity[std::size_t(v)] > m.similarity[std::size_t(view)]) view = v;
    const double cr = m.similarity[std::size_t(view)];
    const auto& vp = viewpoints_[std::size_t(view)];
    const double az = vp.azimuthDeg * std::numbers::pi / 180.0;
    w += cr, c += cr * std::cos(az), s += cr * std::sin(az);
    el += cr * vp.elevationDeg, r += cr * vp.radius;
    e.neighbours[k] = view;
  }
  e.viewpoint = {std::atan2(s, c) * 180.0 / std::numbers::pi, el / w, r / w};
  return e;
}

PoseEstimate PoseEstimator::estimate(const ViewImage& current, PoseMethod method) const {
  return estimate(current, match(current), method, settings_);
}

PoseEstimate PoseEstimator::estimate(const ViewImage& current, const CurrentMatches& m,
                                     PoseMethod method, const PoseEstimationSettings& s) const {
  if (m.matches.size() != views_.size() || m.similarity.size() != views_.size())
    throw ViewGraphError("pose estimation: matches for " + std::to_string(m.matches.size()) +
                         " views, the estimator has " + std::to_string(views_.size()));
  if (method == PoseMethod::Snn || method == PoseMethod::Wann) return nearest(m, method);
  PoseEstimate e = interpolate(current, m, method, s);
  if (method != PoseMethod::Sii || !s.fixedScaleFallback) return e;
  // FSI on the nearest hemisphere misses the radius by spacing / sqrt(12) RMS: an SII radius
  // that the angles determine no better than that is not observed.
  const double nearest = (radii_.back() - radii_.front()) /
                         double(std::max<std::size_t>(1, radii_.size() - 1)) / std::sqrt(12.0);
  const bool unobserved =
      e.interpolated && s.requireObservableRadius && !(e.radiusStdError <= nearest);
  if (e.interpolated && !unobserved) {
    if (!s.blendDirectionWithFsi) return e;
    // SII's three unknowns leave its direction looser than FSI's two where the angles barely
    // change with the distance: there the two directions count by their inverse variances.
    const PoseEstimate f = interpolate(current, m, PoseMethod::Fsi, s);
    if (f.interpolated && f.directionStdErrorDeg < e.directionStdErrorDeg) {
      const double ws = 1.0 / std::pow(std::max(e.directionStdErrorDeg, 1e-6), 2);
      const double wf = 1.0 / std::pow(std::max(f.directionStdErrorDeg, 1e-6), 2);
      const Eigen::Vector3d d =
          ws * viewDirection(e.viewpoint.azimuthDeg, e.viewpoint.elevationDeg) +
          wf * viewDirection(f.viewpoint.azimuthDeg, f.viewpoint.elevationDeg);
      const Viewpoint v = viewpointOf(d);
      e.viewpoint.azimuthDeg = v.azimuthDeg;
      e.viewpoint.elevationDeg = v.elevationDeg;
      e.directionStdErrorDeg = 1.0 / std::sqrt(ws + wf);
      e.directionBlended = true;
    }
    return e;
  }
  // Real features: the nine views of SII may share too few features for a triangle (the scale
  // changes by the hemispheres' ratio) while the most similar hemisphere's three share enough;
  // or they share triangles whose angles hardly change with the distance. FSI's estimate there
  // beats WANN's and SII's (docs/look-then-move.md "Rendered").
  PoseEstimate f = interpolate(current, m, PoseMethod::Fsi, s);
  if (!f.interpolated) return e;  // SII's own fit, its radius loose, or WANN's estimate
  f.method = PoseMethod::Sii;
  f.fixedScale = true;
  if (unobserved) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "scale-invariant: the radius is not observed (standard error %.1f mm, the "
                  "nearest hemisphere's %.1f mm)",
                  1000 * e.radiusStdError, 1000 * nearest);
    f.failure = why;
  } else {
    f.failure = "scale-invariant: " + e.failure;
  }
  return f;
}

PoseEstimate PoseEstimator::interpolate(const ViewImage& current, const CurrentMatches& m,
                                        PoseMethod method, const PoseEstimationSettings& s) const {
  PoseEstimate fallback = nearest(m, PoseMethod::Wann);
  fallback.method = method;
  if (!fallback.failure.empty()) return fallback;
  // The three most similar directions that span a region.
  const auto ranked = rankedDirections(m);
  std::array<int, 3> start{-1, -1, -1};
  if (ranked.size() >= 3) {
    start[0] = ranked[0], start[1] = ranked[1];
    for (std::size_t k = 2; k < ranked.size() && start[2] < 0; ++k) {
      const ViewTriangle t{directions_[std::size_t(ranked[0])], directions_[std::size_t(ranked[1])],
                           directions_[std::size_t(ranked[k])]};
      if (smallestAngleDeg(t) >= s.minNeighbourAngleDeg) start[2] = ranked[k];
    }
  }
  if (start[2] < 0) {
    fallback.failure = "no three reference directions sharing features span a region";
    return fallback;
  }
  // FSI: the hemisphere of the most similar view; SII: every hemisphere.
  const int snn =
      int(std::max_element(m.similarity.begin(), m.similarity.end()) - m.similarity.begin());
  std::vector<int> levels;
  if (method == PoseMethod::Fsi) {
    levels = {viewRadius_[std::size_t(snn)]};
  } else {
    levels.resize(radii_.size());
    std::iota(levels.begin(), levels.end(), 0);
  }
  PoseEstimate out = interpolateFrom(current, m, method, s, levels, start, fallback);
  if (!s.rotationConsistency || !uprightReferences_ || !out.interpolated) return out;
  const auto evidence = rotationEvidence(current, m, s);
  const auto camera = [](const PoseEstimate& e) {
    return uprightCameraRotation(viewDirection(e.viewpoint.azimuthDeg, e.viewpoint.elevationDeg));
  };
  const auto upright = camera(out);
  if (evidence.empty() || !upright) return out;
  out.rotationResidualDeg = rotationResidualDeg(evidence, *upright);
  if (out.rotationResidualDeg <= s.maxRotationResidualDeg) return out;
  // The estimate contradicts the image rotations (near the pole the interior angles of the
  // object's top cannot tell opposite azimuths apart): start again elsewhere.
  const auto again =
      rotationRestart(ranked, evidence, viewRadius_[std::size_t(snn)], s.minNeighbourAngleDeg);
  if (!again || sameTriple(*again, start)) return out;
  PoseEstimate other = interpolateFrom(current, m, method, s, levels, *again, fallback);
  const auto otherUpright = camera(other);
  if (!other.interpolated || !otherUpright) return out;
  other.rotationResidualDeg = rotationResidualDeg(evidence, *otherUpright);
  if (!(other.rotationResidualDeg < out.rotationResidualDeg)) return out;
  other.rotationReseeded = true;
  return other;
}

PoseEstimate PoseEstimator::interpolateFrom(const ViewImage& current, const CurrentMatches& m,
                                            PoseMethod method, const PoseEstimationSettings& s,
                                            const std::vector<int>& levels,
                                            std::array<int, 3> start,
                                            const PoseEstimate& fallback) const {
  std::vector<double> levelRadii;
  for (const int k : levels) levelRadii.push_back(radii_[std::size_t(k)]);
  PoseEstimate out = fallback;
  Neighbours n = neighboursOf(start);
  for (int attempt = 0;; ++attempt) {
    std::vector<const ViewImage*> refs;
    std::vector<const std::vector<vision::FeatureMatch>*> matches;
    for (const int d : n.directions)
      for (const int k : levels) {
        const int v = directionViews_[std::size_t(d)][std::size_t(k)];
        refs.push_back(&views_[std::size_t(v)].image);
        matches.push_back(&m.matches[std::size_t(v)]);
      }
    const auto angles = triangleAngles(current, refs, matches, s.triangles);
    ScaleRadius scale;
    if (method == PoseMethod::Sii && s.radiusFromFeatureScale)
      scale = scaleRadius(current, refs, matches, levelRadii);
    const auto fit = method == PoseMethod::Fsi
                         ? fixedScaleInterpolation(angles, s)
                         : scaleInvariantInterpolation(angles, levelRadii, s, &scale);
    if (!fit.ok) {
      if (attempt > 0) break;  // keep the last neighbours' estimate
      out.failure = fit.failure;
      // The most similar views share too little: try the triangle around WANN's estimate.
      const auto around = enclosingTriangle(
          directions_,
          viewDirection(fallback.viewpoint.azimuthDeg, fallback.viewpoint.elevationDeg), 8,
          s.minNeighbourAngleDeg);
      if (!s.falseNeighbourCorrection || !around || sameTriple(*around, n.directions))
        return out;  // WANN's estimate
      n = neighboursOf(*around);
      continue;
    }
    out.interpolated = true;
    out.failure.clear();
    out.triangles = fit.triangles;
    out.radiusStdError = fit.radiusStdError;
    out.directionStdErrorDeg =
        interpolatedDirectionStdErrorDeg(n.triangle, fit.lambda, fit.lambdaCovariance);
    out.corrections = attempt;
    for (int j = 0; j < 3; ++j)
      out.neighbours[std::size_t(j)] =
          directionViews_[std::size_t(n.directions[std::size_t(j)])][std::size_t(levels.front())];
    const double radius = method == PoseMethod::Fsi ? levelRadii.front() : fit.radius;
    const bool inside = insideTriangle(fit.lambda, s.insideTolerance);
    const auto place = [&](const Eigen::Vector3d& lambda) {
      Viewpoint vp = viewpointOf(interpolateDirection(n.triangle, lambda));
      vp.radius = radius;
      out.viewpoint = vp;
    };
    // Outside the assumed neighbours' region the estimate is restricted to it (thesis).
    place(inside ? fit.lambda : clampToTriangle(fit.lambda));
    out.clamped = !inside;
    if (!s.falseNeighbourCorrection || attempt >= s.maxCorrections) break;
    // False neighbours: the triangle of reference directions enclosing the (extrapolated)
    // estimate is not the one assumed. Interpolate again over it.
    const Eigen::Vector3d extrapolated = interpolateDirection(n.triangle, fit.lambda);
    const auto next = enclosingTriangle(directions_, extrapolated, 8, s.minNeighbourAngleDeg);
    if (!next || sameTriple(*next, n.directions)) break;
    n = neighboursOf(*next);
  }
  return out;
}

}  // namespace visnav::viewgraph
