#pragma once
// Viewpoints for the operator's 3D view (RenderBackend::renderSceneView): the pose wMv of a
// camera in the world frame W (y up), in the OpenCV camera convention (x right, y down, z
// forward), as docs/frames.md defines for wMc.

#include <Eigen/Geometry>

namespace visnav::geometry {

/// The camera at `eye` looking at `target`, `up` (in W) pointing up in the image: z = the unit
/// vector eye -> target, x = z x up normalised (image right), y = z x x (image down). When the
/// view direction is parallel to `up` (a top-down view with up = +y), `up` is replaced by W's
/// +z, so a top-down view shows the floor as a map with +z to the top of the image and +x to
/// the LEFT (docs/frames.md, "seen from above"). For a heading-up map pass
/// up = (sin theta, 0, cos theta). Throws std::invalid_argument when eye == target or up is 0.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitY());

/// An orbit viewpoint around `target`: the eye at `distance` from it, at azimuth (from W's z
/// towards x, about +y, like a robot heading: the eye is at target + distance * (sin a cos e,
/// sin e, cos a cos e)) and elevation (above the floor plane, radians; pi/2 = straight above),
/// looking at the target with W's y up. At elevation pi/2 the image's top is the direction
/// away from azimuth a, i.e. the view keeps the orientation it had just below the pole.
Eigen::Isometry3d orbitPose(const Eigen::Vector3d& target, double distance, double azimuth,
                            double elevation);

}  // namespace visnav::geometry
