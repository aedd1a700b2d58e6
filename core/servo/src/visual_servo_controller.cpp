#include "visnav/servo/visual_servo_controller.h"

namespace visnav::servo {

std::string toString(ServoState s) {
  switch (s) {
    case ServoState::Servoing:
      return "servoing";
    case ServoState::Converged:
      return "converged";
    case ServoState::HoldingStill:
      return "holding_still";
  }
  return "unknown";
}

}  // namespace visnav::servo
