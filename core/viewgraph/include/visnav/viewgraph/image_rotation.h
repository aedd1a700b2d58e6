#pragma once
// The image's rotation about the optical axis between the current view and a reference view:
// measured from the orientations phi of the matched augmented features (sec. 5.1), and
// predicted by two camera rotations. Interior angles (eq. 6.9) are blind to it: an object's top
// seen from opposite azimuths near the pole gives the same triangles, turned by half a turn; the
// orientations tell the two apart (PoseEstimationSettings::rotationConsistency).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "visnav/viewgraph/view_image.h"

namespace visnav::viewgraph {

struct ImageRotation {
  double deg = 0.0;        ///< phi_current - phi_reference, their circular mean, (-180, 180]
  double coherence = 0.0;  ///< the mean resultant length of the differences, 0..1
  int matches = 0;
};

/// Over `matches` of `current` (query) against `reference` (train).
ImageRotation measuredRotation(const ViewImage& current, const ViewImage& reference,
                               const std::vector<vision::FeatureMatch>& matches);

/// phi_current - phi_reference that the cameras' rotations predict (object from camera; camera
/// x right, y down, z forward): the angle of the reference's x axis in the current image.
double predictedRotationDeg(const Eigen::Matrix3d& current, const Eigen::Matrix3d& reference);

/// The rotation of an upright camera (image x axis horizontal, y pointing down the object's z
/// axis) that looks at the object's centre from `direction` (unit, object frame, z up);
/// nullopt straight above or below the centre, where "horizontal" leaves the roll open.
std::optional<Eigen::Matrix3d> uprightCameraRotation(const Eigen::Vector3d& direction);

}  // namespace visnav::viewgraph
