#include "pan_tilt_goto.h"

#include <algorithm>
#include <cmath>

namespace visnav::ui {

void PanTiltGoto::setPanTarget(double pan) {
  pan_ = pan;
}
void PanTiltGoto::setTiltTarget(double tilt) {
  tilt_ = tilt;
}

void PanTiltGoto::cancel() {
  pan_.reset();
  tilt_.reset();
  if (holding_) {
    holding_ = false;
    emit released();
  }
}

void PanTiltGoto::update(const hardware::PanTiltState& measured) {
  double panRate = 0, tiltRate = 0;
  if (pan_) {
    const double e = *pan_ - measured.pan;
    if (std::abs(e) < kTolerance)
      pan_.reset();
    else
      panRate = std::clamp(kGain * e, -kMaxPanRate, kMaxPanRate);
  }
  if (tilt_) {
    const double e = *tilt_ - measured.tilt;
    if (std::abs(e) < kTolerance)
      tilt_.reset();
    else
      tiltRate = std::clamp(kGain * e, -kMaxTiltRate, kMaxTiltRate);
  }
  if (active()) {
    holding_ = true;
    emit ratesHeld(panRate, tiltRate);
  } else if (holding_) {
    holding_ = false;
    emit released();
  }
}

}  // namespace visnav::ui
