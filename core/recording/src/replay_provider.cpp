#include "visnav/recording/replay_provider.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace visnav::recording {

using hardware::Time;

struct ReplayProvider::Sink {
  mutable std::mutex mutex;
  ReplayedCommands commands;
  std::atomic<std::uint64_t> frames{0};
};

namespace {

/// The sample for a call at t: the newest at or before t, the first one before the start.
template <class S>
const S& at(const std::vector<S>& v, Time t) {
  return v[sampleAt(v, t).value_or(0)];
}

class ReplayBase final : public hardware::MobileBase {
 public:
  ReplayBase(std::shared_ptr<const Recording> r, std::shared_ptr<ReplayProvider::Sink> s)
      : recording_(std::move(r)), sink_(std::move(s)) {}
  std::string name() const override { return *recording_->manifest().baseName; }
  void setTwist(const geometry::Twist2D& cmd, Time t) override {
    std::lock_guard lock(sink_->mutex);
    sink_->commands.twists.push_back({t, cmd});
  }
  hardware::Odometry readOdometry(Time t) override {
    const auto& v = recording_->odometry();
    if (v.empty()) throw RecordingError(recording_->folder().string() + ": no odometry recorded");
    return at(v, t).odometry;
  }
  hardware::BaseLimits limits() const override { return recording_->manifest().baseLimits; }

 private:
  std::shared_ptr<const Recording> recording_;
  std::shared_ptr<ReplayProvider::Sink> sink_;
};

class ReplayPanTilt final : public hardware::PanTilt {
 public:
  ReplayPanTilt(std::shared_ptr<const Recording> r, std::shared_ptr<ReplayProvider::Sink> s)
      : recording_(std::move(r)), sink_(std::move(s)) {}
  std::string name() const override { return *recording_->manifest().panTiltName; }
  void setRates(double pan, double tilt, Time t) override {
    std::lock_guard lock(sink_->mutex);
    sink_->commands.rates.push_back({t, pan, tilt});
  }
  hardware::PanTiltState read(Time t) override {
    const auto& v = recording_->panTilt();
    if (v.empty())
      throw RecordingError(recording_->folder().string() + ": no pan-tilt state recorded");
    return at(v, t).state;
  }
  hardware::PanTiltLimits limits() const override { return recording_->manifest().panTiltLimits; }

 private:
  std::shared_ptr<const Recording> recording_;
  std::shared_ptr<ReplayProvider::Sink> sink_;
};

class ReplayCamera final : public hardware::Camera {
 public:
  ReplayCamera(std::shared_ptr<const Recording> r, std::shared_ptr<ReplayProvider::Sink> s,
               CameraDescription d)
      : recording_(std::move(r)), sink_(std::move(s)), description_(std::move(d)) {}
  std::string name() const override { return description_.name; }
  hardware::CameraKind kind() const override { return description_.kind; }
  geometry::CameraIntrinsics intrinsics() const override { return description_.intrinsics; }
  geometry::ParabolicOmniModel omniModel() const override { return description_.omni; }
  hardware::Frame grab(Time t) override {
    const auto& v = recording_->frames(description_.name);
    if (v.empty())
      throw RecordingError(recording_->folder().string() + ": no frame of camera " +
                           description_.name + " recorded");
    const auto& f = at(v, t);
    if (f.file != file_) {  // decode once per recorded image
      image_ = recording_->loadImage(description_.name, f);
      file_ = f.file;
    }
    ++sink_->frames;
    return {image_, f.stamp, f.sequence};
  }

 private:
  std::shared_ptr<const Recording> recording_;
  std::shared_ptr<ReplayProvider::Sink> sink_;
  CameraDescription description_;
  std::string file_;
  cv::Mat image_;
};

}  // namespace

ReplayProvider::ReplayProvider(std::shared_ptr<const Recording> recording)
    : recording_(std::move(recording)), sink_(std::make_shared<Sink>()) {
  const auto& m = recording_->manifest();
  if (m.baseName) base_ = std::make_shared<ReplayBase>(recording_, sink_);
  if (m.panTiltName) panTilt_ = std::make_shared<ReplayPanTilt>(recording_, sink_);
  for (const auto& c : m.cameras)
    cameras_.push_back(std::make_shared<ReplayCamera>(recording_, sink_, c));
}

ReplayedCommands ReplayProvider::commands() const {
  std::lock_guard lock(sink_->mutex);
  return sink_->commands;
}

std::uint64_t ReplayProvider::framesDelivered() const {
  return sink_->frames.load();
}

double CommandComparison::maxAbs() const {
  return std::max({maxAbsV, maxAbsOmega, maxAbsPanRate, maxAbsTiltRate});
}

CommandComparison compareCommands(const Recording& recorded, const ReplayedCommands& replayed) {
  CommandComparison c;
  for (const auto& r : replayed.twists) {
    const auto i = sampleAt(recorded.twists(), r.t);
    if (!i) continue;
    const auto& rec = recorded.twists()[*i];
    c.maxAbsV = std::max(c.maxAbsV, std::abs(r.twist.v - rec.twist.v));
    c.maxAbsOmega = std::max(c.maxAbsOmega, std::abs(r.twist.omega - rec.twist.omega));
    c.recordedMaxV = std::max(c.recordedMaxV, std::abs(rec.twist.v));
    c.recordedMaxOmega = std::max(c.recordedMaxOmega, std::abs(rec.twist.omega));
    ++c.twists;
  }
  for (const auto& r : replayed.rates) {
    const auto i = sampleAt(recorded.rates(), r.t);
    if (!i) continue;
    const auto& rec = recorded.rates()[*i];
    c.maxAbsPanRate = std::max(c.maxAbsPanRate, std::abs(r.pan - rec.pan));
    c.maxAbsTiltRate = std::max(c.maxAbsTiltRate, std::abs(r.tilt - rec.tilt));
    c.recordedMaxPanRate = std::max(c.recordedMaxPanRate, std::abs(rec.pan));
    c.recordedMaxTiltRate = std::max(c.recordedMaxTiltRate, std::abs(rec.tilt));
    ++c.rates;
  }
  return c;
}

}  // namespace visnav::recording
