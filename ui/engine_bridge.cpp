#include "engine_bridge.h"

#include <algorithm>

namespace visnav::ui {

EngineBridge::EngineBridge(std::unique_ptr<engine::Engine> engine, QObject* parent)
    : QObject(parent), engine_(std::move(engine)), latest_(engine_->telemetry()) {
  qRegisterMetaType<TelemetryPtr>();
  qRegisterMetaType<geometry::Twist2D>();
  poll_.setTimerType(Qt::PreciseTimer);
  poll_.setInterval(kTelemetryPeriodMs);
  connect(&poll_, &QTimer::timeout, this, &EngineBridge::pollTelemetry);
  resend_.setTimerType(Qt::PreciseTimer);
  resend_.setInterval(kResendPeriodMs);
  connect(&resend_, &QTimer::timeout, this, &EngineBridge::sendHeld);
}

EngineBridge::~EngineBridge() {
  poll_.stop();
  resend_.stop();
  if (engine_->running()) engine_->stop();
}

void EngineBridge::start() {
  if (!engine_->running()) engine_->start();
  poll_.start();
}

void EngineBridge::pollTelemetry() {
  auto t = engine_->telemetry();
  if (!t || t == latest_) return;  // nothing new since the last tick
  latest_ = std::move(t);
  const bool engineStopped = latest_->emergencyStop || latest_->safeStop;
  if (engineStopped) awaitingStop_ = false;
  const bool wasStopped = stopped_;
  stopped_ = engineStopped || awaitingStop_;
  if (stopped_ && !wasStopped) dropHeldInput();  // e.g. a safe stop after a device fault
  emit telemetryUpdated(latest_);
}

geometry::Twist2D EngineBridge::heldTwist() const {
  for (const auto source : {TwistSource::Joystick, TwistSource::Gamepad, TwistSource::Keyboard})
    if (const auto& t = twists_[static_cast<int>(source)]) return *t;
  return {};
}

bool EngineBridge::anyTwist() const {
  return std::any_of(twists_.begin(), twists_.end(), [](const auto& t) { return t.has_value(); });
}

bool EngineBridge::anyRates() const {
  return std::any_of(rates_.begin(), rates_.end(), [](const auto& r) { return r.has_value(); });
}

void EngineBridge::holdTwist(TwistSource source, geometry::Twist2D twist) {
  if (stopped_) return;  // the engine would ignore it; after a resume it must be fresh input
  twists_[static_cast<int>(source)] = twist;
  sendHeld();
  updateResendTimer(false);
}

void EngineBridge::releaseTwist(TwistSource source) {
  auto& slot = twists_[static_cast<int>(source)];
  if (!slot) return;
  slot.reset();
  updateResendTimer(true);
}

void EngineBridge::holdPanTiltRates(PanTiltSource source, double panRate, double tiltRate) {
  if (stopped_) return;
  rates_[static_cast<int>(source)] = PanTiltRatesHeld{panRate, tiltRate};
  sendHeld();
  updateResendTimer(false);
}

void EngineBridge::releasePanTilt(PanTiltSource source) {
  auto& slot = rates_[static_cast<int>(source)];
  if (!slot) return;
  slot.reset();
  updateResendTimer(true);
}

void EngineBridge::sendHeld() {
  if (anyTwist()) {
    engine_->post(engine::TeleopTwist{heldTwist()});
    twistWasSent_ = true;
  }
  for (const auto source : {PanTiltSource::Keyboard, PanTiltSource::Gamepad, PanTiltSource::Slider})
    if (const auto& r = rates_[static_cast<int>(source)]) {
      engine_->post(engine::PanTiltRates{r->pan, r->tilt});
      ratesWereSent_ = true;
      break;
    }
}

void EngineBridge::updateResendTimer(bool sendZeroWhenIdle) {
  const bool anyTwist = this->anyTwist();
  const bool anyRates = this->anyRates();
  if (sendZeroWhenIdle) {
    if (!anyTwist && twistWasSent_) {
      engine_->post(engine::TeleopTwist{});  // stop now rather than at the dead-man timeout
      twistWasSent_ = false;
    } else if (anyTwist) {
      engine_->post(engine::TeleopTwist{heldTwist()});  // the other source takes over at once
    }
    if (!anyRates && ratesWereSent_) {
      engine_->post(engine::PanTiltRates{});
      ratesWereSent_ = false;
    }
  }
  if (anyTwist || anyRates) {
    if (!resend_.isActive()) resend_.start();
  } else {
    resend_.stop();
  }
}

void EngineBridge::emergencyStop() {
  engine_->emergencyStop();
  awaitingStop_ = stopped_ = true;
  dropHeldInput();
}

void EngineBridge::dropHeldInput() {
  twists_ = {};
  rates_ = {};
  twistWasSent_ = ratesWereSent_ = false;
  resend_.stop();
  emit heldInputDropped();
}

void EngineBridge::resume() {
  engine_->post(engine::Resume{});
}

std::filesystem::path EngineBridge::teachDatabasePath() const {
  return teach_ ? teach_->databasePath() : std::filesystem::path();
}

void EngineBridge::startTeaching(teach::TeachStart start) {
  if (teach_) teach_->startTeaching(std::move(start));
}

void EngineBridge::stopTeaching() {
  if (teach_) teach_->stopTeaching();
}

std::uint64_t EngineBridge::captureWaypoint(teach::CaptureRequest request) {
  return teach_ ? teach_->requestCapture(std::move(request)) : 0;
}

void EngineBridge::setTeachThresholds(const teach::QualityThresholds& thresholds) {
  if (teach_) teach_->setThresholds(thresholds);
}

}  // namespace visnav::ui
