#pragma once
// Renders the perspective camera: a pinhole image exactly following K (pinhole_projection.h),
// with K's lens distortion applied by a cached remap (distortion_warp.h).
// Private to src/render; used on the render thread only.

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "distortion_warp.h"
#include "fbo_camera.h"
#include "scene_viewer.h"
#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::simosg {

class PerspectiveRenderer {
 public:
  PerspectiveRenderer(SceneViewer& viewer, osg::Node* scene);
  /// BGR8, k.width x k.height, top row first, seen from wMc (OpenCV camera frame in W).
  cv::Mat render(const Eigen::Isometry3d& wMc, const geometry::CameraIntrinsics& k);

 private:
  SceneViewer& viewer_;
  FboCamera camera_;
  DistortionWarp distortion_;
};

}  // namespace visnav::simosg
