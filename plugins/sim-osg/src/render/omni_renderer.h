#pragma once
// Renders the parabolic catadioptric camera (eq. 2.8, geometry::ParabolicOmniModel) from four
// perspective side faces of a cube around the single viewpoint, resampled with a lookup table.
//
// Omni frame O (wMo): y up along the mirror axis, z = azimuth 0 (the robot's heading), x = the
// robot's left. Azimuth phi grows counter-clockwise seen from above, i.e. positive about +y:
// phi = 90 deg is +x (left). A ray of elevation e and azimuth phi has direction
// (sin phi cos e, sin e, cos phi cos e) in O.
// Image convention (a view from above, not mirrored): centre c = model.centre(), radius
// r = model.radiusForElevation(e), and
//     u = c - r sin(phi),   v = c - r cos(phi),
// so azimuth 0 points straight up in the image (v decreasing), 90 deg (left) to the left,
// azimuth increasing counter-clockwise in the image. Pixels with r < blindSpotRadius() or
// r > outerRadius() are black.
// Private to src/render; used on the render thread only.

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <opencv2/core/mat.hpp>

#include "fbo_camera.h"
#include "scene_viewer.h"
#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::simosg {

class OmniRenderer {
 public:
  OmniRenderer(SceneViewer& viewer, osg::Node* scene);
  /// BGR8 model.size x model.size image from viewpoint wMo.
  cv::Mat render(const Eigen::Isometry3d& wMo, const geometry::ParabolicOmniModel& model);

 private:
  /// Face sizes and the lookup table for `model` (only when it changed).
  void prepare(const geometry::ParabolicOmniModel& model);

  SceneViewer& viewer_;
  std::array<std::unique_ptr<FboCamera>, 4> faces_;
  geometry::CameraIntrinsics face_{};  // the same pinhole for each face
  geometry::ParabolicOmniModel model_{};
  bool prepared_ = false;
  cv::Mat mapXY_, mapInterpolation_;  // omni pixel -> pixel of the composite of the faces
  cv::Mat composite_;                 // the four bottom-up faces side by side
};

}  // namespace visnav::simosg
