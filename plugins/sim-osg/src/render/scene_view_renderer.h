#pragma once
// The operator's 3D view: the world seen from a free viewpoint, with the robot body, the
// pan-tilt camera's viewing frustum and the omni camera's field (frustum_geometry.h) drawn as
// bright unlit lines (solid where visible, faint and dashed where hidden behind something):
// the frustum to SceneViewOptions::frustumDepth, the omni field on a sphere of half that
// radius around the omni viewpoint. Its scene is
// a group of its own holding the world's root and the overlay, so the robot cameras, which
// draw the world's root only, can never see the overlay; the robot body is kept from them by
// its node mask (node_masks.h). Looking from above the ceiling, the ceiling is culled so the
// floor plan shows. A head light (the first GL light the world leaves free) brightens
// surfaces facing the viewpoint; the robot cameras do not get it.
// Private to src/render; used on the render thread only.

#include <osg/Geometry>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "fbo_camera.h"
#include "scene_viewer.h"
#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/sim/render_backend.h"
#include "visnav/sim/world.h"

namespace visnav::simosg {

/// Near and far planes of the 3D view (the far plane holds a whole building).
constexpr double kSceneViewNear_m = 0.1;
constexpr double kSceneViewFar_m = 200.0;

class SceneViewRenderer {
 public:
  /// `worldRoot` is WorldScene::root(); `world` gives the ceiling height, the robot's omni
  /// height and model, and the number of lights.
  SceneViewRenderer(SceneViewer& viewer, osg::Node* worldRoot, const sim::World& world);

  void setPanTiltCamera(const Eigen::Isometry3d& wMc, const geometry::CameraIntrinsics& k);
  void setRobotPose(const geometry::RobotPose& wMr);
  /// BGR8, view.width x view.height, top row first, seen from wMv (OpenCV camera frame in W);
  /// view's distortion is ignored.
  cv::Mat render(const Eigen::Isometry3d& wMv, const geometry::CameraIntrinsics& view,
                 const sim::SceneViewOptions& options);

 private:
  /// Recompute the line vertices that depend on poses or the frustum depth.
  void updateLines(double depth);

  SceneViewer& viewer_;
  double ceilingHeight_;
  double omniHeight_;
  geometry::ParabolicOmniModel omniModel_;
  geometry::RobotPose robot_;
  osg::ref_ptr<osg::Group> scene_;              // world root + overlay (+ head light)
  osg::ref_ptr<osg::MatrixTransform> overlay_;  // W -> OSG, kFrustaMask
  osg::ref_ptr<osg::Geometry> panTilt_, omni_;  // GL_LINES, vertices in W
  FboCamera camera_;

  std::optional<Eigen::Isometry3d> wMc_;  // none until the camera device reports one
  geometry::CameraIntrinsics k_{};
  bool linesDirty_ = true;
  double linesDepth_ = -1.0;
};

}  // namespace visnav::simosg
