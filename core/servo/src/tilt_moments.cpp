#include "visnav/servo/tilt_moments.h"

#include <cmath>

namespace visnav::servo {

std::optional<TiltMoments> tiltMoments(const std::vector<Eigen::Vector2d>& points,
                                       const std::vector<Eigen::Vector2d>& reference) {
  const std::size_t n = points.size();
  if (n < 2 || reference.size() != n) return std::nullopt;
  double sumL = 0, a = 0, b = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double l = (points[j] - points[i]).norm();  // eq. 5.5
      sumL += l;
      a += (-reference[i].y() - reference[j].y()) * l;  // eq. 5.3
      b += (-reference[i].x() - reference[j].x()) * l;  // eq. 5.4
    }
  if (!(sumL > 1e-9)) return std::nullopt;
  return TiltMoments{a / sumL, b / sumL};
}

std::optional<Eigen::Vector2d> tiltSensitivity(const std::vector<Eigen::Vector2d>& reference,
                                               double focal) {
  const std::size_t n = reference.size();
  if (n < 3 || !(focal > 0)) return std::nullopt;
  // Image velocity of a centred pixel under a unit camera rotation about x and about y
  // (rotational columns of eq. 2.16, in pixels): depth-free.
  const auto rotX = [focal](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(p.x() * p.y() / focal, focal + p.y() * p.y() / focal);
  };
  const auto rotY = [focal](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(-(focal + p.x() * p.x() / focal), -p.x() * p.y() / focal);
  };
  const auto fm = tiltMoments(reference, reference);
  if (!fm) return std::nullopt;
  double sumL = 0, sumDL_x = 0, sumDL_y = 0, da = 0, db = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector2d d = reference[j] - reference[i];
      const double l = d.norm();
      if (l < 1e-9) continue;
      const double dlx = d.dot(rotX(reference[j]) - rotX(reference[i])) / l;
      const double dly = d.dot(rotY(reference[j]) - rotY(reference[i])) / l;
      sumL += l;
      sumDL_x += dlx;
      sumDL_y += dly;
      da += (-reference[i].y() - reference[j].y()) * dlx;
      db += (-reference[i].x() - reference[j].x()) * dly;
    }
  if (!(sumL > 1e-9)) return std::nullopt;
  // d(A/S) = (dA - f dS) / S
  const Eigen::Vector2d s((da - fm->alpha * sumDL_x) / sumL, (db - fm->beta * sumDL_y) / sumL);
  if (!std::isfinite(s.x()) || !std::isfinite(s.y())) return std::nullopt;
  return s;
}

}  // namespace visnav::servo
