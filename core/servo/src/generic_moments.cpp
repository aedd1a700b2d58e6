#include "visnav/servo/generic_moments.h"

#include <cmath>

#include "visnav/servo/tilt_moments.h"

namespace visnav::servo {

int minimumMatches(MomentDofs dofs) {
  return dofs == MomentDofs::Six ? 3 : 2;
}

MomentErrors momentErrors(const MatchedPairs& pairs, const GenericMomentsSettings& s) {
  MomentErrors out;
  const std::size_t n = pairs.size();
  out.matches = int(n);
  if (int(n) < minimumMatches(s.dofs)) {
    out.reason = "too few matched features: " + std::to_string(n) + " < " +
                 std::to_string(minimumMatches(s.dofs));
    return out;
  }
  // eq. 5.1 (errata) and eq. 5.2
  const auto roll = rollError(pairs.orientationChangeDeg, s.roll);
  if (!roll) {
    out.reason = "orientation changes cancel: no roll estimate";
    return out;
  }
  out.deltaFGamma = *roll;
  out.e[kGamma] = *roll;
  const auto cur = s.backRotation ? backRotate(pairs.current, *roll) : pairs.current;
  const auto& ref = pairs.reference;

  // f_z (eq. 5.6) or f_zd (eq. 5.7), reference recomputed on the matched subset (sec. 6.1)
  std::optional<double> fz, fzRef;
  if (s.depth == DepthMoment::MeanScale) {
    fz = meanScale(pairs.currentSigma);
    fzRef = meanScale(pairs.referenceSigma);
  } else {
    fz = meanPairDistance(cur);
    fzRef = meanPairDistance(ref);
  }
  if (!fz || !fzRef || !(*fz > 1e-9) || !(*fzRef > 1e-9)) {
    out.reason = "depth moment undefined (zero scale or coincident features)";
    return out;
  }
  out.e[kZ] = 1.0 - *fzRef / *fz;

  // f_x, f_y (eq. 5.10) with weights from the current (back-rotated) points
  std::vector<double> u(n), v(n), uv(n);
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = cur[i].x();
    v[i] = cur[i].y();
    uv[i] = u[i] * v[i];
  }
  CentroidWeights kind = s.centroid;
  if (s.dofs == MomentDofs::Four && kind == CentroidWeights::Decoupled6Dof)
    kind = CentroidWeights::Decoupled4Dof;
  const auto wx = centroidWeights(u, uv, kind, s.normalisation);
  const auto wy = centroidWeights(v, uv, kind, s.normalisation);
  out.centroidDegenerate = wx.degenerate || wy.degenerate;
  double ex = 0, ey = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ex += wx.w[i] * (cur[i].x() - ref[i].x());
    ey += wy.w[i] * (cur[i].y() - ref[i].y());
  }
  out.e[kX] = -ex / s.focal;
  out.e[kY] = -ey / s.focal;

  if (s.dofs == MomentDofs::Six) {
    // f_alpha, f_beta (eq. 5.3-5.5), in radians through their sensitivity at the reference
    const auto m = tiltMoments(cur, ref, s.focal);
    const double minSens = 1e-3 * s.focal;  // px/rad: below this the tilt is unobservable
    if (!m || std::abs(m->sensitivity.x()) < minSens || std::abs(m->sensitivity.y()) < minSens) {
      out.reason = "tilt moments unobservable (features nearly collinear)";
      if (!s.servoWithoutTilt) return out;
      out.tiltObservable = false;  // alpha and beta stay 0: the other four DOFs servo
    } else {
      out.e[kAlpha] = (m->alpha - m->alphaRef) / m->sensitivity.x();
      out.e[kBeta] = (m->beta - m->betaRef) / m->sensitivity.y();
    }
  }
  for (double x : out.e)
    if (!std::isfinite(x)) {
      out.reason = "non-finite moment";
      out.e = {};
      return out;
    }
  out.valid = true;
  return out;
}

}  // namespace visnav::servo
