#pragma once
// Reconstruction of perspective views from the parabolic omni image (sec. 3.3.2, fig. 3.5) by a
// precomputed remap. Default views (docs/perception.md):
//   frontal:          azimuth   0 deg, elevation 0, 75 deg horizontal opening, 200x90 px
//   left peripheral:  azimuth +75 deg (robot's left),  75 deg opening, 200x90 px
//   right peripheral: azimuth -75 deg (robot's right), 75 deg opening, 200x90 px
// so the three views tile 37.5 deg .. 112.5 deg either side without overlap.

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::vision {

struct PerspectiveViewSpec {
  std::string name = "frontal";
  double azimuthDeg = 0.0;    ///< viewing direction, from the heading towards the left
  double elevationDeg = 0.0;  ///< above the horizontal
  double horizontalOpeningDeg = 75.0;
  cv::Size size{200, 90};
};

PerspectiveViewSpec frontalViewSpec();
PerspectiveViewSpec leftPeripheralViewSpec();
PerspectiveViewSpec rightPeripheralViewSpec();

/// One virtual pinhole camera V at the omni viewpoint (OpenCV axes: x right, y down, z along
/// the viewing direction) and its remap from the omni image.
class OmniPerspectiveView {
 public:
  OmniPerspectiveView(const geometry::ParabolicOmniModel& model, PerspectiveViewSpec spec);

  const PerspectiveViewSpec& spec() const { return spec_; }
  /// Intrinsics of the virtual camera (square pixels, principal point at the view centre).
  const geometry::CameraIntrinsics& intrinsics() const { return k_; }
  /// Rotation oRv: columns are V's axes in the omni frame O.
  const Eigen::Matrix3d& oRv() const { return oRv_; }
  /// The view from an omni image (model.size square, CV_8UC1/3; ImageError otherwise).
  /// Pixels whose ray falls outside the mirror's visible ring are black.
  cv::Mat reconstruct(const cv::Mat& omni) const;

 private:
  PerspectiveViewSpec spec_;
  geometry::ParabolicOmniModel model_;
  geometry::CameraIntrinsics k_;
  Eigen::Matrix3d oRv_;
  cv::Mat mapA_, mapB_;  // fixed-point maps (cv::convertMaps) for a fast cv::remap
};

/// The frontal and two peripheral views of sec. 3.3.2 together.
class OmniPerspectiveViews {
 public:
  explicit OmniPerspectiveViews(const geometry::ParabolicOmniModel& model);
  OmniPerspectiveViews(const geometry::ParabolicOmniModel& model, PerspectiveViewSpec frontal,
                       PerspectiveViewSpec left, PerspectiveViewSpec right);
  const OmniPerspectiveView& frontal() const { return frontal_; }
  const OmniPerspectiveView& left() const { return left_; }
  const OmniPerspectiveView& right() const { return right_; }

  struct Images {
    cv::Mat frontal, left, right;
  };
  Images reconstruct(const cv::Mat& omni) const;

 private:
  OmniPerspectiveView frontal_, left_, right_;
};

}  // namespace visnav::vision
