#include "corridor_replay_run.h"

#include "recorded_corridor.h"

namespace visnav::app {

namespace {

class CorridorRun final : public ui::ReplayRun {
 public:
  explicit CorridorRun(bench::CorridorReplayRun run) : run_(std::move(run)) {
    run_.session.engine->start();
  }
  ~CorridorRun() override { run_.session.stop(); }
  recording::ReplayClock& clock() override { return *run_.session.clock; }
  std::vector<recording::TelemetryLine> outputs() const override {
    return run_.outputs->snapshot();
  }
  bool finished() const override { return !run_.session.engine->running(); }
  std::string stopReason() const override {
    return finished() ? run_.session.engine->report().stopReason : std::string();
  }
  double lateralGain() const override { return run_.lateralGain; }
  double headingGain() const override { return run_.headingGain; }
  bool recordedController() const override { return run_.recordedController; }

 private:
  bench::CorridorReplayRun run_;
};

}  // namespace

ui::ReplayRunFactory corridorReplayRuns() {
  return [](const ui::ReplayRequest& r) -> std::unique_ptr<ui::ReplayRun> {
    bench::CorridorReplayOptions o;
    o.folder = r.folder;
    o.speed = r.speed;
    o.seekTime = r.seek;
    o.lateralGain = r.lateralGain;
    o.headingGain = r.headingGain;
    return std::make_unique<CorridorRun>(bench::openCorridorReplay(o, r.paused));
  };
}

}  // namespace visnav::app
