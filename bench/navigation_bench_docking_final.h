#pragma once
// Bench part "docking_final" of `visnav-cli bench navigation`: the final docking leg of the
// docking mission with homing controller (a) on the station's four markers (thesis sec. 4.4.1,
// table 4.1). From seeded starts 1 m behind the docking pose (+-0.2 m lateral, +-10 deg
// heading) the "docking" behaviour runs in the simulator (sim-osg plugin, lock-step, 10 Hz)
// until it reports Done from image errors alone; the errors are then read from the
// SimulatorOracle. The whole mission (teach, rooms, door, corridor) is the mission part.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "navigation_bench.h"
#include "visnav/engine/engine.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/docking_behaviour.h"
#include "visnav/navigation/docking_jacobian_controller.h"
#include "visnav/recording/recorder.h"
#include "visnav/sim/world.h"

namespace visnav::bench {

/// The docking station of a world and the pose the reference view is taken at.
struct DockingScene {
  sim::World world;
  navigation::DockingTemplate tmpl;
  geometry::RobotPose dockingPose;  ///< axle `standoff` m in front of the face, facing it
  double refPan = 0.0, refTilt = 0.0;
  std::array<navigation::PlanePoint, 4> reference{};  ///< rendered and detected at dockingPose
  /// Lateral (along the station's x axis) and longitudinal (along its normal) error of a pose.
  double lateral(const geometry::RobotPose& p) const;
  double longitudinal(const geometry::RobotPose& p) const;
};

/// Loads the world, renders the reference view at the docking pose and detects the template
/// in it; throws std::runtime_error naming what failed (no dock, template not found).
DockingScene makeDockingScene(const std::filesystem::path& worldFile, double standoff = 0.95);

struct DockingLegOptions {
  std::uint64_t seed = 1;
  double back = 1.0;        ///< m behind the docking pose
  double lateral = 0.0;     ///< m, along the station's x axis
  double headingDeg = 0.0;  ///< relative to the docking heading
  double timeout = 40.0;    ///< s of simulated time
  navigation::JacobianHomingSettings controller;
  /// The behaviour's settings; unset = dockingBehaviourSettings(scene).
  std::optional<navigation::DockingBehaviourSettings> behaviour;
  std::filesystem::path workDir;  ///< for the start's world file
  /// Non-empty: record the leg there (docs/recording.md), `recordRun` as the manifest's "run".
  std::filesystem::path recordTo;
  std::string recordRun = "{}";
  recording::RecorderOptions recorder;
  /// When set and true (a SIGINT handler) the leg ends at the next navigation step.
  const std::atomic<bool>* interrupt = nullptr;
};

/// The leg's engine settings (cameras at the behaviour's rate, lock-step deadlines) and the
/// behaviour's period; the replay of a recorded leg (bench/recorded_docking) runs with the same.
engine::EngineConfig dockingLegEngine();
inline constexpr std::chrono::milliseconds kDockingStepPeriod{100};

/// The docking behaviour's own settings for a scene: the head searches at the reference view's
/// pan and tilt, within the world's tilt limits.
navigation::DockingBehaviourSettings dockingBehaviourSettings(const DockingScene& scene);

struct DockingLegRun {
  std::string outcome;  ///< "docked" (Done), "failed" (Failed), "timeout"
  std::string reason;   ///< the behaviour's last reason
  double seconds = 0.0;
  double lateral = 0.0, longitudinal = 0.0, headingDeg = 0.0;  ///< true, at the end
  std::uint64_t collisions = 0;
  recording::RecorderStatus recording;  ///< when recorded: bytes, frames, drops
};

DockingLegRun runDockingLeg(const DockingScene& scene, const DockingLegOptions& options);

void runDockingFinal(const NavigationBenchOptions& options, nlohmann::json& out);
std::vector<std::string> checkDockingFinal(const nlohmann::json& out);

}  // namespace visnav::bench
