#include "perspective_renderer.h"

#include <opencv2/core.hpp>

#include "frames.h"
#include "pinhole_projection.h"
#include "world_scene.h"

namespace visnav::simosg {

PerspectiveRenderer::PerspectiveRenderer(SceneViewer& viewer, osg::Node* scene)
    : viewer_(viewer), camera_(scene, kCameraVisibleMask) {
  viewer_.add(camera_);
}

cv::Mat PerspectiveRenderer::render(const Eigen::Isometry3d& wMc,
                                    const geometry::CameraIntrinsics& k) {
  const geometry::CameraIntrinsics& pinhole = k.hasDistortion() ? distortion_.prepare(k) : k;
  camera_.setSize(pinhole.width, pinhole.height);
  camera_.setView(viewMatrix(wMc), pinholeProjection(pinhole));
  viewer_.render({&camera_});
  cv::Mat image;
  if (k.hasDistortion())
    distortion_.apply(camera_.bottomUpImage(), image);
  else
    cv::flip(camera_.bottomUpImage(), image, 0);  // GL's rows are bottom-up
  return image;
}

}  // namespace visnav::simosg
