#pragma once
// The engine task that runs the mission executor (core/mission) next to the BehaviourTask and
// the LocalizationTask: each run it gathers the executor's input (odometry, the newest
// "localization" status, the running stack's "navigation" decision, the e-stop, the smallest
// ttc of the newest "perception" frame), steps the executor, and applies its command: the
// edge's layer stack goes to BehaviourTask::setArbiter, drive/stop to setEnabled, relocalize
// requests to the LocalizationTask. Runs are stored through a MissionRunRecorder (a row when a
// run starts, log + numbers + outcome when it ends; a few writes per run, never per cycle). It
// publishes the executor's MissionStatus under the task-product key "mission".
//
// Faults (docs/safety.md): the engine's safe stop (frozen camera, silent or jumping odometry,
// ...) reaches the executor with its reason, which pauses the mission (odometry faults: stop
// and relocalize). resume() is the operator's confirmation: while a safe stop is latched it
// first asks the engine to clear it (refused while the fault persists) and resumes the mission
// only once the engine has answered. A run that cannot be stored (full disk, read-only
// database) safe-stops the engine with a message naming the database.
//
//   auto mission = std::make_shared<MissionTask>(engine, behaviour, localization, executor, rec);
//   engine.addTask("mission", 100ms, [mission](const engine::CycleContext& c) { (*mission)(c); });
//   mission->launch({goal});  // any thread

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "behaviour_task.h"
#include "localization_task.h"
#include "visnav/mission/mission_executor.h"
#include "visnav/mission/mission_run_recorder.h"

namespace visnav::app {

inline constexpr const char* kMissionProduct = "mission";

class MissionTask {
 public:
  /// `localization` and `recorder` may be null (no relocalization requests / runs not stored).
  MissionTask(engine::Engine& engine, std::shared_ptr<BehaviourTask> behaviour,
              std::shared_ptr<LocalizationTask> localization,
              std::unique_ptr<mission::MissionExecutor> executor,
              std::unique_ptr<mission::MissionRunRecorder> recorder = nullptr);

  /// One step on the engine thread.
  void operator()(const engine::CycleContext& c);

  // Operator commands from any thread, applied at the next step. NavigationError for a node
  // that is not in the mission's map.
  void launch(std::vector<std::int64_t> goals);
  void enqueue(std::int64_t goal);
  void pause();
  /// The operator resumes / confirms after a fault (see above).
  void resume();
  void abort(std::string why = "operator abort");
  /// "Relocalize here" (node 0) / "relocalize at node N" (MissionExecutor::relocalize).
  void relocalize(std::int64_t node = 0);

  /// The map the executor plans on (immutable).
  const navigation::TopologicalGraph& graph() const { return executor_->graph(); }
  /// Row ids of the runs stored so far, oldest first (any thread).
  std::vector<std::int64_t> storedRuns() const;
  /// The database connection of the recorder (for reading past runs on the engine thread only;
  /// the GUI opens its own). Null without a recorder.
  mission::MissionRunRecorder* recorder() { return recorder_.get(); }

 private:
  void checkNode(std::int64_t node) const;
  void store(const mission::MissionCommand& cmd, double now);

  engine::Engine& engine_;
  std::shared_ptr<BehaviourTask> behaviour_;
  std::shared_ptr<LocalizationTask> localization_;
  std::unique_ptr<mission::MissionExecutor> executor_;
  std::unique_ptr<mission::MissionRunRecorder> recorder_;
  mutable std::mutex mutex_;
  struct Queued {
    std::function<void(mission::MissionExecutor&)> apply;
    std::uint64_t notBeforeTelemetry = 0;  ///< applied once telemetry is of this cycle or later
  };
  std::vector<Queued> commands_;
  std::vector<std::int64_t> storedRuns_;
  double stackSince_ = -1.0;  ///< clock time the current stack was handed to the BehaviourTask
  bool drove_ = false;        ///< the last step let the stack drive
  std::int64_t runId_ = 0;
  std::string storeError_;
};

/// The smallest finite, positive column ttc of a perception frame's grid (s), if any.
std::optional<double> minimumTimeToContact(const engine::CycleContext& c);

}  // namespace visnav::app
