#include "mission_task.h"

#include <algorithm>
#include <cmath>
#include <iterator>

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
  commands_.push_back({[goals](mission::MissionExecutor& e) { e.launch(goals); }});
}
void MissionTask::enqueue(std::int64_t goal) {
  checkNode(goal);
  std::lock_guard lock(mutex_);
  commands_.push_back({[goal](mission::MissionExecutor& e) { e.enqueue(goal); }});
}
void MissionTask::pause() {
  std::lock_guard lock(mutex_);
  commands_.push_back({[](mission::MissionExecutor& e) { e.pause(); }});
}
void MissionTask::resume() {
  const auto t = engine_.telemetry();
  std::uint64_t notBefore = 0;
  if (t && t->safeStop && !t->emergencyStop) {
    // The confirmation clears the engine's stop (refused while the fault persists); the mission
    // resumes after a telemetry that reflects the engine's answer: the Resume is handled at the
    // latest in cycle t->cycle + 2 (the next cycle may have drained its queue already).
    engine_.post(engine::Resume{});
    notBefore = t->cycle + 2;
  }
  std::lock_guard lock(mutex_);
  commands_.push_back({[](mission::MissionExecutor& e) { e.resume(); }, notBefore});
}
void MissionTask::abort(std::string why) {
  std::lock_guard lock(mutex_);
  commands_.push_back({[why](mission::MissionExecutor& e) { e.abort(why); }});
}
void MissionTask::relocalize(std::int64_t node) {
  if (node != 0) checkNode(node);
  std::lock_guard lock(mutex_);
  commands_.push_back({[node](mission::MissionExecutor& e) { e.relocalize(node); }});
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
    // Full disk, read-only database: nothing of the failed write is kept (one transaction), and
    // the robot is kept safe: stopped until the operator confirms.
    const std::string file = recorder_->database().path().string();
    storeError_ = std::string("mission run not stored: ") + e.what();
    if (storeError_.find(file) == std::string::npos) storeError_ += " (database " + file + ")";
    engine_.post(engine::SafeStop{storeError_});
    executor_->reportFault(storeError_ + "; robot stopped");
  }
}

void MissionTask::operator()(const engine::CycleContext& c) {
  const auto telemetry = engine_.telemetry();
  const std::uint64_t telemetryCycle = telemetry ? telemetry->cycle : 0;
  std::vector<Queued> commands;
  {
    std::lock_guard lock(mutex_);
    // In order: a command waiting for the engine holds back those queued after it.
    auto due = std::find_if(commands_.begin(), commands_.end(),
                            [&](const Queued& q) { return q.notBeforeTelemetry > telemetryCycle; });
    commands.assign(std::make_move_iterator(commands_.begin()), std::make_move_iterator(due));
    commands_.erase(commands_.begin(), due);
  }
  for (auto& cmd : commands) cmd.apply(*executor_);

  mission::MissionInput in;
  in.time = hardware::toSeconds(c.now);
  in.odometry = c.odometry.pose;
  in.localization = c.products.get<navigation::LocalizationStatus>(LocalizationTask::kProductKey);
  const auto nav = c.products.get<NavigationDecision>(kNavigationProduct);
  // Only a decision of the stack handed out last counts (the BehaviourTask swaps at its next
  // step, so an older decision may still be the newest product).
  if (nav && nav->enabled && stackSince_ >= 0.0 && nav->time > stackSince_)
    in.decision = &nav->decision;
  in.odometryStamp = hardware::toSeconds(c.odometry.stamp);
  if (telemetry) {
    in.emergencyStopped = telemetry->emergencyStop;
    if (telemetry->safeStop)
      in.safeStop = telemetry->stopReason.empty() ? "safe stop" : telemetry->stopReason;
  }
  in.minTtc = minimumTimeToContact(c);

  const auto cmd = executor_->step(in);
  if (cmd.stackChanged) {
    if (cmd.stack) behaviour_->setArbiter(cmd.stack);
    stackSince_ = cmd.stack ? in.time : -1.0;
  }
  behaviour_->setEnabled(cmd.drive);
  if (drove_ && !cmd.drive) {
    // Stop now, not after the dead-man: a zero command from the mission in this cycle (posted
    // after the stack's last one, so it wins this cycle's actuation).
    engine::AutonomousMotion stop;
    stop.source = "mission: " + std::string(mission::stateName(executor_->status().state));
    engine_.post(std::move(stop));
  }
  drove_ = cmd.drive;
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
