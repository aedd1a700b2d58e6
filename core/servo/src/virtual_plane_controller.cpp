#include "visnav/servo/virtual_plane_controller.h"

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "visnav/servo/depth_moment.h"
#include "visnav/servo/matched_pairs.h"
#include "visnav/servo/weighted_centroid.h"

namespace visnav::servo {

namespace {

Eigen::Matrix3d toEigen(const cv::Mat& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m.at<double>(i, j);
  return r;
}

VirtualPlaneEstimate fail(VirtualPlaneEstimate e, std::string why) {
  e.valid = false;
  e.reason = std::move(why);
  return e;
}

bool failed(VirtualPlaneEstimate& e, std::string why) {
  e.valid = false;
  e.reason = std::move(why);
  return false;
}

}  // namespace

VirtualPlaneEstimate virtualPlaneErrors(const MatchedPairs& pairs,
                                        const geometry::CameraIntrinsics& camera,
                                        const VirtualPlaneSettings& s) {
  VirtualPlaneEstimate out;
  const int n = int(pairs.size());
  out.matches = n;
  if (n < s.minimumFeatures)
    return fail(out, "too few matched features: " + std::to_string(n) + " < " +
                         std::to_string(s.minimumFeatures));
  // Step 1 of table 5.2: homography reference -> current (x_cur ~ H x_ref), centred pixels, so
  // the calibration matrix has no principal point. RANSAC [49], then least squares on inliers.
  std::vector<cv::Point2f> ref, cur;
  ref.reserve(std::size_t(n));
  cur.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    ref.emplace_back(float(pairs.reference[std::size_t(i)].x()),
                     float(pairs.reference[std::size_t(i)].y()));
    cur.emplace_back(float(pairs.current[std::size_t(i)].x()),
                     float(pairs.current[std::size_t(i)].y()));
  }
  std::vector<unsigned char> mask;
  cv::Mat h = cv::findHomography(ref, cur, cv::RANSAC, s.ransacThresholdPx, mask, 2000, 0.995);
  if (h.empty()) return fail(out, "no homography (RANSAC found no consensus)");
  std::vector<cv::Point2f> refIn, curIn;
  std::vector<int> idx;
  for (int i = 0; i < n; ++i)
    if (mask[std::size_t(i)]) {
      refIn.push_back(ref[std::size_t(i)]);
      curIn.push_back(cur[std::size_t(i)]);
      idx.push_back(i);
    }
  out.inliers = int(idx.size());
  if (out.inliers < s.minimumFeatures)
    return fail(out, "too few homography inliers: " + std::to_string(out.inliers) + " < " +
                         std::to_string(s.minimumFeatures));
  h = cv::findHomography(refIn, curIn, 0);  // least-squares refinement on the inliers
  if (h.empty()) return fail(out, "least-squares homography failed (degenerate inliers)");

  // Decomposition (eq. 2.7, [47]): up to four (R, t/d, n). Pick the normal closest to the known
  // one among the solutions that see every inlier in front of the reference camera (n . m > 0).
  // Near the goal (t/d -> 0) the normal is unobservable and the visibility test can reject every
  // solution; then all are candidates: their rotations all tend to the true one as t/d -> 0.
  const cv::Matx33d k(camera.fx, 0, 0, 0, camera.fy, 0, 0, 0, 1);
  std::vector<cv::Mat> rs, ts, ns;
  const int count = cv::decomposeHomographyMat(h, k, rs, ts, ns);
  if (count < 1) return fail(out, "homography decomposition failed");
  double best = -2.0;
  bool bestVisible = false;
  for (int c = 0; c < count; ++c) {
    const Eigen::Vector3d nc(ns[std::size_t(c)].at<double>(0), ns[std::size_t(c)].at<double>(1),
                             ns[std::size_t(c)].at<double>(2));
    bool visible = true;
    for (const auto& p : refIn)
      visible = visible && nc.dot(Eigen::Vector3d(p.x / camera.fx, p.y / camera.fy, 1.0)) > 0;
    const double score = nc.dot(s.referenceNormal.normalized());
    if ((visible && !bestVisible) || (visible == bestVisible && score > best)) {
      best = score;
      bestVisible = visible;
      out.rotation = toEigen(rs[std::size_t(c)]);
      out.normal = nc;
      out.translation =
          Eigen::Vector3d(ts[std::size_t(c)].at<double>(0), ts[std::size_t(c)].at<double>(1),
                          ts[std::size_t(c)].at<double>(2));
    }
  }

  if (!virtualPlaneMoments(pairs, idx, out.rotation, camera, out)) return out;
  out.valid = true;
  return out;
}

