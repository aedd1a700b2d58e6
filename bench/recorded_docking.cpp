#include "recorded_docking.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "behaviour_task.h"
#include "navigation_bench_docking_final.h"
#include "replay_session.h"
#include "visnav/navigation/docking_behaviour.h"
#include "visnav/navigation/subsumption_arbiter.h"

namespace visnav::navigation {

NLOHMANN_JSON_SERIALIZE_ENUM(DockingFusion, {{DockingFusion::Bearing, "bearing"},
                                             {DockingFusion::Thesis, "thesis"},
                                             {DockingFusion::None, "none"}})

// The recorded settings by their field names; every field is required when read back.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PlanePoint, x, y)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DockingTemplate, markers, markerRadius)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(JacobianHomingSettings, phi0, zeta, fusion, k1, kHeading,
                                   kBearing, rho0, rhoFade, eta1, eta2, vMax, omegaMax, gammaV,
                                   cameraForward, convergedError, convergedPhi, convergedSteps,
                                   maxTemplateResidual, adaptiveGain, literalRotationPrediction)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DockingMarkerSettings, maxMarkerGrey, minContrast, minRadiusPx,
                                   maxRadiusPx, minFill, maxElongation, maxCandidates,
                                   maxReprojectionPx, maxTiltDeg, maxSizeRatio)

}  // namespace visnav::navigation

namespace visnav::bench {

using nlohmann::json;
using namespace std::chrono_literals;

namespace {

json behaviourJson(const navigation::DockingBehaviourSettings& s) {
  return {{"gaze_gain", s.gazeGain},
          {"max_pan_rate", s.maxPanRate},
          {"max_tilt_rate", s.maxTiltRate},
          {"min_tilt", s.minTilt},
          {"max_tilt", s.maxTilt},
          {"lost_timeout", s.lostTimeout},
          {"search_pan", s.searchPan ? json(*s.searchPan) : json()},
          {"search_tilt", s.searchTilt ? json(*s.searchTilt) : json()},
          {"min_start_gap", s.minStartGap},
          {"back_off_gap", s.backOffGap},
          {"back_off_speed", s.backOffSpeed}};
}

navigation::DockingBehaviourSettings behaviourFromJson(const json& j) {
  navigation::DockingBehaviourSettings s;
  s.gazeGain = j.at("gaze_gain").get<double>();
  s.maxPanRate = j.at("max_pan_rate").get<double>();
  s.maxTiltRate = j.at("max_tilt_rate").get<double>();
  s.minTilt = j.at("min_tilt").get<double>();
  s.maxTilt = j.at("max_tilt").get<double>();
  s.lostTimeout = j.at("lost_timeout").get<double>();
  if (!j.at("search_pan").is_null()) s.searchPan = j["search_pan"].get<double>();
  if (!j.at("search_tilt").is_null()) s.searchTilt = j["search_tilt"].get<double>();
  // A run recorded before the back-off existed had none.
  s.minStartGap = j.value("min_start_gap", 0.0);
  s.backOffGap = j.value("back_off_gap", s.backOffGap);
  s.backOffSpeed = j.value("back_off_speed", s.backOffSpeed);
  return s;
}

}  // namespace

json recordDockingRun(const DockingRecordOptions& o) {
  const auto scene = makeDockingScene(o.worldFile);
  DockingLegOptions leg;
  leg.seed = o.seed;
  leg.back = o.back;
  leg.lateral = o.lateral;
  leg.headingDeg = o.headingDeg;
  leg.timeout = o.seconds;
  leg.workDir = o.workDir;
  leg.recordTo = o.folder;
  leg.recorder = o.recorder;
  leg.interrupt = o.interrupt;
  const json run{
      {"controller", kDockingController},
      {"scenario", "the final docking leg on the station's four markers"},
      {"world", o.worldFile.filename().string()},
      {"start", {{"back_m", o.back}, {"lateral_m", o.lateral}, {"heading_deg", o.headingDeg}}},
      {"seconds", o.seconds},
      {"seed", o.seed},
      {"template", scene.tmpl},
      {"reference", scene.reference},
      {"camera", "pantilt"},
      {"detector", navigation::DockingMarkerSettings{}},
      {"controller_settings", leg.controller},
      {"behaviour", behaviourJson(dockingBehaviourSettings(scene))}};
  leg.recordRun = run.dump();
  const auto r = runDockingLeg(scene, leg);
  if (!r.recording.error.empty())
    throw recording::RecordingError("recording failed: " + r.recording.error);
  return {{"folder", o.folder.string()},
          {"outcome", r.outcome},
          {"reason", r.reason},
          {"simulated_s", r.seconds},
          {"lateral_error_m", r.lateral},
          {"longitudinal_error_m", r.longitudinal},
          {"heading_error_deg", r.headingDeg},
          {"collisions", r.collisions},
          {"bytes", r.recording.bytes},
          {"frames_written", r.recording.framesWritten},
          {"frames_dropped", r.recording.framesDropped},
          {"index_lines", r.recording.lines},
          {"interrupted", o.interrupt != nullptr && o.interrupt->load()}};
}

bool isDockingRecording(const std::filesystem::path& folder) {
  std::ifstream in(folder / recording::kManifestFile);
  const json m = json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.is_object() || !m.contains("run") || !m["run"].is_object())
    return false;
  const auto& run = m["run"];
  return run.contains("controller") && run["controller"] == kDockingController;
}

