#include "visnav/vision/optical_flow.h"

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "visnav/vision/image_check.h"
#include "visnav/vision/vision_error.h"

namespace visnav::vision {

FlowField pyramidalLucasKanade(const cv::Mat& older, const cv::Mat& newer, double dt,
                               const OpticalFlowSettings& s, const cv::Mat& mask) {
  requireImage("optical flow (older frame)", older, s.expectedSize);
  requireImage("optical flow (newer frame)", newer, older.size());
  if (!(dt > 0) || !std::isfinite(dt)) throw VisionError("optical flow: dt must be positive");
  FlowField out;
  out.dt = dt;
  const cv::Mat a = toGrey(older), b = toGrey(newer);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(a, corners, s.maxCorners, s.qualityLevel, s.minDistance, mask,
                          s.blockSize);  // eq. 2.9: min eigenvalue of A above a threshold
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
