#include "replay_comparison.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "navigation_schedule.h"
#include "reactive_scenario.h"

namespace visnav::bench {

using namespace std::chrono_literals;

app::ReplaySessionOptions replaySessionOptions(const ReplayPlayback& p, bool paused) {
  app::ReplaySessionOptions ro;
  ro.folder = p.folder;
  ro.speed = p.speed;
  if (p.seekSeconds) ro.seek = hardware::fromSeconds(*p.seekSeconds);
  if (p.seekTime) ro.seek = p.seekTime;
  ro.paused = paused;
  return ro;
}

bool ControllerReplayResult::reproduced(double tolerance) const {
  return commands.maxAbs() <= tolerance && layerMismatches == 0 && maxAbsOutputV <= tolerance &&
         maxAbsOutputOmega <= tolerance && maxAbsOutputPan <= tolerance &&
         maxAbsOutputTilt <= tolerance;
}

void ControllerOutputs::add(recording::TelemetryLine line) {
  std::lock_guard lock(mutex_);
  lines_.push_back(std::move(line));
}

std::vector<recording::TelemetryLine> ControllerOutputs::snapshot() const {
  std::lock_guard lock(mutex_);
  return lines_;
}

void collectOutputs(engine::Engine& engine, std::shared_ptr<ControllerOutputs> outputs) {
  engine.addTask(
      "replay outputs", 0ns,
      [outputs = std::move(outputs), last = -1.0](const engine::CycleContext& c) mutable {
        const auto d = c.products.get<app::NavigationDecision>(app::kNavigationProduct);
        if (!d || d->time == last) return;
        last = d->time;
        outputs->add(telemetryLine(c, *d));
      });
}

ControllerReplayResult runReplayComparison(app::ReplaySession& session) {
  auto& eng = *session.engine;
  ControllerReplayResult result;
  result.startSeconds = hardware::toSeconds(session.start);
  const auto& recorded = session.recording->telemetry();
  double lastDecision = -1.0;
  eng.addTask("replay comparison", 0ns, [&](const engine::CycleContext& c) {
    const auto d = c.products.get<app::NavigationDecision>(app::kNavigationProduct);
    if (!d || d->time == lastDecision) return;
    lastDecision = d->time;
    const auto line = telemetryLine(c, *d);
    const auto i = recording::sampleAt(recorded, line.t);
    if (!i || recorded[*i].t != line.t) return;  // no recorded step at this time
    const auto& rec = recorded[*i];
    ++result.steps;
    if (rec.source != line.source || rec.drivesPanTilt != line.drivesPanTilt)
      ++result.layerMismatches;
    result.maxAbsOutputV = std::max(result.maxAbsOutputV, std::abs(rec.twist.v - line.twist.v));
    result.maxAbsOutputOmega =
        std::max(result.maxAbsOutputOmega, std::abs(rec.twist.omega - line.twist.omega));
    if (rec.drivesPanTilt && line.drivesPanTilt) {
      result.maxAbsOutputPan = std::max(result.maxAbsOutputPan, std::abs(rec.pan - line.pan));
      result.maxAbsOutputTilt = std::max(result.maxAbsOutputTilt, std::abs(rec.tilt - line.tilt));
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  eng.start();
  eng.waitUntilStopped();
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.commands = recording::compareCommands(*session.recording, session.provider->commands());
  result.cycles = eng.report().cycles;
  result.framesReplayed = session.provider->framesDelivered();
  result.framesPerSecond = result.wallSeconds > 0 ? result.framesReplayed / result.wallSeconds : 0;
  result.stopReason = eng.report().stopReason;
  return result;
}

void addComparisonJson(const ControllerReplayResult& r, nlohmann::json& out) {
  const auto& c = r.commands;
  out["start_s"] = r.startSeconds;
  out["cycles"] = r.cycles;
  out["twist_commands_compared"] = c.twists;
  out["rates_commands_compared"] = c.rates;
  out["max_abs_diff"] = {{"v", c.maxAbsV},
                         {"omega", c.maxAbsOmega},
                         {"pan_rate", c.maxAbsPanRate},
                         {"tilt_rate", c.maxAbsTiltRate}};
  out["recorded_max_abs"] = {{"v", c.recordedMaxV},
                             {"omega", c.recordedMaxOmega},
                             {"pan_rate", c.recordedMaxPanRate},
                             {"tilt_rate", c.recordedMaxTiltRate}};
  out["controller_steps_compared"] = r.steps;
  out["layer_mismatches"] = r.layerMismatches;
  out["max_abs_output_diff"] = {{"v", r.maxAbsOutputV},
                                {"omega", r.maxAbsOutputOmega},
                                {"pan", r.maxAbsOutputPan},
                                {"tilt", r.maxAbsOutputTilt}};
  out["frames_replayed"] = r.framesReplayed;
  out["wall_s"] = r.wallSeconds;
  out["replay_fps"] = r.framesPerSecond;
  out["stop_reason"] = r.stopReason;
}

}  // namespace visnav::bench
