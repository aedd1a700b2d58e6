#pragma once
// Frame conversions between the world frame W (docs/frames.md), OpenCV camera frames and
// OpenSceneGraph. Private to src/render.
//
//  W      : floor plane x-z, y up, right-handed; floor points in world files are [x, z].
//  OSG    : z up. osg(X, Y, Z) = (x_w, -z_w, y_w), i.e. a rotation of +90 deg about x
//           (osgFromWorld()). The scene graph is built in W coordinates under one transform
//           holding osgFromWorld(), so every other piece of code stays in W.
//  camera : OpenCV convention, x right, y down, z forward (wMc = camera pose in W).
//  GL eye : x right, y up, z backward = diag(1, -1, -1) * OpenCV camera coordinates.

#include <osg/Matrixd>
#include <osg/Vec2>
#include <osg/Vec3>

#include <Eigen/Geometry>

namespace visnav::simosg {

/// The rotation taking W coordinates to OSG coordinates: +90 deg about x, (x, y, z) -> (x, -z, y).
inline Eigen::Isometry3d osgFromWorld() {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() << 1, 0, 0,  //
      0, 0, -1,           //
      0, 1, 0;
  return m;
}

/// Eigen isometry (column vectors) -> osg::Matrixd (row vectors); the same 16 numbers.
inline osg::Matrixd toOsgMatrix(const Eigen::Isometry3d& m) {
  const Eigen::Matrix4d dense = m.matrix();
  return osg::Matrixd(dense.data());
}

/// A point of W as an OSG vector in W coordinates (for geometry built under the W transform).
inline osg::Vec3 vec(const Eigen::Vector3d& p) {
  return osg::Vec3(float(p.x()), float(p.y()), float(p.z()));
}

/// A floor point [x, z] at height y, in W.
inline osg::Vec3 floorPoint(const Eigen::Vector2d& xz, double y) {
  return osg::Vec3(float(xz.x()), float(y), float(xz.y()));
}

/// The GL view matrix of a camera at wMc (OpenCV camera frame) for a scene in OSG coordinates:
/// eye = diag(1,-1,-1) * cMw * osgFromWorld()^-1.
inline osg::Matrixd viewMatrix(const Eigen::Isometry3d& wMc) {
  Eigen::Isometry3d glFromCamera = Eigen::Isometry3d::Identity();
  glFromCamera.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return toOsgMatrix(glFromCamera * wMc.inverse() * osgFromWorld().inverse());
}

}  // namespace visnav::simosg
