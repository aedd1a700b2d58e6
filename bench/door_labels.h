#pragma once
// Labels of the door set: the doors one image shows, from the world geometry, and whether the
// visibility rule makes each a door that must be detected (docs/navigation.md "Doors").

#include <string>
#include <vector>

#include "door_layout.h"
#include "visnav/geometry/robot_pose.h"

namespace visnav::bench {

enum class DoorCamera { Omni, PanTilt };
const char* doorCameraName(DoorCamera c);

/// One labelled door instance in one image: azimuths (robot frame, + left) of its posts.
struct DoorLabel {
  std::size_t door = 0;
  double bearingLeft = 0, bearingRight = 0;
  bool visible = false;  ///< the visibility rule holds: it must be detected
  bool inView = false;   ///< both posts inside the field of view (detections are no error)
  bool isDouble = false;
  std::string why;                                  ///< why not visible
  double range = 0, angularWidth = 0, oblique = 0;  ///< m (camera to centre), rad, rad
};

struct DoorImageLabels {
  std::vector<DoorLabel> doors;
};

/// Visibility rule (documented in docs/navigation.md "Doors").
DoorImageLabels labelDoors(const DoorLayout& layout, DoorCamera camera,
                           const geometry::RobotPose& pose, double pan, double tilt);

}  // namespace visnav::bench
