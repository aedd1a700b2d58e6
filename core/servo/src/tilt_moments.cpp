#include "visnav/servo/tilt_moments.h"

#include <cmath>

namespace visnav::servo {

// Scalar code rather than Eigen 2-vector expressions: the loop runs over n(n-1)/2 pairs every
// servo cycle, and under the sanitizers Eigen's expression templates are not inlined (there this
// function was half of a servo run's time).
std::optional<TiltMoments> tiltMoments(const std::vector<Eigen::Vector2d>& current,
                                       const std::vector<Eigen::Vector2d>& reference,
                                       double focal) {
  const std::size_t n = reference.size();
  if (n < 3 || current.size() != n || !(focal > 0)) return std::nullopt;
  const double f = focal;
  double sumL = 0, a = 0, b = 0;                       // current lengths, reference weights
  double sumLRef = 0, aRef = 0, bRef = 0;              // reference lengths and weights
  double sumLS = 0, dSx = 0, dSy = 0, da = 0, db = 0;  // their derivatives at the reference
  for (std::size_t i = 0; i < n; ++i) {
    const double ui = reference[i].x(), vi = reference[i].y();
    for (std::size_t j = i + 1; j < n; ++j) {
      const double uj = reference[j].x(), vj = reference[j].y();
      const double wa = -vi - vj, wb = -ui - uj;  // eq. 5.3, 5.4 weights
      const double cx = current[j].x() - current[i].x(), cy = current[j].y() - current[i].y();
      const double l = std::sqrt(cx * cx + cy * cy);  // eq. 5.5
      sumL += l;
      a += wa * l;
      b += wb * l;
      const double dx = uj - ui, dy = vj - vi;
      const double lRef = std::sqrt(dx * dx + dy * dy);
      sumLRef += lRef;
      aRef += wa * lRef;
      bRef += wb * lRef;
      if (lRef < 1e-9) continue;
      // Image velocity of each end under a unit camera rotation about x and about y (rotational
      // columns of eq. 2.16, in pixels), projected on the line: the length's derivative.
      const double rxu = uj * vj / f - ui * vi / f, rxv = (f + vj * vj / f) - (f + vi * vi / f);
      const double ryu = -(f + uj * uj / f) - -(f + ui * ui / f), ryv = -uj * vj / f - -ui * vi / f;
      const double dlx = (dx * rxu + dy * rxv) / lRef;
      const double dly = (dx * ryu + dy * ryv) / lRef;
      sumLS += lRef;
      dSx += dlx;
      dSy += dly;
      da += wa * dlx;
      db += wb * dly;
    }
  }
  if (!(sumL > 1e-9) || !(sumLRef > 1e-9) || !(sumLS > 1e-9)) return std::nullopt;
  TiltMoments m;
  m.alpha = a / sumL;
  m.beta = b / sumL;
  m.alphaRef = aRef / sumLRef;
  m.betaRef = bRef / sumLRef;
  // d(A/S) = (dA - f dS) / S
  m.sensitivity = {(da - m.alphaRef * dSx) / sumLS, (db - m.betaRef * dSy) / sumLS};
  if (!std::isfinite(m.sensitivity.x()) || !std::isfinite(m.sensitivity.y())) return std::nullopt;
  return m;
}

}  // namespace visnav::servo
