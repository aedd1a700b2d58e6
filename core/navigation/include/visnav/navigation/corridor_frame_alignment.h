#pragma once
// Corridor centering's wall fits keep the mission's course frame (course_frame.h) on the
// corridor (docs/missions.md "The course frame"). Over a corridor edge the frame drifts with the
// odometry: a heading error of a few degrees at its placement, or the slip of 14 m of driving,
// puts the next node's taught pose 0.5-1 m beside the true one, and the taught course then
// steers into the wall near the node. The walls measure both errors directly:
//   - the heading relative to the corridor, psi = (psi_left - psi_right) / 2 (+ = left), from
//     the fit eta = A + B cot(phi) of each side (corridor_centering.h);
//   - the lateral offset from the centre line, (d_right - d_left) / 2 (+ = left), with the wall
//     distance d = v cos(psi_side) / A of each side (A = v cos psi / d).
// A corridor edge's nodes are taught on the centre line (the teach drive centres the robot), so
// the taught segment from the edge's start node to its target is the centre line in the taught
// frame. Each new perception frame with both walls freshly fitted and consistent nudges the
// frame by `gain` of the difference towards the measured heading and offset, about the robot's
// current pose. Not used: readings while the speed changes (the flow's baseline then does not
// match the measured speed), whose width departs from the running width (a doorway on one side),
// or whose two headings disagree.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/behaviour.h"

namespace visnav::navigation {

class CorridorCentering;
class CourseFrame;

struct CorridorFrameAlignmentSettings {
  double gain = 0.08;               ///< share of the measured error taken per perception frame
  double minSpeed = 0.15;           ///< m/s, measured; slower flow says little about distance
  double maxTurnRate = 0.3;         ///< rad/s, measured; turning flow is purged less well
  double maxHeadingDeg = 20.0;      ///< |psi| of either side
  double maxDisagreementDeg = 8.0;  ///< |psi_left + psi_right|: the sides must agree
  double minWidth = 1.0, maxWidth = 5.0;  ///< m, d_left + d_right
  double maxWidthChange = 0.2;            ///< share of the running width a reading may differ by
  int widthSeedReadings = 5;              ///< the running width starts as their median
  double steadySeconds = 0.5;             ///< the measured speed steady this long, ...
  double steadySpeedChange = 0.01;        ///< ... changing by at most this per frame (m/s)
};

/// The measurement of one perception frame (exposed for tests and telemetry).
struct CorridorReading {
  double headingRad = 0.0;  ///< the robot's heading relative to the corridor, + = left
  double offset = 0.0;      ///< m, left of the centre line
  double width = 0.0;       ///< m, d_left + d_right
};

class CorridorFrameAlignment final : public Behaviour {
 public:
  /// `from` and `to`: the taught poses of the corridor edge's start and target nodes.
  CorridorFrameAlignment(std::shared_ptr<CorridorCentering> inner,
                         std::shared_ptr<CourseFrame> frame, geometry::RobotPose from,
                         geometry::RobotPose to, CorridorFrameAlignmentSettings settings = {});
  std::string name() const override;
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

  /// The last reading used to align the frame, and how many were used.
  const std::optional<CorridorReading>& lastReading() const { return last_; }
  int readingsUsed() const { return used_; }

 private:
  std::optional<CorridorReading> read(const BehaviourInput& input) const;
  /// One new perception frame: nudge the frame when its reading is usable.
  void align(const BehaviourInput& input);

  std::shared_ptr<CorridorCentering> inner_;
  std::shared_ptr<CourseFrame> frame_;
  geometry::RobotPose from_, to_;
  CorridorFrameAlignmentSettings settings_;
  std::uint64_t lastFrame_ = 0;
  std::optional<double> lastSpeed_;
  double steadySince_ = 0.0;
  std::vector<double> firstWidths_;
  std::optional<double> width_;  ///< running width of the accepted readings
  std::optional<CorridorReading> last_;
  std::string note_;  ///< what the last alignment measured, appended to the layer's reason
  int used_ = 0;
};

}  // namespace visnav::navigation
