#pragma once
// Closed-loop runs of the reactive layers (issue 7 item 4, fig. 3.7) in the rendered simulator:
// the sim-osg plugin on a lock-step clock, a world derived from the default office world (the
// scenario moves the robot's start, and adds or moves a pillar or a wall), the perception tasks
// and the BehaviourTask on the navigation schedule (app/common/navigation_schedule.h). The
// controllers see only odometry and images; the result's ground truth (collisions, clearance,
// lateral position) comes from the SimulatorOracle and the world geometry.
// tests/navigation and `visnav-cli bench navigation --parts obstacles` share these runs.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "behaviour_task.h"
#include "session.h"
#include "visnav/navigation/layer_stacks.h"
#include "visnav/recording/recorder.h"

namespace visnav::bench {

struct ReactiveScenario {
  std::string name;
  std::filesystem::path worldFile;   ///< the default world (resources/worlds/default.json)
  std::filesystem::path textureDir;  ///< resources/textures
  std::filesystem::path workDir;     ///< where the derived world file is written
  /// Edits the default world's JSON (robot start, pillars, walls) before the run.
  std::function<void(nlohmann::json& world)> editWorld;
  std::uint64_t seed = 1;
  double seconds = 20.0;  ///< simulated time limit
  /// Ends the run early (true pose: x, z, theta) — e.g. past the pillar. May be empty.
  std::function<bool(double x, double z, double theta)> done;
  /// The layers; null = makeLayerStack(Corridor, no homing, no door passing, reactive).
  std::shared_ptr<navigation::SubsumptionArbiter> stack;
  navigation::ReactiveSettings reactive;
  int flowBaselineFrames = 2;   ///< k of the flow baseline (motion runs at 10 Hz)
  bool stopOnCollision = true;  ///< end the run at the first blocked motion
  /// Non-empty: record the run there (docs/recording.md), with `recordRun` as the manifest's
  /// "run" object and one telemetry line per navigation step.
  std::filesystem::path recordTo;
  std::string recordRun = "{}";
  recording::RecorderOptions recorder;
};

struct ReactiveSample {
  double time = 0.0;
  double x = 0.0, z = 0.0, theta = 0.0;  ///< true pose
  double clearance = 0.0;                ///< robot surface to the nearest solid, m
  std::string layer;                     ///< the winner ("" = none)
  std::string reason;
  /// The frontal ttc grid of the newest frame: "ttc*conf" per column, x = excluded; and the
  /// flow vectors in the left / right peripheral views (for diagnosis).
  std::string columns;
  int leftVectors = 0, rightVectors = 0, frontalVectors = 0;
};

struct ReactiveRun {
  bool collided = false;
  std::uint64_t collisions = 0;          ///< blocked motions (oracle)
  bool odometryCollision = false;        ///< the odometry's collision flag was ever set
  double minClearance = 1e9;             ///< m, robot surface to the nearest solid
  double seconds = 0.0;                  ///< simulated time run
  double x = 0.0, z = 0.0, theta = 0.0;  ///< final true pose
  bool safeStop = false;
  std::string stopReason;
  std::map<std::string, int> wins;      ///< navigation steps each layer held the motors
  std::vector<ReactiveSample> trace;    ///< one per navigation step
  recording::RecorderStatus recording;  ///< when recorded: bytes, frames, drops
  /// First time a layer won whose name is `layer` (-1 = never).
  double firstWin(const std::string& layer) const;
};

/// The session settings of a reactive run (engine, perception, schedule); a replay of a
/// recorded run uses the same.
app::SimSessionOptions reactiveSessionOptions(const ReactiveScenario& scenario);
/// The telemetry line of one navigation step (the winner and its command).
recording::TelemetryLine telemetryLine(const engine::CycleContext& c,
                                       const app::NavigationDecision& decision);

/// Runs the scenario; throws on a world or plugin error.
ReactiveRun runReactive(const ReactiveScenario& scenario);

/// The robot's start (true pose) in world JSON (docs/world-format.md).
void setRobotStart(nlohmann::json& world, double x, double z, double headingDeg);

}  // namespace visnav::bench
