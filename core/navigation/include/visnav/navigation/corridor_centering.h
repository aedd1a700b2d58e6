#pragma once
// Corridor centering (thesis sec. 3.3.1, eq. 3.1): the lowest reactive layer. It balances the
// translational optical flow of the left and right peripheral views over bearings 45-135 deg
// from the driving direction, like bees in a tunnel, at a constant translational velocity.
//
// Eq. 3.1, DeltaTheta_R = k (max|flow|_left - max|flow|_right), compares raw flow maxima. The
// magnitude of the flow of a wall point depends on its bearing phi as well as on the wall's
// distance d (phi_dot = v sin^2(phi) / d for a wall parallel to the motion), and the maximum of
// a sparse field is its worst outlier. Here (docs/thesis-errata.md) every rotation-purged
// vector gives the bearing-normalised nearness eta = phi_dot / sin^2(phi), and per side the
// fit eta = A + B cot(phi) gives A = v cos(psi) / d and B / A = tan(psi) (psi = the heading
// relative to that wall). The balance A_left - A_right (over v) is eq. 3.1's term; the heading
// estimate damps it ("the stability of the corridor centering behaviour can be improved by
// appropriate controller design", sec. 3.3.3):
//   omega = -k_y v (A_left - A_right) / v_meas - k_psi psi        (eq. 3.1, + = left)
// A side without flow (a textureless wall) keeps its last estimate for `holdCycles` perception
// frames; with neither side known the layer drives straight on.

#include <cstdint>
#include <optional>

#include "visnav/navigation/behaviour.h"

namespace visnav::navigation {

struct CorridorCenteringSettings {
  double speed = 0.3;           ///< m/s, the constant translational velocity (sec. 3.3.3)
  double lateralGain = 1.3;     ///< k_y of eq. 3.1 (rad/s per 1/m of nearness difference, x v)
  double headingGain = 0.8;     ///< k_psi, 1/s (damping from the fitted wall heading)
  double maxTurnRate = 0.4;     ///< rad/s
  double minBearingDeg = 45.0;  ///< field of eq. 3.1 (sec. 3.3.1): 45..135 deg either side
  double maxBearingDeg = 135.0;
  int minVectors = 4;              ///< per side, for an estimate
  int holdCycles = 10;             ///< perception frames a side's estimate is kept without flow
  double minMeasuredSpeed = 0.05;  ///< m/s; below it the flow says nothing about distance
  /// Two sides whose fitted headings disagree by more than this (|psi_l + psi_r|, rad: parallel
  /// walls give 0) are no corridor: one side is a doorway (an open door, a leaf standing out).
  /// The robot then drives straight on. Seed 1012: at open door 1 the right side read 57-64 deg
  /// against 1-17 deg on the left, the balance turned the robot 37 deg towards the left wall.
  double maxSideDisagreement = 0.44;  // 25 deg
  /// Negative control only: eq. 3.1 with its sign flipped (steers towards the nearer wall).
  bool flipSign = false;
};

/// The per-side estimate of one perception frame (exposed for tests and telemetry).
struct WallEstimate {
  bool valid = false;
  int vectors = 0;
  double nearness = 0.0;    ///< A of the fit, 1/s (v cos psi / d)
  double headingRad = 0.0;  ///< psi: + = driving towards this wall
};

class CorridorCentering final : public Behaviour {
 public:
  explicit CorridorCentering(CorridorCenteringSettings settings = {});
  std::string name() const override { return "corridor centering"; }
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

  const CorridorCenteringSettings& settings() const { return settings_; }
  /// The newest estimates, after the hold.
  const WallEstimate& left() const { return left_; }
  const WallEstimate& right() const { return right_; }
  /// Perception frames each side's estimate has been held without a new fit (0 = fresh).
  int leftAge() const { return leftAge_; }
  /// The last frame balanced two agreeing walls (eq. 3.1); false: it drove straight on.
  bool balancing() const { return balancing_; }
  int rightAge() const { return rightAge_; }

 private:
  CorridorCenteringSettings settings_;
  std::uint64_t lastFrame_ = 0;
  WallEstimate left_, right_;
  int leftAge_ = 0, rightAge_ = 0;
  bool balancing_ = false;
  BehaviourOutput last_;
};

}  // namespace visnav::navigation
