#pragma once
// The one way ground truth leaves the simulator: tests, benchmarks and the sim-only readout in
// the status bar read it here. core/servo, core/navigation and core/viewgraph cannot link
// core/sim (checked by cmake/VisNavLayering.cmake), so controllers never see it.

#include <cstdint>

#include "visnav/geometry/robot_pose.h"

namespace visnav::sim {

class Simulation;

struct GroundTruth {
  geometry::RobotPose pose;       ///< wMr, true
  geometry::Twist2D twist;        ///< true
  double distanceDriven = 0.0;    ///< metres along the true path
  bool inCollision = false;
  std::uint64_t collisions = 0;   ///< number of times a motion was blocked
  double pan = 0.0, tilt = 0.0;
};

class SimulatorOracle {
 public:
  explicit SimulatorOracle(const Simulation& sim) : sim_(sim) {}
  GroundTruth groundTruth() const;

 private:
  const Simulation& sim_;
};

}  // namespace visnav::sim
