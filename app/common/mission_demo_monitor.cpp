#include "mission_demo_monitor.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>

#include "behaviour_task.h"
#include "perception_task.h"

namespace visnav::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

}  // namespace

MissionDemoMonitor::MissionDemoMonitor(engine::Engine& eng, ScriptedDrive& approach,
                                       const sim::SimulatorOracle& oracle, MissionTask& mission,
                                       std::int64_t goal, std::function<void()> launch,
                                       MissionDemoMonitorOptions options)
    : eng_(eng),
      drive_(approach),
      oracle_(oracle),
      mission_(mission),
      goal_(goal),
      launch_(std::move(launch)),
      options_(options) {}

void MissionDemoMonitor::operator()(const engine::CycleContext& c) {
  if (phase_ == Phase::Finished) return;
  const double t = hardware::toSeconds(c.now);
  const bool interrupted = options_.interrupted && options_.interrupted->load();
  if (phase_ == Phase::Approach) {
    if (interrupted) {
      eng_.emergencyStop();
      eng_.post(engine::Shutdown{});
      phase_ = Phase::Finished;
      return;
    }
    approach(c, t);
    return;
  }
  if (const auto tm = eng_.telemetry()) {
    cycleMs_.push_back(tm->cycleMs);
    taskMs_.push_back(tm->taskMs);
  }
  recordDecision(c, t);
  if (interrupted) mission_.abort("interrupted (SIGINT)");
  watchMission(c, t);
}

void MissionDemoMonitor::approach(const engine::CycleContext& c, double t) {
  if (!drive_.step(c)) return;
  const auto gt = oracle_.groundTruth();
  collisions0_ = gt.collisions;
  trueDistance0_ = gt.distanceDriven;
  launch_();
  launchedAt_ = t;
  phase_ = Phase::Running;
}

void MissionDemoMonitor::recordDecision(const engine::CycleContext& c, double t) {
  const auto nav = c.products.get<NavigationDecision>(kNavigationProduct);
  if (!nav || nav->time == lastDecision_) return;
  const auto& d = nav->decision;
  const std::string winner = !d.fault.empty() ? "fault"
                             : d.winner >= 0  ? d.layers[std::size_t(d.winner)].name
                                              : "none";
  if (lastDecision_ >= 0.0) layerSeconds_[winner] += nav->time - lastDecision_;
  lastDecision_ = nav->time;
  if (t - launchedAt_ < nextTrace_) return;
  nextTrace_ = std::floor(t - launchedAt_) + 1.0;
  const auto gt = oracle_.groundTruth().pose;  // the trace only; no layer sees it
  // How much of the target's view the pan-tilt features match (homing's engagement).
  int matches = 0, referenceFeatures = 0;
  if (const auto pf = c.products.get<vision::PerceptionFrame>(kPerceptionProduct);
      pf && pf->features) {
    matches = int(pf->features->matches.size());
    if (pf->features->reference) referenceFeatures = int(pf->features->reference->size());
  }
  nlohmann::json layers = nlohmann::json::object();
  for (const auto& l : d.layers) layers[l.name] = (l.active ? "* " : "") + l.reason;
  layerTrace_.push_back({{"t", std::round((t - launchedAt_) * 10.0) / 10.0},
                         {"winner", winner},
                         {"why", d.describe()},
                         {"true_pose", {{"x", gt.x}, {"z", gt.z}, {"theta_deg", gt.theta / kDeg}}},
                         {"matches", matches},
                         {"reference_features", referenceFeatures},
                         {"layers", layers}});
  if (options_.traceLayers)
    std::cerr << "layers: t " << std::fixed << std::setprecision(1) << t - launchedAt_ << " s  (x "
              << std::setprecision(2) << gt.x << ", z " << gt.z << ", " << std::setprecision(0)
              << gt.theta / kDeg << " deg, " << matches << "/" << referenceFeatures << " matched)  "
              << d.describe() << "\n";
}

void MissionDemoMonitor::watchMission(const engine::CycleContext& c, double t) {
  if (!limitHit_ && t - launchedAt_ > options_.missionTimeLimit) {
    limitHit_ = true;
    mission_.abort("demo time limit of " + std::to_string(options_.missionTimeLimit) + " s");
  }
  status_ = c.products.get<mission::MissionStatus>(kMissionProduct);
  if (!status_) return;
  if (status_->goal == goal_) {  // progress on stderr
    for (; eventsPrinted_ < status_->events.size(); ++eventsPrinted_)
      std::cerr << "mission: " << status_->events[eventsPrinted_].line() << "\n";
  }
  // No operator in the CLI: relocalization that gave up ends the run.
  if (status_->state == mission::MissionState::AwaitingOperator && !limitHit_) {
    limitHit_ = true;
    mission_.abort("awaiting the operator after failed relocalization (none in the CLI)");
  }
  if (status_->goal == goal_ && mission::isTerminal(status_->state) &&
      !mission_.storedRuns().empty()) {
    final_ = oracle_.groundTruth();
    phase_ = Phase::Finished;
    eng_.post(engine::Shutdown{});
  }
}

void MissionDemoMonitor::addTo(nlohmann::json& out) const {
  out["layer_seconds"] = layerSeconds_;
  out["layer_trace"] = layerTrace_;
  out["cycle_ms_p95"] = percentile(cycleMs_, 0.95);
  out["cycle_ms_median"] = percentile(cycleMs_, 0.5);
  out["task_ms_p95"] = percentile(taskMs_, 0.95);
  out["task_ms_median"] = percentile(taskMs_, 0.5);
}

}  // namespace visnav::app
