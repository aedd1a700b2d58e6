#include "visnav/recording/recording_switch.h"

#include <stdexcept>

namespace visnav::recording {

using hardware::Time;

RecordingSwitch::RecordingSwitch(RecordingManifest devices, bool simulatedClock,
                                 hardware::Duration period)
    : devices_(std::move(devices)) {
  devices_.simulatedClock = simulatedClock;
  devices_.period = period;
}

void RecordingSwitch::start(const std::filesystem::path& folder, const std::string& runJson,
                            RecorderOptions options) {
  std::lock_guard lock(mutex_);
  if (recorder_) throw std::logic_error("a recording is already running");
  auto manifest = devices_;
  manifest.runJson = runJson;
  recorder_ = std::make_shared<Recorder>(folder, manifest, options);  // refuses a non-empty one
}

RecorderStatus RecordingSwitch::stop() {
  std::shared_ptr<Recorder> r;
  {
    std::lock_guard lock(mutex_);
    r = std::move(recorder_);
  }
  if (!r) return {};
  r->close();  // a device call that took the recorder just before is ignored after close
  return r->status();
}

std::shared_ptr<Recorder> RecordingSwitch::recorder() const {
  std::lock_guard lock(mutex_);
  return recorder_;
}

namespace {

class SwitchedBase final : public hardware::MobileBase {
 public:
  SwitchedBase(std::shared_ptr<hardware::MobileBase> d, std::shared_ptr<RecordingSwitch> s)
      : device_(std::move(d)), switch_(std::move(s)) {}
  std::string name() const override { return device_->name(); }
  void setTwist(const geometry::Twist2D& cmd, Time t) override {
    device_->setTwist(cmd, t);
    if (auto r = switch_->recorder()) r->twistCommand(cmd, t);
  }
  hardware::Odometry readOdometry(Time t) override {
    auto o = device_->readOdometry(t);
    if (auto r = switch_->recorder()) r->odometry(o, t);
    return o;
  }
  hardware::BaseLimits limits() const override { return device_->limits(); }

 private:
  std::shared_ptr<hardware::MobileBase> device_;
  std::shared_ptr<RecordingSwitch> switch_;
};

class SwitchedPanTilt final : public hardware::PanTilt {
 public:
  SwitchedPanTilt(std::shared_ptr<hardware::PanTilt> d, std::shared_ptr<RecordingSwitch> s)
      : device_(std::move(d)), switch_(std::move(s)) {}
  std::string name() const override { return device_->name(); }
  void setRates(double pan, double tilt, Time t) override {
    device_->setRates(pan, tilt, t);
    if (auto r = switch_->recorder()) r->ratesCommand(pan, tilt, t);
  }
  hardware::PanTiltState read(Time t) override {
    auto s = device_->read(t);
    if (auto r = switch_->recorder()) r->panTilt(s, t);
    return s;
  }
  hardware::PanTiltLimits limits() const override { return device_->limits(); }

 private:
  std::shared_ptr<hardware::PanTilt> device_;
  std::shared_ptr<RecordingSwitch> switch_;
};

class SwitchedCamera final : public hardware::Camera {
 public:
  SwitchedCamera(std::shared_ptr<hardware::Camera> d, std::shared_ptr<RecordingSwitch> s)
      : device_(std::move(d)), switch_(std::move(s)), name_(device_->name()) {}
  std::string name() const override { return name_; }
  hardware::CameraKind kind() const override { return device_->kind(); }
  geometry::CameraIntrinsics intrinsics() const override { return device_->intrinsics(); }
  geometry::ParabolicOmniModel omniModel() const override { return device_->omniModel(); }
  hardware::Frame grab(Time t) override {
    auto f = device_->grab(t);
    if (!f.image.empty())
      if (auto r = switch_->recorder()) r->frame(name_, f, t);
    return f;
  }

 private:
  std::shared_ptr<hardware::Camera> device_;
  std::shared_ptr<RecordingSwitch> switch_;
  std::string name_;
};

}  // namespace

std::shared_ptr<hardware::MobileBase> recordThrough(std::shared_ptr<hardware::MobileBase> base,
                                                    std::shared_ptr<RecordingSwitch> s) {
  if (!base) return nullptr;
  return std::make_shared<SwitchedBase>(std::move(base), std::move(s));
}
std::shared_ptr<hardware::PanTilt> recordThrough(std::shared_ptr<hardware::PanTilt> panTilt,
                                                 std::shared_ptr<RecordingSwitch> s) {
  if (!panTilt) return nullptr;
  return std::make_shared<SwitchedPanTilt>(std::move(panTilt), std::move(s));
}
std::shared_ptr<hardware::Camera> recordThrough(std::shared_ptr<hardware::Camera> camera,
                                                std::shared_ptr<RecordingSwitch> s) {
  if (!camera) return nullptr;
  return std::make_shared<SwitchedCamera>(std::move(camera), std::move(s));
}

}  // namespace visnav::recording
