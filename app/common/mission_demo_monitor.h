#pragma once
// The docking demo's watcher on the engine thread (mission_demo.h): drives the scripted approach
// to the start, launches the mission, records which layer holds the motors (seconds per layer
// and a row per second of clock time) and the engine's cycle times, enforces the demo's time
// limit and ends the session once the run is stored. Ground truth (the oracle) goes into the
// trace rows and the final pose only; no layer sees it.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mission_task.h"
#include "scripted_drive.h"
#include "visnav/engine/engine.h"
#include "visnav/mission/mission_status.h"
#include "visnav/sim/simulator_oracle.h"

namespace visnav::app {

struct MissionDemoMonitorOptions {
  double missionTimeLimit = 600.0;  ///< s of clock time after the launch before it aborts
  bool traceLayers = false;         ///< print the per-second trace to stderr as well
  const std::atomic<bool>* interrupted = nullptr;
};

class MissionDemoMonitor {
 public:
  /// `launch` starts the mission (perception, localization, the goal) once `approach` has
  /// driven every leg.
  MissionDemoMonitor(engine::Engine& eng, ScriptedDrive& approach,
                     const sim::SimulatorOracle& oracle, MissionTask& mission, std::int64_t goal,
                     std::function<void()> launch, MissionDemoMonitorOptions options);

  /// One engine cycle (the task "mission-demo").
  void operator()(const engine::CycleContext& c);

  bool finished() const { return phase_ == Phase::Finished; }
  /// The last mission status of the goal's run (null before the launch).
  const std::shared_ptr<const mission::MissionStatus>& status() const { return status_; }
  /// Ground truth when the run ended, and when the mission was launched.
  const sim::GroundTruth& final() const { return final_; }
  std::uint64_t collisionsAtLaunch() const { return collisions0_; }
  double distanceAtLaunch() const { return trueDistance0_; }

  /// Adds layer_seconds, layer_trace and the cycle-time percentiles to a demo result.
  void addTo(nlohmann::json& result) const;

 private:
  enum class Phase { Approach, Running, Finished };
  void approach(const engine::CycleContext& c, double t);
  void recordDecision(const engine::CycleContext& c, double t);
  void watchMission(const engine::CycleContext& c, double t);

  engine::Engine& eng_;
  ScriptedDrive& drive_;
  const sim::SimulatorOracle& oracle_;
  MissionTask& mission_;
  std::int64_t goal_;
  std::function<void()> launch_;
  MissionDemoMonitorOptions options_;

  Phase phase_ = Phase::Approach;
  double launchedAt_ = 0.0;
  std::uint64_t collisions0_ = 0;
  double trueDistance0_ = 0.0;
  sim::GroundTruth final_;
  std::shared_ptr<const mission::MissionStatus> status_;
  bool limitHit_ = false;
  std::size_t eventsPrinted_ = 0;
  std::vector<double> cycleMs_;  ///< engine work per cycle while the mission runs
  std::vector<double> taskMs_;   ///< of it, the scheduled tasks (no device reads, no rendering)
  std::map<std::string, double> layerSeconds_;  ///< from the 10 Hz decisions
  nlohmann::json layerTrace_ = nlohmann::json::array();
  double lastDecision_ = -1.0, nextTrace_ = 0.0;
};

}  // namespace visnav::app
