#include "visnav/recording/recording_devices.h"

namespace visnav::recording {

using hardware::Time;

namespace {

class RecordingBase final : public hardware::MobileBase {
 public:
  RecordingBase(std::shared_ptr<hardware::MobileBase> d, RecorderSource r)
      : device_(std::move(d)), recorder_(std::move(r)) {}
  std::string name() const override { return device_->name(); }
  void setTwist(const geometry::Twist2D& cmd, Time t) override {
    device_->setTwist(cmd, t);
    if (auto r = recorder_()) r->twistCommand(cmd, t);
  }
  hardware::Odometry readOdometry(Time t) override {
    auto o = device_->readOdometry(t);
    if (auto r = recorder_()) r->odometry(o, t);
    return o;
  }
  hardware::BaseLimits limits() const override { return device_->limits(); }

 private:
  std::shared_ptr<hardware::MobileBase> device_;
  RecorderSource recorder_;
};

class RecordingPanTilt final : public hardware::PanTilt {
 public:
  RecordingPanTilt(std::shared_ptr<hardware::PanTilt> d, RecorderSource r)
      : device_(std::move(d)), recorder_(std::move(r)) {}
  std::string name() const override { return device_->name(); }
  void setRates(double pan, double tilt, Time t) override {
    device_->setRates(pan, tilt, t);
    if (auto r = recorder_()) r->ratesCommand(pan, tilt, t);
  }
  hardware::PanTiltState read(Time t) override {
    auto s = device_->read(t);
    if (auto r = recorder_()) r->panTilt(s, t);
    return s;
  }
  hardware::PanTiltLimits limits() const override { return device_->limits(); }

 private:
  std::shared_ptr<hardware::PanTilt> device_;
  RecorderSource recorder_;
};

class RecordingCamera final : public hardware::Camera {
 public:
  RecordingCamera(std::shared_ptr<hardware::Camera> d, RecorderSource r)
      : device_(std::move(d)), recorder_(std::move(r)), name_(device_->name()) {}
  std::string name() const override { return name_; }
  hardware::CameraKind kind() const override { return device_->kind(); }
  geometry::CameraIntrinsics intrinsics() const override { return device_->intrinsics(); }
  geometry::ParabolicOmniModel omniModel() const override { return device_->omniModel(); }
  hardware::Frame grab(Time t) override {
    auto f = device_->grab(t);
    if (!f.image.empty())
      if (auto r = recorder_()) r->frame(name_, f, t);
    return f;
  }

 private:
  std::shared_ptr<hardware::Camera> device_;
  RecorderSource recorder_;
  std::string name_;
};

RecorderSource always(std::shared_ptr<Recorder> recorder) {
  return [recorder = std::move(recorder)] { return recorder; };
}

}  // namespace

std::shared_ptr<hardware::MobileBase> recordVia(std::shared_ptr<hardware::MobileBase> base,
                                                RecorderSource source) {
  if (!base) return nullptr;
  return std::make_shared<RecordingBase>(std::move(base), std::move(source));
}
std::shared_ptr<hardware::PanTilt> recordVia(std::shared_ptr<hardware::PanTilt> panTilt,
                                             RecorderSource source) {
  if (!panTilt) return nullptr;
  return std::make_shared<RecordingPanTilt>(std::move(panTilt), std::move(source));
}
std::shared_ptr<hardware::Camera> recordVia(std::shared_ptr<hardware::Camera> camera,
                                            RecorderSource source) {
  if (!camera) return nullptr;
  return std::make_shared<RecordingCamera>(std::move(camera), std::move(source));
}

std::shared_ptr<hardware::MobileBase> recordTo(std::shared_ptr<hardware::MobileBase> base,
                                               std::shared_ptr<Recorder> recorder) {
  return recordVia(std::move(base), always(std::move(recorder)));
}
std::shared_ptr<hardware::PanTilt> recordTo(std::shared_ptr<hardware::PanTilt> panTilt,
                                            std::shared_ptr<Recorder> recorder) {
  return recordVia(std::move(panTilt), always(std::move(recorder)));
}
std::shared_ptr<hardware::Camera> recordTo(std::shared_ptr<hardware::Camera> camera,
                                           std::shared_ptr<Recorder> recorder) {
  return recordVia(std::move(camera), always(std::move(recorder)));
}

RecordingManifest describeDevices(const std::shared_ptr<hardware::MobileBase>& base,
                                  const std::shared_ptr<hardware::PanTilt>& panTilt,
                                  const std::vector<std::shared_ptr<hardware::Camera>>& cameras) {
  RecordingManifest m;
  if (base) {
    m.baseName = base->name();
    m.baseLimits = base->limits();
  }
  if (panTilt) {
    m.panTiltName = panTilt->name();
    m.panTiltLimits = panTilt->limits();
  }
  for (const auto& c : cameras) {
    CameraDescription d;
    d.name = c->name();
    d.kind = c->kind();
    if (d.kind == hardware::CameraKind::Omnidirectional)
      d.omni = c->omniModel();
    else
      d.intrinsics = c->intrinsics();
    m.cameras.push_back(d);
  }
  return m;
}

}  // namespace visnav::recording