bool virtualPlaneMoments(const MatchedPairs& pairs, const std::vector<int>& idx,
                         const Eigen::Matrix3d& rotation, const geometry::CameraIntrinsics& camera,
                         VirtualPlaneEstimate& out) {
  // Step 2: back-rotation onto the virtual camera plane, m_v = R^T m_cur (reference orientation).
  const Eigen::Matrix3d rT = rotation.transpose();
  std::vector<Eigen::Vector2d> virt, refV;
  std::vector<double> u, v;
  for (const int i : idx) {
    const auto& p = pairs.current[std::size_t(i)];
    const Eigen::Vector3d m = rT * Eigen::Vector3d(p.x() / camera.fx, p.y() / camera.fy, 1.0);
    if (!(m.z() > 1e-6)) return failed(out, "a feature maps behind the virtual camera");
    virt.emplace_back(camera.fx * m.x() / m.z(), camera.fy * m.y() / m.z());
    refV.push_back(pairs.reference[std::size_t(i)]);
    u.push_back(virt.back().x());
    v.push_back(virt.back().y());
  }
  // Step 3: f_x, f_y as weighted centroids, w_i = 1/n - a_i mean(a) / sum a^2 (eq. 5.14 on the
  // virtual points, eq. 5.25), normalised to sum 1 (errata eq. 5.16).
  const auto wx = centroidWeights(u, {}, CentroidWeights::Decoupled4Dof);
  const auto wy = centroidWeights(v, {}, CentroidWeights::Decoupled4Dof);
  double ex = 0, ey = 0;
  for (std::size_t i = 0; i < virt.size(); ++i) {
    ex += wx.w[i] * (virt[i].x() - refV[i].x());
    ey += wy.w[i] * (virt[i].y() - refV[i].y());
  }
  out.e[kX] = -ex / camera.fx;
  out.e[kY] = -ey / camera.fy;
  // Step 4: f_z as the mean pair distance (eq. 5.7) on the virtual plane.
  const auto fz = meanPairDistance(virt), fzRef = meanPairDistance(refV);
  if (!fz || !fzRef || !(*fz > 1e-9) || !(*fzRef > 1e-9))
    return failed(out, "depth moment undefined (coincident features)");
  out.e[kZ] = 1.0 - *fzRef / *fz;
  // Rotation error: theta u of rRc = R^T (the axis is the same in both frames).
  const Eigen::AngleAxisd aa(rT);
  const Eigen::Vector3d tu = aa.angle() * aa.axis();
  out.e[kAlpha] = tu.x();
  out.e[kBeta] = tu.y();
  out.e[kGamma] = tu.z();
  for (double x : out.e)
    if (!std::isfinite(x)) return failed(out, "non-finite virtual-plane error");
  return true;
}

VirtualPlaneController::VirtualPlaneController(const geometry::CameraIntrinsics& camera,
                                               VirtualPlaneSettings settings)
    : camera_(camera),
      settings_(settings),
      monitor_(std::vector<double>(settings.thresholds.begin(), settings.thresholds.end()),
               settings.consecutive) {}

void VirtualPlaneController::reset() {
  monitor_.reset();
  previous_.reset();
  last_ = {};
}

std::vector<std::string> VirtualPlaneController::errorNames() const {
  return {"e_x", "e_y", "e_z", "theta_u_x", "theta_u_y", "theta_u_z"};
}

ServoOutput VirtualPlaneController::compute(const vision::FeatureSet& current,
                                            const vision::FeatureSet& reference,
                                            const std::vector<vision::FeatureMatch>& matches) {
  ServoOutput out;
  last_ =
      virtualPlaneErrors(matchedPairs(current, reference, matches, camera_), camera_, settings_);
  out.matches = last_.matches;
  if (!last_.valid) {
    out.reason = last_.reason;
    monitor_.update({}, false);
    previous_.reset();
    return out;  // holding still
  }
  const DofArray& e = last_.e;
  out.featureErrors.assign(e.begin(), e.end());
  // Step 6: one PD law per DOF (eq. 5.23 structure); translations are errors along the
  // reference (= virtual) camera's axes, rotated into the current camera frame by R = cRr.
  DofArray c{};
  const auto& g = settings_.gains;
  for (int i = 0; i < 6; ++i) {
    const double de = previous_ ? (e[i] - (*previous_)[i]) / settings_.dt : 0.0;
    c[i] = -(g.kp[i] * e[i] + g.kd[i] * de);
  }
  previous_ = e;
  CameraTwist t;
  t.v = last_.rotation * Eigen::Vector3d(c[kX], c[kY], c[kZ]);
  t.w = Eigen::Vector3d(c[kAlpha], c[kBeta], c[kGamma]);
  out.twist = saturate(t, settings_.limits);
  out.state = monitor_.update(out.featureErrors) ? ServoState::Converged : ServoState::Servoing;
  if (last_.inliers < last_.matches)
    out.reason = std::to_string(last_.matches - last_.inliers) + " RANSAC outliers ignored";
  return out;
}

}  // namespace visnav::servo
