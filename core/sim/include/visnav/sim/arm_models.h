#pragma once
// The two simulated eye-in-hand arms of the servo scenarios (DH tables in
// docs/servo-scenarios.md):
//  - "arm6": a 6-DOF anthropomorphic arm with a spherical wrist (an RV 20-16-like industrial
//    arm, thesis sec. 2.6), camera on the flange looking along the approach axis;
//  - "katana5": a 5-DOF chain with Katana 6M-like link lengths (base 0.2015 m, upper arm
//    0.190 m, forearm 0.139 m, wrist to flange 0.1473 m): base yaw, three parallel pitch joints
//    (shoulder, elbow, wrist) and a wrist roll; the camera sits 4 cm above the gripper axis,
//    looking along it. It cannot rotate about the axis normal to its arm plane independently of
//    the base yaw, so one twist direction per pose is missing.
// Each arm has a home configuration away from singularities and limits; the base is placed in
// the world so that the home configuration puts the camera at the scenario's desired pose.

#include <Eigen/Geometry>
#include <string>

#include "visnav/sim/eye_in_hand_arm.h"
#include "visnav/sim/serial_chain.h"

namespace visnav::sim {

SerialChain arm6Chain();
SerialChain katana5Chain();
/// Home joint angles of the chain (rad).
Eigen::VectorXd homeJoints(const SerialChain& chain);

/// "arm6" | "katana5" (std::invalid_argument otherwise, naming the known ones).
SerialChain armChain(const std::string& kind);

/// The arm with its base placed so that the home configuration puts the camera at wMcHome.
EyeInHandArm mountedArm(const std::string& kind, const Eigen::Isometry3d& wMcHome,
                        ArmSettings settings = {});

}  // namespace visnav::sim
