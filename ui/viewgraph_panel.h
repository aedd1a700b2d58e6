#pragma once
// The global-servoing panel (issue 8, item 8; docs/viewgraph.md): pick a scene (globe,
// semi-cylinder, cuboid) and a switching strategy (ORVS, FCRVS, DBRVS); train the scene's cost
// model on recorded runs with a progress bar, then show the criteria's correlations (table 6.1)
// and the model's scores with and without the criteria (table 6.2); draw the reference-view
// graph (ViewGraphView); run global servoing from the scene's start with live updates, the
// switching timeline (ViewGraphTimeline) and the final numbers. The work runs on a worker thread
// (ViewGraphSession).

#include <QWidget>
#include <memory>
#include <optional>

#include "viewgraph_session.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSettings;
class QSpinBox;
class QTableWidget;

namespace visnav::ui {

class ViewGraphTimeline;
class ViewGraphView;

class ViewGraphPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ViewGraphPanel(QSettings& settings, QWidget* parent = nullptr);
  ~ViewGraphPanel() override;

  /// "globe", "cylinder" or "cuboid": loads the scene (its trained model is dropped).
  void setScene(const QString& name);
  void setStrategy(viewgraph::SwitchStrategy strategy);
  void setTrainingRuns(int runs);
  /// Real time: one iteration per 40 ms; otherwise as fast as the machine goes.
  void setPaced(bool paced);

  void train();
  void run();
  void stop();
  /// Loads `name` unless it is the scene already there, trains its cost model on the scene's
  /// training runs, then runs the chosen strategy (visnav --viewgraph NAME). The scene may be
  /// loaded already, or still loading: either way it is trained once it is there. Does nothing
  /// while a training or a run is going on.
  void trainAndRun(const QString& name);

  ViewGraphSession* session() const { return session_.get(); }
  QString sceneName() const;
  viewgraph::SwitchStrategy strategy() const;
  int trainingRuns() const;
  ViewGraphScenePtr scene() const { return scene_; }
  /// The trained model (null before training).
  ViewGraphModelPtr model() const { return model_; }
  /// The last finished run's result.
  const std::optional<bench::GlobalServoResult>& result() const { return result_; }
  /// Iteration, reference and switches of the run shown (live).
  int shownIteration() const { return iteration_; }
  int shownSwitches() const { return switches_; }
  QString resultText() const;

  QTableWidget* correlationTable() const { return correlations_; }
  QTableWidget* scoreTable() const { return scores_; }
  QProgressBar* progressBar() const { return progress_; }
  ViewGraphView* graphView() const { return graph_; }
  ViewGraphTimeline* timeline() const { return timeline_; }
  QPushButton* trainButton() const { return trainButton_; }
  QPushButton* runButton() const { return runButton_; }
  QPushButton* stopButton() const { return stopButton_; }

 signals:
  void sceneLoaded();
  void trainingFinished();
  void runUpdated(int iteration);
  void runFinished();
  void errorShown(const QString& what);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  QWidget* buildControls();
  void wireShortcuts();
  void ensureScene();
  void showScene(const ViewGraphScenePtr& scene);
  void showModel(const ViewGraphModelPtr& model);
  void showUpdate(const GlobalServoUpdatePtr& update);
  void showError(const QString& what);
  void updateEnabled();

  QSettings& settings_;
  std::unique_ptr<ViewGraphSession> session_;
  QString requestedScene_;  ///< the scene asked of the session (empty: none yet)
  ViewGraphScenePtr scene_;
  ViewGraphModelPtr model_;
  std::optional<bench::GlobalServoResult> result_;
  viewgraph::SwitchStrategy runStrategy_ = viewgraph::SwitchStrategy::Optimal;
  int iteration_ = 0, switches_ = 0;
  bool training_ = false, running_ = false;

  QComboBox *scenes_ = nullptr, *strategies_ = nullptr;
  QSpinBox* runs_ = nullptr;
  QCheckBox* paced_ = nullptr;
  QPushButton *trainButton_ = nullptr, *runButton_ = nullptr, *stopButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel *trainingStatus_ = nullptr, *runStatus_ = nullptr, *resultLabel_ = nullptr;
  QLabel* message_ = nullptr;
  QTableWidget *scores_ = nullptr, *correlations_ = nullptr;
  ViewGraphView* graph_ = nullptr;
  ViewGraphTimeline* timeline_ = nullptr;
};

}  // namespace visnav::ui
