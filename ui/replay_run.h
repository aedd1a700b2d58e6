#pragma once
// One controller recomputing on a recording, as the replay panel drives it (issue 9,
// docs/recording.md): its engine runs on a ReplayClock whose play / pause / step / speed the
// panel sets, and its controller outputs (one telemetry line per navigation step) are read from
// the UI thread. app/gui makes them (bench::openCorridorReplay, bench::openDockingReplay);
// tests may make their own. Each controller names its two gains the panel lets B change.

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "visnav/recording/recording_types.h"
#include "visnav/recording/replay_clock.h"

namespace visnav::ui {

struct ReplayRequest {
  std::filesystem::path folder;
  std::optional<double> speed;  ///< nullopt = lock-step (as fast as it computes)
  hardware::Time seek{0};       ///< start here (a recorded cycle time)
  /// Replace the recorded controller's two gains (ReplayRun::gain); nullopt = as recorded.
  std::array<std::optional<double>, 2> gains;
  bool paused = false;  ///< start with the clock paused
};

class ReplayRun {
 public:
  /// Releases the clock and stops the engine.
  virtual ~ReplayRun() = default;
  virtual recording::ReplayClock& clock() = 0;
  /// Every controller output so far (thread-safe copy).
  virtual std::vector<recording::TelemetryLine> outputs() const = 0;
  /// The engine has stopped (the end of the recording or a fault).
  virtual bool finished() const = 0;
  /// Why it stopped early (a device fault in the recording), else empty.
  virtual std::string stopReason() const = 0;
  /// The controller's two gains B may change (corridor centering: k_y, k_psi of eq. 3.1;
  /// docking: k1 of eq. 4.14, k_bearing), i = 0 or 1, and their labels.
  virtual double gain(int i) const = 0;
  virtual std::string gainLabel(int i) const = 0;
  virtual std::string controller() const = 0;  ///< e.g. "corridor centering"
  /// The gains are the recording's own controller's (false: it ran none, these are defaults).
  virtual bool recordedController() const = 0;
};

/// Opens and starts a run; throws (recording::RecordingError naming the file and line, ...)
/// when it cannot.
using ReplayRunFactory = std::function<std::unique_ptr<ReplayRun>(const ReplayRequest&)>;

}  // namespace visnav::ui
