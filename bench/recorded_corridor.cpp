#include "recorded_corridor.h"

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

CorridorReplayRun openCorridorReplay(const CorridorReplayOptions& o, bool paused) {
  ReactiveScenario sc;
  auto ro = replaySessionOptions(o, paused);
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
  auto& eng = *r.session.engine;
  app::NavigationTaskSet set;
  set.perception = r.session.perception;
  set.addPerceptionTasks = false;
  set.arbiter = std::make_shared<navigation::SubsumptionArbiter>(
      std::vector<std::shared_ptr<navigation::Behaviour>>{
          std::make_shared<navigation::CorridorCentering>(cc)});
  app::addNavigationTasks(eng, app::NavigationSchedule{}, set);
  collectOutputs(eng, r.outputs);
  return r;
}

CorridorReplayResult replayCorridorRun(const CorridorReplayOptions& o) {
  auto run = openCorridorReplay(o);
  CorridorReplayResult result;
  static_cast<ControllerReplayResult&>(result) = runReplayComparison(run.session);
  result.lateralGain = run.lateralGain;
  result.headingGain = run.headingGain;
  return result;
}

json toJson(const CorridorReplayResult& r) {
  json j{{"controller", kController},
         {"lateral_gain", r.lateralGain},
         {"heading_gain", r.headingGain}};
  addComparisonJson(r, j);
  return j;
}

}  // namespace visnav::bench
