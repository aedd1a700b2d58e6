#pragma once
// Node masks of the render service's scene graph. A node is drawn by a camera when
// (node mask & camera cull mask) != 0; world objects keep OSG's default mask (all bits).
//  - robot cameras cull with kCameraVisibleMask: the world, ceiling included;
//  - the operator's 3D view culls with kSceneViewWorldMask plus kCeilingMask (viewpoint below
//    the ceiling), kRobotBodyMask (showRobot) and kFrustaMask (showFrusta).
// Private to src/render.

#include <osg/Node>

namespace visnav::simosg {

constexpr osg::Node::NodeMask kCameraVisibleMask = 0x1;
/// The robot body: operator's 3D view only.
constexpr osg::Node::NodeMask kOperatorOnlyMask = 0x2;
constexpr osg::Node::NodeMask kRobotBodyMask = kOperatorOnlyMask;
/// The pan-tilt frustum and the omni ring: operator's 3D view only.
constexpr osg::Node::NodeMask kFrustaMask = 0x4;
/// The ceiling also carries this bit (and kCameraVisibleMask, not kSceneViewWorldMask), so the
/// 3D view can drop it when looking from above.
constexpr osg::Node::NodeMask kCeilingMask = 0x8;
/// Set on every world object except the ceiling (they have all bits).
constexpr osg::Node::NodeMask kSceneViewWorldMask = 0x10;
constexpr osg::Node::NodeMask kCeilingNodeMask = kCameraVisibleMask | kCeilingMask;

}  // namespace visnav::simosg
