#pragma once
// Replay as hardware (issue 9): a DeviceProvider whose base, pan-tilt and cameras deliver the
// recorded samples by recorded time — a call at clock time t gets the newest sample recorded at
// or before t (the first one before the recording starts). Open loop: the commands the engine
// sends are accepted and kept for comparison, and move nothing. Run the engine on a ReplayClock
// (replay_clock.h) started at the recording's start or a seek time; in lock-step the engine's
// cycle i gets exactly the samples the recorded cycle i got.

#include <memory>
#include <mutex>

#include "visnav/hardware/device_provider.h"
#include "visnav/recording/recording.h"

namespace visnav::recording {

struct ReplayedCommands {
  std::vector<TwistCommand> twists;
  std::vector<RatesCommand> rates;
};

class ReplayProvider final : public hardware::DeviceProvider {
 public:
  explicit ReplayProvider(std::shared_ptr<const Recording> recording);

  std::shared_ptr<hardware::MobileBase> mobileBase() override { return base_; }
  std::shared_ptr<hardware::PanTilt> panTilt() override { return panTilt_; }
  std::vector<std::shared_ptr<hardware::Camera>> cameras() override { return cameras_; }

  /// What the engine commanded so far (thread-safe copy).
  ReplayedCommands commands() const;
  /// Frames handed out (each grab of a camera).
  std::uint64_t framesDelivered() const;
  const Recording& recording() const { return *recording_; }

  struct Sink;  // shared with the devices: the commands they received

 private:
  std::shared_ptr<const Recording> recording_;
  std::shared_ptr<Sink> sink_;
  std::shared_ptr<hardware::MobileBase> base_;
  std::shared_ptr<hardware::PanTilt> panTilt_;
  std::vector<std::shared_ptr<hardware::Camera>> cameras_;
};

/// Max |difference| per command component between what a replay commanded and what the
/// recording holds. Each replayed command is compared with the newest recorded one at or before
/// its time (in lock-step: the one of the same cycle).
struct CommandComparison {
  std::size_t twists = 0, rates = 0;  ///< commands compared
  double maxAbsV = 0, maxAbsOmega = 0, maxAbsPanRate = 0, maxAbsTiltRate = 0;
  /// Largest |recorded| value of each component (how much there was to reproduce).
  double recordedMaxV = 0, recordedMaxOmega = 0, recordedMaxPanRate = 0, recordedMaxTiltRate = 0;
  double maxAbs() const;
};
CommandComparison compareCommands(const Recording& recorded, const ReplayedCommands& replayed);

}  // namespace visnav::recording
