#pragma once
// Global servoing (issue 8, docs/viewgraph.md) on its own worker thread, so the window stays
// responsive: build a scene's reference views, train its cost model (bench::trainCostModel) and
// its view graph, and run one global servo episode (bench::runGlobalServo) with a per-iteration
// observer. Results come back as signals carrying immutable snapshots; Stop ends training or a
// run at its next step.

#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

#include "cost_model_training.h"
#include "global_servo_episode.h"
#include "viewgraph_scenario.h"

class QThread;

namespace visnav::ui {

using ViewGraphScenePtr = std::shared_ptr<const bench::ViewGraphScenario>;

/// A trained scene: the cost model's training (tables 6.1, 6.2), the graph and the goal plan.
struct ViewGraphModel {
  ViewGraphScenePtr scenario;
  bench::CostModelTraining training;
  viewgraph::ReferenceViewGraph graph;
  viewgraph::GoalPlan plan;
};
using ViewGraphModelPtr = std::shared_ptr<const ViewGraphModel>;

/// One iteration of a run, as the timeline and the map draw it.
struct GlobalServoSample {
  int iteration = 0;
  int reference = -1;
  bool switched = false;  ///< a switch to another view (not the first reference)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// A run so far: the iterations since the previous update, the latest evaluation, and at the
/// end the episode's result.
struct GlobalServoUpdate {
  viewgraph::SwitchStrategy strategy = viewgraph::SwitchStrategy::Optimal;
  std::vector<GlobalServoSample> samples;  ///< new since the previous update
  int iteration = 0, reference = -1, switches = 0;
  std::vector<viewgraph::SwitchCandidate> candidates;  ///< of the last switching evaluation
  int evaluationCycle = -1;
  bool finished = false;
  bench::GlobalServoResult result;  ///< when finished
};
using GlobalServoUpdatePtr = std::shared_ptr<const GlobalServoUpdate>;

class ViewGraphSession : public QObject {
  Q_OBJECT
 public:
  explicit ViewGraphSession(QObject* parent = nullptr);
  ~ViewGraphSession() override;

  /// Work queued or running on the worker.
  bool busy() const { return pending_ > 0; }

 public slots:
  /// bench::scenarioByName(name) → sceneReady.
  void loadScene(const QString& name);
  /// The cost model on `runs` recorded runs of the last loaded scene → trainingProgress, trained.
  void train(int runs);
  /// One global servo run from the scenario's start → updated (about 30 Hz, and the last one
  /// finished). Paced: one iteration per 40 ms, as the robot would move.
  void run(viewgraph::SwitchStrategy strategy, bool paced);
  /// Ends the training or the run in progress (and any queued) at its next step.
  void stop();

 signals:
  void sceneReady(const visnav::ui::ViewGraphScenePtr& scene);
  void trainingProgress(int done, int total);
  void trained(const visnav::ui::ViewGraphModelPtr& model);
  void updated(const visnav::ui::GlobalServoUpdatePtr& update);
  void failed(const QString& what);
  void busyChanged(bool busy);
  void workerIdle();  ///< one job done (private: busy())

 private:
  void post(std::function<void()> job);
  void runEpisode(const ViewGraphModel& model, viewgraph::SwitchStrategy strategy, bool paced);

  QThread* thread_ = nullptr;
  QObject* context_ = nullptr;  ///< lives on the worker thread; jobs run in its event loop
  std::shared_ptr<std::atomic<bool>> stop_;
  int pending_ = 0;
  // worker thread only
  ViewGraphScenePtr scene_;
  ViewGraphModelPtr model_;
};

}  // namespace visnav::ui

Q_DECLARE_METATYPE(visnav::ui::ViewGraphScenePtr)
Q_DECLARE_METATYPE(visnav::ui::ViewGraphModelPtr)
Q_DECLARE_METATYPE(visnav::ui::GlobalServoUpdatePtr)
