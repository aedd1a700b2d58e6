#pragma once
// Line geometry, in the world frame W, of what the robot's cameras see, for the operator's 3D
// view (scene_view_renderer.h). Each function returns GL_LINES vertices: pairs of segment end
// points. Eigen only (no OSG), so tests can use it. Private to src/render.

#include <Eigen/Geometry>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::simosg {

using LineVertices = std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>>;

/// Number of vertices panTiltFrustumLines() returns (fixed).
constexpr int kPanTiltFrustumVertices = 2 * (4 + 4 + 2);

/// The viewing frustum of a pinhole camera at wMc (OpenCV frame: x right, y down, z forward):
/// four rays from the optical centre through the image corners (pixel edges (-0.5, -0.5) and
/// (W - 0.5, H - 0.5), pinhole_projection.h) to the plane z = depth in the camera frame, the
/// rectangle they span there, and a small "up" tick above the middle of its top edge (image
/// row 0 is on that side).
LineVertices panTiltFrustumLines(const Eigen::Isometry3d& wMc, const geometry::CameraIntrinsics& k,
                                 double depth);

/// Segments of each circle of omniFieldLines().
constexpr int kOmniCircleSegments = 48;
/// Meridian arcs joining the two circles, and segments per arc.
constexpr int kOmniMeridians = 8;
constexpr int kOmniMeridianSegments = 6;
constexpr int kOmniFieldVertices =
    2 * (2 * kOmniCircleSegments + kOmniMeridians * kOmniMeridianSegments + 1);

/// The field of the parabolic omni camera at viewpoint wMo (y up = mirror axis, z = azimuth 0):
/// on the sphere of `radius` around the viewpoint, the circles of the lowest and highest
/// elevation it sees, kOmniMeridians arcs between them (the first at azimuth 0, the heading),
/// and one ray from the viewpoint along the heading at elevation 0 (up to the sphere).
LineVertices omniFieldLines(const Eigen::Isometry3d& wMo, const geometry::ParabolicOmniModel& model,
                            double radius);

}  // namespace visnav::simosg
