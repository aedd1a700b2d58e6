#include "recorded_corridor.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "navigation_schedule.h"
#include "replay_session.h"
#include "visnav/navigation/corridor_centering.h"

namespace visnav::bench {

using nlohmann::json;
using namespace std::chrono_literals;

namespace {

constexpr const char* kController = "corridor centering";

json settingsJson(const navigation::CorridorCenteringSettings& s) {
  return {{"speed", s.speed},
          {"lateral_gain", s.lateralGain},
          {"heading_gain", s.headingGain},
          {"max_turn_rate", s.maxTurnRate},
          {"min_bearing_deg", s.minBearingDeg},
          {"max_bearing_deg", s.maxBearingDeg},
          {"min_vectors", s.minVectors},
          {"hold_cycles", s.holdCycles},
          {"min_measured_speed", s.minMeasuredSpeed},
          {"flip_sign", s.flipSign}};
}

navigation::CorridorCenteringSettings settingsFromJson(const json& j, const std::string& origin) {
  navigation::CorridorCenteringSettings s;
  try {
    s.speed = j.at("speed").get<double>();
    s.lateralGain = j.at("lateral_gain").get<double>();
    s.headingGain = j.at("heading_gain").get<double>();
    s.maxTurnRate = j.at("max_turn_rate").get<double>();
    s.minBearingDeg = j.at("min_bearing_deg").get<double>();
    s.maxBearingDeg = j.at("max_bearing_deg").get<double>();
    s.minVectors = j.at("min_vectors").get<int>();
    s.holdCycles = j.at("hold_cycles").get<int>();
    s.minMeasuredSpeed = j.at("min_measured_speed").get<double>();
    s.flipSign = j.at("flip_sign").get<bool>();
  } catch (const std::exception& e) {
    throw recording::RecordingError(origin + ": run.corridor_centering: " + e.what());
  }
  return s;
}

}  // namespace

json recordCorridorRun(const CorridorRecordOptions& o) {
  auto sc = centeringScenario(o.paths, o.offset, CenteringVariant::Centering, o.seconds);
  sc.seed = o.seed;
  sc.stopOnCollision = false;  // the recording runs its whole length
  sc.recordTo = o.folder;
  sc.recorder = o.recorder;
  if (o.interrupt)
    sc.done = [interrupt = o.interrupt, done = sc.done](double x, double z, double theta) {
      return interrupt->load() || (done && done(x, z, theta));
    };
  const json run{{"controller", kController},
                 {"scenario", "corridor centering, textured corridor, doors closed"},
                 {"offset_m", o.offset},
                 {"seconds", o.seconds},
                 {"seed", o.seed},
                 {"flow_baseline_frames", sc.flowBaselineFrames},
                 {"corridor_centering", settingsJson(sc.reactive.corridorCentering)}};
  sc.recordRun = run.dump();
  const auto r = runReactive(sc);
  if (!r.recording.error.empty())
    throw recording::RecordingError("recording failed: " + r.recording.error);
  return {{"folder", o.folder.string()},
          {"simulated_s", r.seconds},
          {"navigation_steps", r.trace.size()},
          {"final_offset_m", r.x},
          {"collided", r.collided},
          {"bytes", r.recording.bytes},
          {"frames_written", r.recording.framesWritten},
          {"frames_dropped", r.recording.framesDropped},
          {"index_lines", r.recording.lines},
          {"stop_reason", r.stopReason},
          {"interrupted", o.interrupt != nullptr && o.interrupt->load()}};
}

void ControllerOutputs::add(recording::TelemetryLine line) {
  std::lock_guard lock(mutex_);
  lines_.push_back(std::move(line));
}

std::vector<recording::TelemetryLine> ControllerOutputs::snapshot() const {
  std::lock_guard lock(mutex_);
  return lines_;
}

CorridorReplayRun openCorridorReplay(const CorridorReplayOptions& o, bool paused) {
  ReactiveScenario sc;
  app::ReplaySessionOptions ro;
  ro.folder = o.folder;
  ro.speed = o.speed;
  if (o.seekSeconds) ro.seek = hardware::fromSeconds(*o.seekSeconds);
  if (o.seekTime) ro.seek = o.seekTime;
  // Open once to read the run; openReplaySession checks the whole recording.
  const auto probe = recording::Recording::open(o.folder);
  const std::string origin = (o.folder / recording::kManifestFile).string();
  const json run = json::parse(probe->manifest().runJson);
  // A recording of another controller is refused; one that ran none (the operator window's
  // Record button while driving by hand) replays corridor centering with its default gains.
  const bool ranController = run.is_object() && run.contains("controller");
  if (ranController && run["controller"] != kController)
    throw recording::RecordingError(origin + ": run.controller is " + run["controller"].dump() +
                                    ", not \"" + kController +
                                    "\": this replay recomputes corridor centering only");
  auto cc = ranController
                ? settingsFromJson(run.value("corridor_centering", json::object()), origin)
                : navigation::CorridorCenteringSettings{};
  if (o.lateralGain) cc.lateralGain = *o.lateralGain;
  if (o.headingGain) cc.headingGain = *o.headingGain;
  if (ranController) sc.flowBaselineFrames = run.value("flow_baseline_frames", 2);
  const auto so = reactiveSessionOptions(sc);
  ro.engine = so.engine;
  ro.engine.stopAfter.reset();
  ro.engine.period = 0ns;  // the recording's
  ro.perception = so.perception;
  ro.perceptionPeriod = so.perceptionPeriod;
  ro.featurePeriod = so.featurePeriod;
  CorridorReplayRun r{app::openReplaySession(ro), std::make_shared<ControllerOutputs>(),
                      cc.lateralGain, cc.headingGain, ranController};
  if (paused) r.session.clock->pause();
  auto& eng = *r.session.engine;
  app::NavigationTaskSet set;
  set.perception = r.session.perception;
  set.addPerceptionTasks = false;
  set.arbiter = std::make_shared<navigation::SubsumptionArbiter>(
      std::vector<std::shared_ptr<navigation::Behaviour>>{
          std::make_shared<navigation::CorridorCentering>(cc)});
  app::addNavigationTasks(eng, app::NavigationSchedule{}, set);
  eng.addTask("replay outputs", 0ns,
              [outputs = r.outputs, last = -1.0](const engine::CycleContext& c) mutable {
                const auto d = c.products.get<app::NavigationDecision>(app::kNavigationProduct);
                if (!d || d->time == last) return;
                last = d->time;
                outputs->add(telemetryLine(c, *d));
              });
  return r;
}

CorridorReplayResult replayCorridorRun(const CorridorReplayOptions& o) {
  auto run = openCorridorReplay(o);
  auto& session = run.session;
  auto& eng = *session.engine;
  CorridorReplayResult result;
  result.lateralGain = run.lateralGain;
  result.headingGain = run.headingGain;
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
    if (rec.source != line.source) ++result.layerMismatches;
    result.maxAbsOutputV = std::max(result.maxAbsOutputV, std::abs(rec.twist.v - line.twist.v));
    result.maxAbsOutputOmega =
        std::max(result.maxAbsOutputOmega, std::abs(rec.twist.omega - line.twist.omega));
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

json toJson(const CorridorReplayResult& r) {
  const auto& c = r.commands;
  return {{"controller", kController},
          {"lateral_gain", r.lateralGain},
          {"heading_gain", r.headingGain},
          {"start_s", r.startSeconds},
          {"cycles", r.cycles},
          {"twist_commands_compared", c.twists},
          {"rates_commands_compared", c.rates},
          {"max_abs_diff",
           {{"v", c.maxAbsV},
            {"omega", c.maxAbsOmega},
            {"pan_rate", c.maxAbsPanRate},
            {"tilt_rate", c.maxAbsTiltRate}}},
          {"recorded_max_abs",
           {{"v", c.recordedMaxV},
            {"omega", c.recordedMaxOmega},
            {"pan_rate", c.recordedMaxPanRate},
            {"tilt_rate", c.recordedMaxTiltRate}}},
          {"controller_steps_compared", r.steps},
          {"layer_mismatches", r.layerMismatches},
          {"max_abs_output_diff", {{"v", r.maxAbsOutputV}, {"omega", r.maxAbsOutputOmega}}},
          {"frames_replayed", r.framesReplayed},
          {"wall_s", r.wallSeconds},
          {"replay_fps", r.framesPerSecond},
          {"stop_reason", r.stopReason}};
}

}  // namespace visnav::bench
