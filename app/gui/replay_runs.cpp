#include "replay_runs.h"

#include "recorded_corridor.h"
#include "recorded_docking.h"

namespace visnav::app {

namespace {

/// The part every run shares: its session (engine started here, stopped on destruction) and
/// the outputs it collects.
template <class Run>
class SessionRun : public ui::ReplayRun {
 public:
  explicit SessionRun(Run run) : run_(std::move(run)) { run_.session.engine->start(); }
  ~SessionRun() override { run_.session.stop(); }
  recording::ReplayClock& clock() override { return *run_.session.clock; }
  std::vector<recording::TelemetryLine> outputs() const override {
    return run_.outputs->snapshot();
  }
  bool finished() const override { return !run_.session.engine->running(); }
  std::string stopReason() const override {
    return finished() ? run_.session.engine->report().stopReason : std::string();
  }

 protected:
  Run run_;
};

class CorridorRun final : public SessionRun<bench::CorridorReplayRun> {
 public:
  using SessionRun::SessionRun;
  double gain(int i) const override { return i == 0 ? run_.lateralGain : run_.headingGain; }
  std::string gainLabel(int i) const override {
    return i == 0 ? "k_y (lateral, eq. 3.1)" : "k_ψ (heading, eq. 3.1)";
  }
  std::string controller() const override { return "corridor centering"; }
  bool recordedController() const override { return run_.recordedController; }
};

class DockingRun final : public SessionRun<bench::DockingReplayRun> {
 public:
  using SessionRun::SessionRun;
  double gain(int i) const override {
    return i == 0 ? run_.controller.k1 : run_.controller.kBearing;
  }
  std::string gainLabel(int i) const override {
    return i == 0 ? "k1 (v_R, eq. 4.14)" : "k_bearing (ω per rad of bearing)";
  }
  std::string controller() const override { return "docking (a)"; }
  bool recordedController() const override { return true; }
};

}  // namespace

ui::ReplayRunFactory replayRuns() {
  return [](const ui::ReplayRequest& r) -> std::unique_ptr<ui::ReplayRun> {
    if (bench::isDockingRecording(r.folder)) {
      bench::DockingReplayOptions o;
      o.folder = r.folder;
      o.speed = r.speed;
      o.seekTime = r.seek;
      if (r.gains[0]) o.set["k1"] = *r.gains[0];
      if (r.gains[1]) o.set["kBearing"] = *r.gains[1];
      return std::make_unique<DockingRun>(bench::openDockingReplay(o, r.paused));
    }
    bench::CorridorReplayOptions o;
    o.folder = r.folder;
    o.speed = r.speed;
    o.seekTime = r.seek;
    o.lateralGain = r.gains[0];
    o.headingGain = r.gains[1];
    return std::make_unique<CorridorRun>(bench::openCorridorReplay(o, r.paused));
  };
}

}  // namespace visnav::app
