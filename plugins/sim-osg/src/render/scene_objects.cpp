#include "scene_objects.h"

#include <osg/Geode>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "mesh_builder.h"
#include "node_masks.h"

namespace visnav::simosg {

namespace {

constexpr double kPosterGap_m = 0.005;  // posters float this far in front of the wall
constexpr double kMarkerGap_m = 0.002;  // docking markers in front of the station's face
constexpr double kDoorLeaf_m = 0.04;    // door leaf thickness
constexpr double kFramePost_m = 0.06;   // door frame post width and lintel height
constexpr double kFrameDepth_m = 0.14;  // door frame depth across the wall
// The posts reach this far into the doorway and an open leaf stands this far off its post, so
// no face of a post is coplanar with the wall's end or the leaf (z-fighting from afar).
constexpr double kFrameInset_m = 0.002;
const Eigen::Vector3d kUp(0, 1, 0);

Eigen::Vector3d floor3(const Eigen::Vector2d& xz, double y = 0.0) {
  return {xz.x(), y, xz.y()};
}

/// Unit direction a->b and its normal R_y(+90 deg) d, both in W.
struct Segment {
  Eigen::Vector3d d, n;
  double length;
  Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d v = b - a;
    length = v.norm();
    const Eigen::Vector2d u = length > 0 ? Eigen::Vector2d(v / length) : Eigen::Vector2d(1, 0);
    d = {u.x(), 0, u.y()};
    n = {u.y(), 0, -u.x()};  // R_y(90 deg): (x, z) -> (z, -x)
  }
  /// Box axes with x along d, y up (z = x cross y = -n).
  Eigen::Matrix3d axes() const {
    Eigen::Matrix3d m;
    m << d, kUp, d.cross(kUp);
    return m;
  }
};

Eigen::Matrix3d yawAxes(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

osg::Node* addMesh(osg::Group& parent, MeshBuilder& mesh, osg::ref_ptr<osg::StateSet> state) {
  if (mesh.empty()) return nullptr;
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(mesh.build().get());
  geode->setStateSet(state.get());
  parent.addChild(geode.get());
  return geode.get();
}

void addFloorAndCeiling(const sim::World& world, MaterialLibrary& materials, osg::Group& parent) {
  Eigen::AlignedBox2d extent;
  for (const auto& w : world.walls) extent.extend(w.a).extend(w.b);
  for (const auto& d : world.doors) extent.extend(d.a).extend(d.b);
  for (const auto& b : world.boxes) extent.extend(b.centre);
  for (const auto& c : world.cylinders) extent.extend(c.centre);
  for (const auto& s : world.spheres) extent.extend(Eigen::Vector2d(s.centre.x(), s.centre.z()));
  for (const auto& p : world.panoramas)
    extent.extend(p.centre - Eigen::Vector2d::Constant(p.radius))
        .extend(p.centre + Eigen::Vector2d::Constant(p.radius));
  for (const auto& s : world.docks) extent.extend(s.centre);
  if (extent.isEmpty())
    extent = Eigen::AlignedBox2d(Eigen::Vector2d(-10, -10), Eigen::Vector2d(10, 10));
  extent.min().array() -= 1.0;
  extent.max().array() += 1.0;
  const Eigen::Vector2d centre = extent.center(), half = 0.5 * extent.sizes();
  const Eigen::Vector3d x(1, 0, 0), z(0, 0, 1);
  MeshBuilder floor, ceiling;
  floor.addRectangle(floor3(centre), x, -z, half.x(), half.y(), world.floor.textureTile_m);
  ceiling.addRectangle(floor3(centre, world.ceilingHeight), x, z, half.x(), half.y(),
                       world.ceiling.textureTile_m);
  addMesh(parent, floor, materials.stateSet(world.floor));
  // The operator's 3D view drops the ceiling when looking from above (node_masks.h).
  if (osg::Node* node = addMesh(parent, ceiling, materials.stateSet(world.ceiling)))
    node->setNodeMask(kCeilingNodeMask);
}

void addWall(const sim::Wall& wall, MaterialLibrary& materials, osg::Group& parent) {
  const Segment s(wall.a, wall.b);
  MeshBuilder mesh;
  mesh.addBox(floor3(0.5 * (wall.a + wall.b), 0.5 * wall.height), s.axes(),
              {0.5 * s.length, 0.5 * wall.height, 0.5 * wall.thickness},
              wall.material.textureTile_m);
  addMesh(parent, mesh, materials.stateSet(wall.material));
}

/// A wall that continues the door's line at a or b (the door sits in its gap), if any.
const sim::Wall* wallAroundDoor(const sim::Door& door, const Segment& s,
                                const std::vector<sim::Wall>& walls) {
  constexpr double kTouch_m = 0.02;
  for (const auto& wall : walls) {
    const Segment w(wall.a, wall.b);
    if (std::abs(w.d.cross(s.d).y()) > 0.02) continue;
    for (const auto& end : {wall.a, wall.b})
      if ((end - door.a).norm() < kTouch_m || (end - door.b).norm() < kTouch_m) return &wall;
  }
  return nullptr;
}

/// Close the gap above the lintel with the neighbouring wall (same material and thickness).
void addWallAboveDoor(const sim::Door& door, const Segment& s, const std::vector<sim::Wall>& walls,
                      MaterialLibrary& materials, osg::Group& parent) {
  const sim::Wall* wall = wallAroundDoor(door, s, walls);
  const double bottom = door.height + kFramePost_m;
  if (!wall || wall->height <= bottom) return;
  MeshBuilder mesh;
  mesh.addBox(floor3(0.5 * (door.a + door.b), 0.5 * (bottom + wall->height)), s.axes(),
              {0.5 * s.length, 0.5 * (wall->height - bottom), 0.5 * wall->thickness},
              wall->material.textureTile_m);
  addMesh(parent, mesh, materials.stateSet(wall->material));
}

void addDoor(const sim::Door& door, const std::vector<sim::Wall>& walls, MaterialLibrary& materials,
             osg::Group& parent) {
  const Segment s(door.a, door.b);
  MeshBuilder leaf;
  const Eigen::Vector3d half(0.5 * s.length, 0.5 * door.height, 0.5 * kDoorLeaf_m);
  if (door.open) {
    // Swung 90 deg about the hinge at a into the normal side: the leaf runs from a along n.
    const Segment swung(door.a, door.a + Eigen::Vector2d(s.n.x(), s.n.z()));
    const Eigen::Vector3d hinge =
        floor3(door.a, 0.5 * door.height) + (0.5 * kDoorLeaf_m + 2 * kFrameInset_m) * s.d;
    leaf.addBox(hinge + 0.5 * s.length * s.n, swung.axes(), half, door.material.textureTile_m);
  } else {
    leaf.addBox(floor3(0.5 * (door.a + door.b), 0.5 * door.height), s.axes(), half,
                door.material.textureTile_m);
  }
  addMesh(parent, leaf, materials.stateSet(door.material));

  MeshBuilder frame;
  const double postHeight = door.height + kFramePost_m;
  const Eigen::Vector3d postHalf(0.5 * kFramePost_m, 0.5 * postHeight, 0.5 * kFrameDepth_m);
  const double postOffset = 0.5 * kFramePost_m - kFrameInset_m;  // post centre outside a, b
  frame.addBox(floor3(door.a, 0.5 * postHeight) - postOffset * s.d, s.axes(), postHalf,
               door.frame.textureTile_m);
  frame.addBox(floor3(door.b, 0.5 * postHeight) + postOffset * s.d, s.axes(), postHalf,
               door.frame.textureTile_m);
  frame.addBox(floor3(0.5 * (door.a + door.b), door.height + 0.5 * kFramePost_m), s.axes(),
               {0.5 * s.length + kFramePost_m, 0.5 * kFramePost_m, 0.5 * kFrameDepth_m},
               door.frame.textureTile_m);
  addMesh(parent, frame, materials.stateSet(door.frame));
  addWallAboveDoor(door, s, walls, materials, parent);
}

/// How far along the poster's normal its wall surface lies from the line a->b (0 without a
/// supporting wall): the wall must be parallel and contain both ends within its thickness.
double wallSurfaceOffset(const sim::Poster& poster, const Segment& s,
                         const std::vector<sim::Wall>& walls) {
  double best = 0.0, bestDistance = std::numeric_limits<double>::infinity();
  for (const auto& wall : walls) {
    const Segment w(wall.a, wall.b);
    if (std::abs(w.d.cross(s.d).y()) > 0.05 || w.length <= 0) continue;
    const double oa = s.n.dot(floor3(poster.a) - floor3(wall.a));
    const double ob = s.n.dot(floor3(poster.b) - floor3(wall.a));
    const double slack = 0.5 * wall.thickness + 0.02;
    if (std::abs(oa) > slack || std::abs(ob) > slack) continue;
    const double along = w.d.dot(floor3(0.5 * (poster.a + poster.b)) - floor3(wall.a));
    if (along < -0.01 || along > w.length + 0.01) continue;
    if (std::abs(oa) < bestDistance) {
      bestDistance = std::abs(oa);
      best = 0.5 * wall.thickness - oa;  // from the poster line to the surface on the n side
    }
  }
  return std::max(best, 0.0);
}

void addPoster(const sim::Poster& poster, const std::vector<sim::Wall>& walls,
               MaterialLibrary& materials, osg::Group& parent) {
  const Segment s(poster.a, poster.b);
  const double offset = wallSurfaceOffset(poster, s, walls) + kPosterGap_m;
  const Eigen::Vector3d centre =
      floor3(0.5 * (poster.a + poster.b), 0.5 * (poster.bottom + poster.top)) + offset * s.n;
  MeshBuilder mesh;
  // s axis = up x n = -d: the picture's left edge is at b, seen from the normal side.
  mesh.addRectangle(centre, kUp.cross(s.n), kUp, 0.5 * s.length, 0.5 * (poster.top - poster.bottom),
                    poster.material.textureTile_m);
  addMesh(parent, mesh, materials.stateSet(poster.material));
}

void addBox(const sim::Box& box, MaterialLibrary& materials, osg::Group& parent) {
  MeshBuilder mesh;
  mesh.addBox(floor3(box.centre, box.bottom + 0.5 * box.height), yawAxes(box.yaw),
              {0.5 * box.size.x(), 0.5 * box.height, 0.5 * box.size.y()},
              box.material.textureTile_m, box.faceAtlas);
  addMesh(parent, mesh, materials.stateSet(box.material));
}

void addSphere(const sim::Sphere& sphere, MaterialLibrary& materials, osg::Group& parent) {
  MeshBuilder mesh;
  mesh.addSphere(sphere.centre, sphere.radius);
  addMesh(parent, mesh, materials.stateSet(sphere.material));
}

void addPanorama(const sim::Panorama& p, MaterialLibrary& materials, osg::Group& parent) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  MeshBuilder mesh;
  mesh.addPanorama(floor3(p.centre), p.radius, p.bottom, p.top, p.fromDeg * kDeg, p.toDeg * kDeg);
  addMesh(parent, mesh, materials.stateSet(p.material));
}

void addCylinder(const sim::Cylinder& c, MaterialLibrary& materials, osg::Group& parent) {
  MeshBuilder mesh;
  mesh.addCylinder(floor3(c.centre), c.radius, c.height, c.material.textureTile_m);
  addMesh(parent, mesh, materials.stateSet(c.material));
}

void addDock(const sim::DockingStation& dock, MaterialLibrary& materials, osg::Group& parent) {
  const Eigen::Matrix3d axes = yawAxes(dock.yaw);
  const Eigen::Vector3d centre = floor3(dock.centre, 0.5 * dock.height);
  MeshBuilder body;
  body.addBox(centre, axes, {0.5 * dock.size.x(), 0.5 * dock.height, 0.5 * dock.size.y()},
              dock.material.textureTile_m);
  addMesh(parent, body, materials.stateSet(dock.material));
  MeshBuilder markers;
  const Eigen::Vector3d front = centre + (0.5 * dock.size.y() + kMarkerGap_m) * axes.col(2);
  for (const auto& m : dock.markers)
    markers.addDisc(front + m.x() * axes.col(0) + m.y() * kUp, axes.col(2), dock.markerRadius);
  addMesh(parent, markers, materials.unlitColour({0.05f, 0.05f, 0.05f}));
}

}  // namespace

