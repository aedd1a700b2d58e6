#pragma once
// Turn-around (thesis sec. 3.3.2-3.3.3, fig. 3.6): the highest reactive layer. It initiates a
// 180 deg turn on the spot when the frontal view offers no safe passage:
//   - a textureless field filling the view ("tricky corner", "the optical flow does not provide
//     information due to the lack of contrast"): fewer than `texturelessVectors` flow vectors in
//     the middle of the frontal view (within `aheadHalfAngleDeg` of the heading) while the robot
//     translates — no corner to track there: the ttc grid is empty because there is nothing to
//     measure, not because the measurement is noisy. Textured side walls at the edges of the
//     view do not hide a textureless wall ahead;
//   - a dead end: at least `deadEndColumns` columns are confident and every one of them has a
//     ttc below `deadEndTtc`.
// Either must hold for `confirmCycles` perception frames in a row. The turn is closed on the
// odometry heading and goes to the side with the larger gain; afterwards the layer stays
// passive for `settleCycles` frames while the flow baseline refills ("subsequent wandering into
// a new direction").
//
// It owns the local spatial memory (ReactiveMemory): every frame it updates the side-wall memory
// (side walls are not dead ends, errata sec. 3.3.3: their columns are zeroed and the robot
// drives on) and stores the textureless field it turns away from, so obstacle avoidance keeps
// away from both for n cycles.

#include <cstdint>
#include <memory>

#include "visnav/navigation/behaviour.h"
#include "visnav/navigation/reactive_memory.h"

namespace visnav::navigation {

struct TurnAroundSettings {
  int confirmCycles = 3;            ///< frames in a row before the turn starts
  double minMeasuredSpeed = 0.05;   ///< m/s: without translation there is no flow to judge
  int texturelessVectors = 8;       ///< flow vectors ahead below which the field is textureless
  double aheadHalfAngleDeg = 20.0;  ///< the part of the frontal view that counts as ahead
  double deadEndTtc = 1.5;          ///< s: every confident column nearer than this = dead end
  int deadEndColumns = 6;           ///< confident columns a dead end needs
  double minConfidence = 0.15;      ///< column mean confidence that counts as confident
  double turnRate = 0.6;            ///< rad/s
  double turnToleranceDeg = 4.0;
  int settleCycles = 6;            ///< passive frames after a turn
  double viewHalfWidthDeg = 37.5;  ///< half opening of the frontal view (stored plane width)
  /// Negative control only: never turn (the detections are reported but not acted on).
  bool disabled = false;
};

class TurnAround final : public Behaviour {
 public:
  /// `memory` is written here; pass the same object to ObstacleAvoidance. Null = own memory.
  explicit TurnAround(TurnAroundSettings settings = {},
                      std::shared_ptr<ReactiveMemory> memory = nullptr);
  std::string name() const override { return "turn around"; }
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

  const TurnAroundSettings& settings() const { return settings_; }
  const std::shared_ptr<ReactiveMemory>& memory() const { return memory_; }
  bool turning() const { return turning_; }
  /// Turns started since construction / reset.
  int turns() const { return turns_; }

 private:
  TurnAroundSettings settings_;
  std::shared_ptr<ReactiveMemory> memory_;
  std::uint64_t lastFrame_ = 0;
  int suspect_ = 0, settle_ = 0, turns_ = 0;
  bool turning_ = false;
  double turned_ = 0.0, lastYaw_ = 0.0, direction_ = 1.0;  // turned_: rad so far
  std::string cause_;
  BehaviourOutput passive_;
};

}  // namespace visnav::navigation
