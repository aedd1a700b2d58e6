#include "visnav/navigation/homing_controller.h"

namespace visnav::navigation {

std::string_view homingControllerName(HomingController c) {
  switch (c) {
    case HomingController::Jacobian:
      return "jacobian";
    case HomingController::Moments:
      return "moments";
    case HomingController::Polar:
      return "polar";
  }
  return "unknown";
}

}  // namespace visnav::navigation
