#include "mission_task.h"

#include <cmath>

#include "perception_task.h"
#include "visnav/navigation/navigation_error.h"
#include "visnav/store/store_error.h"
#include "visnav/vision/perception_pipeline.h"

namespace visnav::app {

std::optional<double> minimumTimeToContact(const engine::CycleContext& c) {
  const auto frame = c.products.get<vision::PerceptionFrame>(kPerceptionProduct);
  if (!frame || !frame->motion || !frame->motion->omni) return std::nullopt;
  std::optional<double> best;
  for (double t : frame->motion->ttc.columnTtc)
    if (std::isfinite(t) && t > 0.0 && (!best || t < *best)) best = t;
  return best;
}

MissionTask::MissionTask(engine::Engine& engine, std::shared_ptr<BehaviourTask> behaviour,
                         std::shared_ptr<LocalizationTask> localization,
                         std::unique_ptr<mission::MissionExecutor> executor,
                         std::unique_ptr<mission::MissionRunRecorder> recorder)
    : engine_(engine),
      behaviour_(std::move(behaviour)),
      localization_(std::move(localization)),
      executor_(std::move(executor)),
      recorder_(std::move(recorder)) {
  if (!behaviour_ || !executor_)
    throw navigation::NavigationError("mission task: needs a behaviour task and an executor");
  behaviour_->setEnabled(false);  // nothing drives before a mission says so
}

void MissionTask::checkNode(std::int64_t node) const {
  if (!graph().contains(node))
    throw navigation::NavigationError("mission: node " + std::to_string(node) + " is not in map '" +
                                      graph().map().map.name + "'");
}

void MissionTask::launch(std::vector<std::int64_t> goals) {
  if (goals.empty()) throw navigation::NavigationError("mission: launch needs at least one goal");
  for (auto g : goals) checkNode(g);
  std::lock_guard lock(mutex_);
  commands_.push_back([goals](mission::MissionExecutor& e) { e.launch(goals); });
}
void MissionTask::enqueue(std::int64_t goal) {
  checkNode(goal);
  std::lock_guard lock(mutex_);
  commands_.push_back([goal](mission::MissionExecutor& e) { e.enqueue(goal); });
}
void MissionTask::pause() {
  std::lock_guard lock(mutex_);
  commands_.push_back([](mission::MissionExecutor& e) { e.pause(); });
}
void MissionTask::resume() {
  std::lock_guard lock(mutex_);
  commands_.push_back([](mission::MissionExecutor& e) { e.resume(); });
}
void MissionTask::abort(std::string why) {
  std::lock_guard lock(mutex_);
  commands_.push_back([why](mission::MissionExecutor& e) { e.abort(why); });
}
void MissionTask::acknowledgeLost(std::int64_t node) {
  if (node != 0) checkNode(node);
  std::lock_guard lock(mutex_);
  commands_.push_back([node](mission::MissionExecutor& e) { e.acknowledgeLost(node); });
}

std::vector<std::int64_t> MissionTask::storedRuns() const {
  std::lock_guard lock(mutex_);
  return storedRuns_;
}

void MissionTask::store(const mission::MissionCommand& cmd, double now) {
  if (!recorder_) return;
  // A run can start and end in the same step (no route, no stack for the first edge); a run
  // that ended as a new one started (a launch replacing a mission) began before this step.
  const bool endsNewRun = cmd.finished && cmd.runStarted && cmd.finished->startTime == now;
  auto finish = [this](const mission::FinishedRun& run) {
    recorder_->finish(runId_, run);
    std::lock_guard lock(mutex_);
    storedRuns_.push_back(runId_);
  };
  try {
    if (cmd.finished && !endsNewRun && runId_ != 0) finish(*cmd.finished);
    if (cmd.runStarted) runId_ = recorder_->begin(executor_->graph(), executor_->status().goal);
    if (endsNewRun) finish(*cmd.finished);
  } catch (const store::StoreError& e) {
    storeError_ = e.what();  // the mission goes on; the console shows why it is not stored
  }
}

void MissionTask::operator()(const engine::CycleContext& c) {
  std::vector<std::function<void(mission::MissionExecutor&)>> commands;
  {
    std::lock_guard lock(mutex_);
    commands.swap(commands_);
  }
  for (auto& cmd : commands) cmd(*executor_);

  mission::MissionInput in;
  in.time = hardware::toSeconds(c.now);
  in.odometry = c.odometry.pose;
  in.localization = c.products.get<navigation::LocalizationStatus>(LocalizationTask::kProductKey);
  const auto nav = c.products.get<NavigationDecision>(kNavigationProduct);
  // Only a decision of the stack handed out last counts (the BehaviourTask swaps at its next
  // step, so an older decision may still be the newest product).
  if (nav && nav->enabled && stackSince_ >= 0.0 && nav->time > stackSince_)
    in.decision = &nav->decision;
  if (const auto t = engine_.telemetry()) in.emergencyStopped = t->emergencyStop || t->safeStop;
  in.minTtc = minimumTimeToContact(c);

  const auto cmd = executor_->step(in);
  if (cmd.stackChanged) {
    if (cmd.stack) behaviour_->setArbiter(cmd.stack);
    stackSince_ = cmd.stack ? in.time : -1.0;
  }
  behaviour_->setEnabled(cmd.drive);
  if (cmd.relocalize && localization_) {
    if (cmd.relocalize->node == 0)
      localization_->requestRelocalizeHere();
    else
      localization_->requestRelocalizeAt(cmd.relocalize->node);
  }
  if (cmd.finished || cmd.runStarted)
    store(cmd, in.time);  // the ended run keeps its id in the status
  auto status = std::make_shared<mission::MissionStatus>(executor_->status());
  status->runId = recorder_ ? runId_ : 0;
  status->storeError = storeError_;
  c.products.put<mission::MissionStatus>(kMissionProduct, std::move(status));
}

}  // namespace visnav::app
