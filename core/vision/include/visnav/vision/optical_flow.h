#pragma once
// Sparse optical flow (sec. 2.3, 3.3.2): pyramidal Lucas-Kanade on strong corners
// (goodFeaturesToTrack, eq. 2.9), a flow baseline of k frames, and the rotation purge with the
// known ego-rotation (appendix A, eq. A.3-A.4).

#include <Eigen/Core>
#include <deque>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::vision {

/// One flow vector: a corner at `from` in the older frame tracked to `to` in the newer one.
struct FlowVector {
  cv::Point2f from;
  cv::Point2f to;
  cv::Point2f displacement() const { return to - from; }
};

struct FlowField {
  std::vector<FlowVector> vectors;
  double dt = 0.0;         ///< seconds between the two frames (> 0 when vectors exist)
  int baselineFrames = 1;  ///< k: frames between them
  bool rotationPurged = false;
  /// Rotation of the camera between the frames, newRold = (wRc_new)^T wRc_old: a static
  /// direction d seen in the old frame is newRold * d in the new one.
  Eigen::Matrix3d newRold = Eigen::Matrix3d::Identity();
};

struct OpticalFlowSettings {
  int maxCorners = 300;         ///< goodFeaturesToTrack
  double qualityLevel = 0.001;  // low: weakly textured cells still get corners
  double minDistance = 5.0;     ///< px between corners
  int blockSize = 5;
  /// Per-cell corner quota (0 = off): the image is split into cornerCols x cornerRows cells
  /// (match the ttc grid) and each cell gets up to cornersPerCell corners, so a textured far
  /// region is not starved by a strong near one. The quality threshold stays global
  /// (qualityLevel x the strongest corner of the whole image): a textureless cell gets none.
  int cornerCols = 0, cornerRows = 0, cornersPerCell = 0;
  /// With a mask: the quality threshold is taken over the whole image, not only the mask (an
  /// untextured masked region then gets no corners from its noise).
  bool qualityOverWholeImage = false;
  int windowSize = 21;  ///< LK window, px
  int pyramidLevels = 3;
  /// Track back from the new frame and drop vectors that do not return within this many
  /// pixels (forward-backward check); <= 0 disables it.
  double maxForwardBackwardPx = 0.5;
  int baselineFrames = 1;   ///< k of the flow baseline
  cv::Size expectedSize{};  ///< when set, frames of another size are refused
};

/// Flow between two frames (CV_8UC1/3, same size; ImageError otherwise). `mask` (optional)
/// limits where corners are detected in `older`.
FlowField pyramidalLucasKanade(const cv::Mat& older, const cv::Mat& newer, double dt,
                               const OpticalFlowSettings& settings, const cv::Mat& mask = {});

/// Removes the rotational part of the flow with the known camera rotation (eq. A.3-A.4): each
/// `from` is replaced by where the same direction appears after the rotation newRold, so that
/// only the translational flow of eq. A.4 remains. To first order this subtracts eq. A.3's
/// (1 + u^2) omega and u v omega terms (for a level camera turning by omega dt about up,
/// newRold = R_y(omega dt) in OpenCV camera axes). `k` are the intrinsics of the image the
/// flow was measured in (distortion ignored: use undistorted or virtual views).
void purgeRotation(FlowField& flow, const geometry::CameraIntrinsics& k,
                   const Eigen::Matrix3d& newRold);

/// newRold of a level camera after the robot turned by dTheta (rad, positive = left, about up).
Eigen::Matrix3d levelCameraYawRotation(double dThetaRad);

/// Flow with a baseline of k frames: push frames as they arrive; once k frames lie between the
/// oldest kept and the new one, returns the flow between them (rotation purged when the frames
/// carry their orientation wRc and purge is on).
class FlowBaseline {
 public:
  explicit FlowBaseline(OpticalFlowSettings settings = {}, bool purge = true);
  /// `timeSeconds` must increase. `wRc`: camera orientation in any fixed frame (odometry).
  /// `k` is needed only for the purge. Returns an empty field (dt 0) until k frames are in.
  FlowField push(const cv::Mat& image, double timeSeconds,
                 const Eigen::Matrix3d& wRc = Eigen::Matrix3d::Identity(),
                 const geometry::CameraIntrinsics& k = {});
  void reset() { frames_.clear(); }
  const OpticalFlowSettings& settings() const { return settings_; }

 private:
  struct Frame {
    cv::Mat grey;
    double time;
    Eigen::Matrix3d wRc;
  };
  OpticalFlowSettings settings_;
  bool purge_;
  std::deque<Frame> frames_;
};

}  // namespace visnav::vision
