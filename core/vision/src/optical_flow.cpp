#include "visnav/vision/optical_flow.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "visnav/vision/image_check.h"
#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {

std::vector<cv::Point2f> detectCorners(const cv::Mat& grey, const OpticalFlowSettings& s,
                                       const cv::Mat& mask) {
  std::vector<cv::Point2f> corners;
  const bool cells = s.cornerCols > 0 && s.cornerRows > 0 && s.cornersPerCell > 0;
  if (!cells && (mask.empty() || !s.qualityOverWholeImage)) {
    cv::goodFeaturesToTrack(grey, corners, s.maxCorners, s.qualityLevel, s.minDistance, mask,
                            s.blockSize);  // eq. 2.9: min eigenvalue of A above a threshold
    return corners;
  }
  // The threshold of eq. 2.9 (qualityLevel x strongest corner) over the mask, or over the whole
  // image when asked.
  cv::Mat eig;
  cv::cornerMinEigenVal(grey, eig, s.blockSize);
  double maxEig = 0.0;
  cv::minMaxLoc(eig, nullptr, &maxEig, nullptr, nullptr,
                s.qualityOverWholeImage ? cv::Mat() : mask);
  if (!(maxEig > 0.0)) return corners;
  const double threshold = s.qualityLevel * maxEig;
  const auto strong = [&](const cv::Point2f& q) {
    return eig.at<float>(cvRound(q.y), cvRound(q.x)) >= threshold;
  };
  if (!cells) {
    std::vector<cv::Point2f> all;
    cv::goodFeaturesToTrack(grey, all, s.maxCorners, 1e-6, s.minDistance, mask, s.blockSize);
    std::copy_if(all.begin(), all.end(), std::back_inserter(corners), strong);
    return corners;
  }
  // Per-cell quotas.
  for (int r = 0; r < s.cornerRows; ++r) {
    for (int c = 0; c < s.cornerCols; ++c) {
      const cv::Rect cell(c * grey.cols / s.cornerCols, r * grey.rows / s.cornerRows,
                          (c + 1) * grey.cols / s.cornerCols - c * grey.cols / s.cornerCols,
                          (r + 1) * grey.rows / s.cornerRows - r * grey.rows / s.cornerRows);
      if (cell.width < 1 || cell.height < 1) continue;
      std::vector<cv::Point2f> local;
      const cv::Mat cellMask = mask.empty() ? cv::Mat() : cv::Mat(mask(cell));
      cv::goodFeaturesToTrack(grey(cell), local, s.cornersPerCell, 1e-6, s.minDistance, cellMask,
                              s.blockSize);
      for (const auto& p : local) {
        const cv::Point2f q(p.x + float(cell.x), p.y + float(cell.y));
        if (strong(q)) corners.push_back(q);
      }
    }
  }
  return corners;
}

}  // namespace

FlowField pyramidalLucasKanade(const cv::Mat& older, const cv::Mat& newer, double dt,
                               const OpticalFlowSettings& s, const cv::Mat& mask) {
  requireImage("optical flow (older frame)", older, s.expectedSize);
  requireImage("optical flow (newer frame)", newer, older.size());
  if (!(dt > 0) || !std::isfinite(dt)) throw VisionError("optical flow: dt must be positive");
  FlowField out;
  out.dt = dt;
  const cv::Mat a = toGrey(older), b = toGrey(newer);
  const std::vector<cv::Point2f> corners = detectCorners(a, s, mask);
  if (corners.empty()) return out;
  std::vector<cv::Point2f> tracked, back;
  std::vector<uchar> status, backStatus;
  std::vector<float> err;
  const cv::Size win(s.windowSize, s.windowSize);
  const cv::TermCriteria crit(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
  cv::calcOpticalFlowPyrLK(a, b, corners, tracked, status, err, win, s.pyramidLevels, crit);
  const bool fb = s.maxForwardBackwardPx > 0;
  if (fb) {
    back = corners;  // initial guess
    cv::calcOpticalFlowPyrLK(b, a, tracked, back, backStatus, err, win, s.pyramidLevels, crit,
                             cv::OPTFLOW_USE_INITIAL_FLOW);
  }
  const cv::Rect inside(0, 0, a.cols, a.rows);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (!status[i] || !inside.contains(tracked[i])) continue;
    if (fb && (!backStatus[i] || cv::norm(back[i] - corners[i]) > s.maxForwardBackwardPx)) continue;
    out.vectors.push_back({corners[i], tracked[i]});
  }
  return out;
}

void purgeRotation(FlowField& flow, const geometry::CameraIntrinsics& k,
                   const Eigen::Matrix3d& newRold) {
  for (auto& f : flow.vectors) {
    // eq. A.3: the rotational flow depends on the direction only; moving `from` along it
    // leaves the translational flow of eq. A.4.
    const Eigen::Vector3d d =
        newRold * Eigen::Vector3d((f.from.x - k.cx) / k.fx, (f.from.y - k.cy) / k.fy, 1.0);
    if (!(d.z() > 1e-6)) continue;
    f.from = cv::Point2f(float(k.fx * d.x() / d.z() + k.cx), float(k.fy * d.y() / d.z() + k.cy));
  }
  flow.newRold = newRold;
  flow.rotationPurged = true;
}

Eigen::Matrix3d levelCameraYawRotation(double dThetaRad) {
  // The camera turns about its -y axis (up); directions turn the other way: R_y(+dTheta).
  return Eigen::AngleAxisd(dThetaRad, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

FlowBaseline::FlowBaseline(OpticalFlowSettings settings, bool purge)
    : settings_(settings), purge_(purge) {
  if (settings_.baselineFrames < 1) throw VisionError("FlowBaseline: baselineFrames must be >= 1");
}

FlowField FlowBaseline::push(const cv::Mat& image, double timeSeconds, const Eigen::Matrix3d& wRc,
                             const geometry::CameraIntrinsics& k) {
  requireImage("FlowBaseline::push", image,
               frames_.empty() ? settings_.expectedSize : frames_.front().grey.size());
  if (!frames_.empty() && !(timeSeconds > frames_.back().time))
    throw VisionError("FlowBaseline::push: time must increase");
  frames_.push_back({toGrey(image).clone(), timeSeconds, wRc});
  while (int(frames_.size()) > settings_.baselineFrames + 1) frames_.pop_front();
  if (int(frames_.size()) < settings_.baselineFrames + 1) return {};
  const Frame& old = frames_.front();
  FlowField f =
      pyramidalLucasKanade(old.grey, frames_.back().grey, timeSeconds - old.time, settings_);
  f.baselineFrames = settings_.baselineFrames;
  if (purge_) purgeRotation(f, k, wRc.transpose() * old.wRc);
  return f;
}

}  // namespace visnav::vision