void addWorldObjects(const sim::World& world, MaterialLibrary& materials, osg::Group& parent) {
  addFloorAndCeiling(world, materials, parent);
  for (const auto& wall : world.walls) addWall(wall, materials, parent);
  for (const auto& door : world.doors) addDoor(door, world.walls, materials, parent);
  for (const auto& poster : world.posters) addPoster(poster, world.walls, materials, parent);
  for (const auto& box : world.boxes) addBox(box, materials, parent);
  for (const auto& cylinder : world.cylinders) addCylinder(cylinder, materials, parent);
  for (const auto& sphere : world.spheres) addSphere(sphere, materials, parent);
  for (const auto& panorama : world.panoramas) addPanorama(panorama, materials, parent);
  for (const auto& dock : world.docks) addDock(dock, materials, parent);
}

osg::ref_ptr<osg::Node> makeRobotBody(const sim::RobotConfig& robot, MaterialLibrary& materials) {
  osg::ref_ptr<osg::Group> body = new osg::Group;
  MeshBuilder base, mast;
  base.addCylinder(Eigen::Vector3d::Zero(), robot.radius, 0.3, 0.0);
  mast.addCylinder(Eigen::Vector3d(0, 0.3, 0), 0.025, std::max(robot.omniHeight - 0.3, 0.05), 0.0,
                   12);
  // A heading mark on the front (robot +z).
  mast.addBox(Eigen::Vector3d(0, 0.32, 0.75 * robot.radius), Eigen::Matrix3d::Identity(),
              {0.03, 0.02, 0.25 * robot.radius}, 0.0);
  sim::Material blue, grey;
  blue.colour = {0.15f, 0.25f, 0.6f};
  grey.colour = {0.6f, 0.6f, 0.6f};
  addMesh(*body, base, materials.stateSet(blue));
  addMesh(*body, mast, materials.stateSet(grey));
  return body;
}

}  // namespace visnav::simosg