DockingReplayRun openDockingReplay(const DockingReplayOptions& o, bool paused) {
  auto ro = replaySessionOptions(o, paused);
  ro.engine = dockingLegEngine();
  ro.engine.period = 0ns;                     // the recording's
  auto session = app::openReplaySession(ro);  // checks the whole recording
  const std::string origin = (o.folder / recording::kManifestFile).string();
  const json run = json::parse(session.recording->manifest().runJson);
  if (!run.is_object() || run.value("controller", json()) != kDockingController)
    throw recording::RecordingError(
        origin + ": run.controller is " +
        (run.is_object() ? run.value("controller", json()).dump() : std::string("missing")) +
        ", not \"" + kDockingController + "\"");
  DockingReplayRun result{{}, std::make_shared<ControllerOutputs>(), {}};
  std::shared_ptr<navigation::DockingBehaviour> docking;
  try {
    auto settings = run.at("controller_settings");
    for (const auto& [name, value] : o.set) {
      if (!settings.contains(name) || !settings[name].is_number()) {
        std::string known;
        for (const auto& [k, v] : settings.items())
          if (v.is_number()) known += (known.empty() ? "" : ", ") + k;
        throw recording::RecordingError(origin + ": run.controller_settings has no number \"" +
                                        name + "\" (known: " + known + ")");
      }
      settings[name] = value;
    }
    const auto tmpl = run.at("template").get<navigation::DockingTemplate>();
    const auto camera = run.at("camera").get<std::string>();
    const recording::CameraDescription* cam = nullptr;
    for (const auto& c : session.recording->manifest().cameras)
      if (c.name == camera) cam = &c;
    if (!cam)
      throw recording::RecordingError(origin + ": run.camera \"" + camera +
                                      "\" is not a recorded camera");
    docking = std::make_shared<navigation::DockingBehaviour>(
        navigation::DockingMarkerDetector(
            tmpl, cam->intrinsics, run.at("detector").get<navigation::DockingMarkerSettings>()),
        navigation::JacobianHomingController(tmpl,
                                             settings.get<navigation::JacobianHomingSettings>()),
        run.at("reference").get<std::array<navigation::PlanePoint, 4>>(),
        behaviourFromJson(run.at("behaviour")));
    result.controller = settings.get<navigation::JacobianHomingSettings>();
  } catch (const recording::RecordingError&) {
    throw;
  } catch (const std::exception& e) {
    throw recording::RecordingError(origin + ": run: " + e.what());
  }
  auto& eng = *session.engine;
  auto task = std::make_shared<app::BehaviourTask>(
      eng,
      std::make_shared<navigation::SubsumptionArbiter>(
          std::vector<std::shared_ptr<navigation::Behaviour>>{docking}),
      "docking");
  eng.addTask("navigation", kDockingStepPeriod,
              [task](const engine::CycleContext& c) { (*task)(c); });
  collectOutputs(eng, result.outputs);
  result.session = std::move(session);
  return result;
}

DockingReplayResult replayDockingRun(const DockingReplayOptions& o) {
  auto run = openDockingReplay(o);
  DockingReplayResult result;
  static_cast<ControllerReplayResult&>(result) = runReplayComparison(run.session);
  result.controller = run.controller;
  return result;
}

json toJson(const DockingReplayResult& r) {
  json j{{"controller", kDockingController}, {"controller_settings", r.controller}};
  addComparisonJson(r, j);
  return j;
}

}  // namespace visnav::bench
