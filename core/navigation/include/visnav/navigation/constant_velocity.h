#pragma once
// Constant velocity (thesis sec. 3.1: "corridor: obstacle avoidance, constant velocity and
// corridor centering"): the simplest layer, straight on at a set speed. Used below obstacle
// avoidance where no centering or homing is wanted (tests, the obstacle benchmark).

#include "visnav/navigation/behaviour.h"

namespace visnav::navigation {

class ConstantVelocity final : public Behaviour {
 public:
  explicit ConstantVelocity(double speed = 0.3) : speed_(speed) {}
  std::string name() const override { return "constant velocity"; }
  BehaviourOutput step(const BehaviourInput&) override {
    BehaviourOutput o;
    o.active = true;
    o.twist = {speed_, 0.0};
    o.reason = "straight on";
    return o;
  }

 private:
  double speed_;
};

}  // namespace visnav::navigation
