#include "visnav/sim/arm_models.h"

#include <numbers>
#include <stdexcept>

namespace visnav::sim {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

DhJoint joint(const char* name, double a, double alphaDeg, double d, double offsetDeg,
              double minDeg, double maxDeg, double speedDeg) {
  DhJoint j;
  j.name = name;
  j.a = a;
  j.alpha = alphaDeg * kDeg;
  j.d = d;
  j.offset = offsetDeg * kDeg;
  j.minAngle = minDeg * kDeg;
  j.maxAngle = maxDeg * kDeg;
  j.maxSpeed = speedDeg * kDeg;
  return j;
}
}  // namespace

SerialChain arm6Chain() {
  // Anthropomorphic arm with a spherical wrist (standard DH, Siciliano et al. table 2.?):
  //        a      alpha   d     offset   limits            speed
  return SerialChain("arm6", {
                                 joint("base", 0.0, 90, 0.40, 0, -170, 170, 120),
                                 joint("shoulder", 0.45, 0, 0.0, 0, -100, 100, 120),
                                 joint("elbow", 0.0, 90, 0.0, 90, -160, 160, 120),
                                 joint("wrist roll", 0.0, -90, 0.45, 0, -180, 180, 180),
                                 joint("wrist pitch", 0.0, 90, 0.0, 0, -135, 135, 180),
                                 joint("flange roll", 0.0, 0, 0.08, 0, -270, 270, 180),
                             });
}

SerialChain katana5Chain() {
  // Katana 6M-like: base yaw, shoulder / elbow / wrist pitch (parallel axes), wrist roll.
  Eigen::Isometry3d flangeMcamera = Eigen::Isometry3d::Identity();
  // camera x right, y down, z along the approach (flange z), 4 cm above the gripper axis
  // (flange x points up when the arm is upright)
  flangeMcamera.linear() =
      Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  flangeMcamera.translation() = Eigen::Vector3d(0.04, 0.0, 0.0);
  return SerialChain("katana5",
                     {
                         joint("base", 0.0, 90, 0.2015, 0, -169.5, 169.5, 60),
                         joint("shoulder", 0.190, 0, 0.0, 0, -30, 125, 60),
                         joint("elbow", 0.139, 0, 0.0, 0, -145, 145, 60),
                         joint("wrist pitch", 0.0, 90, 0.0, 90, -115, 115, 90),
                         joint("wrist roll", 0.0, 0, 0.1473, 0, -170, 170, 90),
                     },
                     flangeMcamera);
}

Eigen::VectorXd homeJoints(const SerialChain& chain) {
  Eigen::VectorXd q(chain.dofs());
  if (chain.name() == "arm6") {
    // camera looking horizontally along the base x axis; the best-conditioned such pose on a
    // 10 deg grid (smallest singular value of the tool Jacobian 0.28)
    q << 0, -10, 100, 0, -100, 0;
  } else if (chain.name() == "katana5") {
    q << 0, 60, -80, 20, 0;  // camera looking horizontally along the base x axis
  } else {
    q.setZero();
    return q;
  }
  return q * kDeg;
}

SerialChain armChain(const std::string& kind) {
  if (kind == "arm6") return arm6Chain();
  if (kind == "katana5") return katana5Chain();
  throw std::invalid_argument("unknown arm '" + kind + "' (known: arm6, katana5)");
}

EyeInHandArm mountedArm(const std::string& kind, const Eigen::Isometry3d& wMcHome,
                        ArmSettings settings) {
  SerialChain chain = armChain(kind);
  const Eigen::VectorXd q = homeJoints(chain);
  const Eigen::Isometry3d wMb = wMcHome * chain.forward(q).inverse();
  return EyeInHandArm(std::move(chain), wMb, q, settings);
}

}  // namespace visnav::sim
