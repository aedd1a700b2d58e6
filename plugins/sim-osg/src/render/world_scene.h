#pragma once
// The OSG scene graph of a sim::World: floor, ceiling, walls, doors, posters, boxes, cylinders,
// docking stations, fixed-function lights, and the robot body for the operator's 3D view.
// Built in W coordinates (y up) under one transform holding osgFromWorld() (frames.h).
// Private to src/render; lives on the render thread.

#include <osg/Group>
#include <osg/LightSource>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <vector>

#include "node_masks.h"  // robot cameras cull with kCameraVisibleMask: no robot body
#include "visnav/geometry/robot_pose.h"
#include "visnav/sim/world.h"

namespace visnav::simosg {

/// Fixed-function GL has 8 lights; further World::lights are ignored (with a warning).
constexpr std::size_t kMaxLights = 8;

class WorldScene {
 public:
  /// Throws std::runtime_error naming a texture file that cannot be read.
  explicit WorldScene(const sim::World& world);

  /// The root to put under cameras (OSG frame, z up).
  osg::Node* root() const { return root_.get(); }
  /// Change light `index` of World::lights; throws std::out_of_range for a bad index.
  void setLight(std::size_t index, const sim::Light& light);
  void setRobotPose(const geometry::RobotPose& wMr);

 private:
  osg::ref_ptr<osg::MatrixTransform> root_;
  std::vector<osg::ref_ptr<osg::LightSource>> lights_;
  std::size_t worldLightCount_ = 0;
  osg::ref_ptr<osg::MatrixTransform> robotBody_;
};

}  // namespace visnav::simosg
