#pragma once
// The simulated world: an office floor described in a JSON world file (docs/world-format.md).
// Floor coordinates are [x, z] in metres in the world frame W (y up, see docs/frames.md).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/geometry/robot_pose.h"

namespace visnav::sim {

/// Surface appearance: a texture file (relative to the world's texture directory) or a plain
/// colour. textureTile_m > 0 repeats the texture every that many metres; 0 stretches it once.
struct Material {
  std::string texture;
  Eigen::Vector3f colour{0.8f, 0.8f, 0.8f};
  double textureTile_m = 0.0;
};

struct Wall {
  Eigen::Vector2d a{0, 0}, b{1, 0};
  double height = 2.6;
  double thickness = 0.1;
  Material material;
};

/// A door leaf in a wall gap from a to b. A closed door is solid; an open door is drawn swung
/// open by 90 degrees about its hinge at a and does not block the gap.
struct Door {
  std::string name;
  Eigen::Vector2d a{0, 0}, b{0.9, 0};
  double height = 2.0;
  bool open = false;
  Material material;  ///< the leaf
  Material frame;     ///< the frame posts and lintel
};

/// A flat picture on a wall, from a to b along the wall, bottom..top above the floor, drawn on
/// the side the normal (rotated a->b by +90 deg about y) points to.
struct Poster {
  Eigen::Vector2d a{0, 0}, b{1, 0};
  double bottom = 1.0, top = 1.7;
  Material material;
};

/// An upright box (furniture, cabinets, the docking station body).
struct Box {
  std::string name;
  Eigen::Vector2d centre{0, 0};
  Eigen::Vector2d size{1, 1};  ///< extent along the box's own x and z
  double yaw = 0.0;            ///< rad about +y
  double bottom = 0.0, height = 0.8;
  Material material;
  /// The texture is a 3 x 2 atlas, one cell a face (top row +x, -x, +z; bottom row -z, top,
  /// bottom), each stretched once over its face: a product box with six different faces.
  bool faceAtlas = false;
};

struct Cylinder {
  std::string name;
  Eigen::Vector2d centre{0, 0};
  double radius = 0.2;
  double height = 2.6;
  Material material;
};

/// A sphere floating at `centre` (the globe of sec. 6.4.1). A texture is mapped
/// equirectangularly: its left edge at longitude -180°, its top at latitude +90°. The sphere's
/// north pole points along +y and longitude 0 along +x; longitude 90° E along -z (the globe
/// frame of docs/frames.md turned so that its z is the world's y).
struct Sphere {
  std::string name;
  Eigen::Vector3d centre{0, 1.3, 0};
  double radius = 0.3;
  Material material;
};

/// The inside of an upright cylinder's arc (the panorama wall of sec. 6.4.2), seen from its axis.
/// Azimuths as the sphere's longitudes: 0 along +x, 90 deg along -z. A texture is stretched once
/// over the arc, unmirrored from inside: its left edge at `toDeg`, its right edge at `fromDeg`,
/// its top at `top`.
struct Panorama {
  std::string name;
  Eigen::Vector2d centre{0, 0};  ///< the axis, [x, z]
  double radius = 0.5;
  double bottom = 0.0, top = 1.0;  ///< heights of the arc's edges (m)
  double fromDeg = -90.0, toDeg = 90.0;
  Material material;
};

/// Docking station: a box whose front face carries a template of four round markers.
struct DockingStation {
  Eigen::Vector2d centre{0, 0};
  double yaw = 0.0;  ///< the front face looks along the station's +z
  Eigen::Vector2d size{0.6, 0.3};
  double height = 0.6;
  std::vector<Eigen::Vector2d> markers;  ///< [x, y] on the front face, metres from its centre
  double markerRadius = 0.03;
  Material material;
};

struct Light {
  std::string name;
  Eigen::Vector3d position{0, 2.5, 0};  ///< world frame
  Eigen::Vector3f colour{1, 1, 1};
  float intensity = 1.0f;
};

struct OdometryNoise {
  double translationStdPerMetre = 0.0;  ///< sigma of distance error per metre travelled
  double rotationStdPerRadian = 0.0;    ///< sigma of heading error per radian turned
  double rotationStdPerMetre = 0.0;     ///< sigma of heading drift per metre travelled
};

struct RobotConfig {
  geometry::RobotPose start;
  double radius = 0.25;        ///< collision circle, m
  double wheelBase = 0.33;     ///< m
  double maxWheelSpeed = 0.6;  ///< m/s
  double maxWheelAccel = 1.0;  ///< m/s^2
  OdometryNoise odometryNoise;
  // Pan-tilt head: pan axis at (0, panTiltHeight, panTiltForward) in the robot frame.
  double panTiltHeight = 1.1, panTiltForward = 0.1;
  double minPan = -2.9, maxPan = 2.9, minTilt = -0.5, maxTilt = 1.3;
  double maxPanRate = 1.5, maxTiltRate = 1.0;
  geometry::CameraIntrinsics perspective;
  // Omni camera on the mast: single viewpoint at (0, omniHeight, 0) in the robot frame.
  double omniHeight = 1.4;
  geometry::ParabolicOmniModel omni;
};

struct World {
  std::string name;
  std::filesystem::path file;        ///< where it was loaded from (for messages)
  std::filesystem::path textureDir;  ///< absolute
  Material floor, ceiling;
  double ceilingHeight = 2.6;
  Eigen::Vector3f ambient{0.25f, 0.25f, 0.25f};
  std::vector<Wall> walls;
  std::vector<Door> doors;
  std::vector<Poster> posters;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<Sphere> spheres;
  std::vector<Panorama> panoramas;
  std::vector<DockingStation> docks;
  std::vector<Light> lights;
  RobotConfig robot;
};

}  // namespace visnav::sim
