#include "visnav/navigation/homing_errors.h"

#include <cmath>

#include "epipolar_motion.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/servo/virtual_plane_controller.h"

namespace visnav::navigation {

PlanarHomingErrors planarHomingErrors(const std::vector<HomingPair>& pairs, VirtualPlaneKind plane,
                                      const HomingErrorSettings& s) {
  PlanarHomingErrors out;
  servo::MatchedPairs mp;
  for (const auto& p : pairs) {
    mp.current.emplace_back(s.focal * p.xCur, s.focal * p.yCur);
    mp.reference.emplace_back(s.focal * p.xRef, s.focal * p.yRef);
    mp.currentSigma.push_back(p.sigmaCur);
    mp.referenceSigma.push_back(p.sigmaRef);
    mp.orientationChangeDeg.push_back(p.orientationChangeDeg);
  }
  geometry::CameraIntrinsics k;
  k.fx = k.fy = s.focal;
  k.cx = k.cy = 0.0;
  servo::VirtualPlaneSettings vs;
  vs.ransacThresholdPx = s.ransacThresholdPx;
  // The expected normal of the feature plane in the virtual camera (OpenCV's n . X = d > 0)
  // picks the physical decomposition: a wall ahead on the vertical plane, texture above
  // (ceiling-like, parallel to the plane) on the horizontal one.
  vs.referenceNormal = Eigen::Vector3d(0, 0, 1);
  // Steps 1-3 of tables 4.2/4.3: homography, decomposition, back-rotation, centroids.
  auto e = servo::virtualPlaneErrors(mp, k, vs);
  out.matches = int(pairs.size());
  out.inliers = e.inliers;
  // Features on several planes (a corridor's walls): one homography explains one of them and
  // its decomposition misreads the rest as rotation. Where the essential matrix explains clearly
  // more pairs, its yaw back-rotates them instead (docs/thesis-errata.md, table 4.2 step 1).
  bool epipolar = false;
  Eigen::Vector3d t = e.translation;
  // The essential matrix has at most every pair as inlier: a homography that explains the
  // share of all pairs cannot be beaten, so the second fit is skipped (planar views).
  const bool homographySuffices =
      e.valid && double(e.inliers) >= s.epipolarShare * double(pairs.size());
  if (s.epipolarShare > 0.0 && int(pairs.size()) >= 8 && !homographySuffices) {
    const auto em = epipolarMotion(pairs, plane, s.focal, s.ransacThresholdPx);
    if (em.valid && (!e.valid || double(e.inliers) < s.epipolarShare * double(em.inliers))) {
      servo::VirtualPlaneEstimate ee;
      ee.matches = out.matches;
      ee.inliers = em.inliers;
      ee.rotation = em.rotation;
      if (servo::virtualPlaneMoments(mp, em.inlierIndex, em.rotation, k, ee)) {
        ee.valid = true;
        e = ee;
        t = em.translation;
        epipolar = true;
        out.inliers = em.inliers;
      }
    }
  }
  out.model = epipolar ? HomingErrorModel::Epipolar : HomingErrorModel::Homography;
  if (!e.valid) {
    out.reason = e.reason;
    return out;
  }
  double tForward = 0.0;
  if (plane == VirtualPlaneKind::Vertical) {
    // e_x ~ Delta x / z (current depth), e_z = 1 - z / z* ~ Delta z / z*: in units of z*,
    // Delta x = e_x (1 - e_z). The yaw is about the camera's y (down): a left turn of the
    // current view is theta_u.y < 0, so the turn back to the goal heading is +theta_u.y.
    out.longitudinal = e.e[servo::kZ];
    out.lateral = e.e[servo::kX] * (1.0 - e.e[servo::kZ]);
    out.heading = e.e[servo::kBeta];
    tForward = t.z();
  } else {
    // Horizontal plane (x right, y forward, z up): both translations scale with the constant
    // feature height (eq. 4.2's k_i); the yaw is about z_V (up), + left.
    out.lateral = e.e[servo::kX];
    out.longitudinal = e.e[servo::kY];
    out.heading = -e.e[servo::kGamma];
    tForward = t.y();
  }
  // The essential matrix's translation has no scale: its size comes from the centroids.
  out.translationNorm =
      epipolar ? std::hypot(out.lateral, out.longitudinal) : std::hypot(t.x(), tForward);
  if (out.translationNorm >= s.minTranslation) {
    out.bearing = std::atan2(-t.x(), tForward);  // eq. 4.23, measured from the heading
    out.bearingFromTranslation = true;
  } else {
    // The goal lies at -(lateral, longitudinal) in the goal frame; seen from the current
    // heading, which is -heading left of the goal's.
    out.bearing = geometry::wrapAngle(std::atan2(out.lateral, -out.longitudinal) + out.heading);
  }
  if (!std::isfinite(out.lateral) || !std::isfinite(out.longitudinal) ||
      !std::isfinite(out.heading) || !std::isfinite(out.bearing)) {
    out.reason = "non-finite homing error";
    return out;
  }
  out.valid = true;
  return out;
}

}  // namespace visnav::navigation
