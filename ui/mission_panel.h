#pragma once
// The mission console (issue 7): pick a goal or a queue of goals on the map ("Go here" /
// "Add to goal queue" in the map's context menu), launch; live: the state, current edge and its
// behaviour set, route and edge progress, ETA, the subsumption view (the running stack's layers
// from the "navigation" product: the winner lit green, other claiming layers amber), the ttc grid
// (perception_overlays), the run log; pause / resume / abort with shortcuts (F6 / F7 / F8, F5
// launches); past runs of the map with their numbers from the store. The e-stop stays in the
// operator tool bar. Missions run in the engine through app::MissionHost. Mobile manipulation
// (simulation): "Teach products here" stores the workcell's products where the robot stands, and
// "After arriving, align the gripper with" runs that step when the mission ends Done
// (gripper_step.h); its result goes to the run log and the run's Gripper column.

#include <QColor>
#include <QString>
#include <QWidget>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telemetry_ptr.h"
#include "visnav/geometry/robot_pose.h"

class QAction;
class QComboBox;
class QLabel;
class QListWidget;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace visnav::app {
class MissionHost;
}
namespace visnav::mission {
struct MissionStatus;
}

namespace visnav::ui {

class GripperStep;
class TtcMiniView;

class MissionPanel : public QWidget {
  Q_OBJECT

 public:
  /// `mapProvider` returns the database and map the operator has open in the map dock.
  MissionPanel(std::shared_ptr<app::MissionHost> host, QWidget* parent = nullptr);
  ~MissionPanel() override;

  /// The map missions run on: installs a mission setup for it when it differs from the current.
  /// False with the reason in the log when the map cannot be loaded.
  bool useMap(const std::filesystem::path& database, std::int64_t mapId);
  std::int64_t mapId() const { return mapId_; }
  /// The map shown in the map dock: its past runs (no mission setup is installed yet).
  void showMap(const std::filesystem::path& database, std::int64_t mapId);
  /// The host already runs a setup for this map (e.g. with a factory wired elsewhere): show it
  /// and its past runs without installing anything.
  void attachInstalled(const std::filesystem::path& database, std::int64_t mapId);

  void addGoal(std::int64_t nodeId, const QString& name);
  /// The operator's "the robot is at node N": localization continues from N (the map's context
  /// menu). A mission waiting for the operator after LOST goes on from there.
  void relocalizeAt(std::int64_t nodeId, const QString& name);
  void clearGoals();
  std::vector<std::int64_t> goals() const { return goals_; }

  QAction* launchAction() const { return launch_; }
  QAction* pauseAction() const { return pause_; }
  QAction* resumeAction() const { return resume_; }
  QAction* abortAction() const { return abort_; }
  /// "Relocalize here" (F9): forget the last node, localize globally on the next frame.
  QAction* relocalizeHereAction() const { return relocalizeHere_; }
  QLabel* stateLabel() const { return state_; }
  QProgressBar* routeProgress() const { return routeBar_; }
  QListWidget* layerList() const { return layers_; }
  QTableWidget* runsTable() const { return runs_; }
  QPlainTextEdit* runLog() const { return log_; }
  /// "After arriving, align the gripper with": "" (no step) or a product of the map's workcell.
  QComboBox* alignWithBox() const { return alignWith_; }
  /// "Teach products here" (simulation only; "Stop teaching" while it trains).
  QPushButton* teachProductsButton() const { return teachProducts_; }
  QProgressBar* gripperProgress() const { return gripperBar_; }
  GripperStep* gripperStep() const { return gripper_; }
  QList<QAction*> missionActions() const {
    return {launch_, pause_, resume_, abort_, relocalizeHere_};
  }

 public slots:
  void showTelemetry(const TelemetryPtr& t);
  void launchQueue();
  void reloadRuns();

 signals:
  /// The planned route of the running mission, for the map view (empty: none).
  void routeChanged(const std::vector<std::int64_t>& nodes);
  void message(const QString& text, int timeoutMs);

 private:
  void refreshQueue();
  void logLine(const QString& line);
  /// The align-with choices from the map's workcell, keeping the current one where possible.
  void refreshProducts();
  void refreshGripperControls();
  void paintState();  ///< the state badge: the run's state, after arriving the gripper's
  void teachProducts();
  /// After a launched mission has ended: the gripper step when it ended Done.
  void alignIfArrived(const mission::MissionStatus& st);

  std::shared_ptr<app::MissionHost> host_;
  std::filesystem::path database_;
  std::int64_t mapId_ = 0;
  std::filesystem::path installedDatabase_;
  std::int64_t installedMap_ = 0;
  std::vector<std::int64_t> goals_;
  std::vector<QString> goalNames_;
  QAction *launch_ = nullptr, *pause_ = nullptr, *resume_ = nullptr, *abort_ = nullptr,
          *relocalizeHere_ = nullptr;
  QLabel *state_ = nullptr, *edge_ = nullptr, *eta_ = nullptr;
  QProgressBar *routeBar_ = nullptr, *edgeBar_ = nullptr;
  QListWidget *queue_ = nullptr, *layers_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QTableWidget* runs_ = nullptr;
  TtcMiniView* ttc_ = nullptr;
  std::size_t eventsShown_ = 0;
  std::int64_t lastRunId_ = 0;
  std::vector<std::int64_t> lastRoute_;
  bool lastFinished_ = false;

  // Mobile manipulation.
  GripperStep* gripper_ = nullptr;
  QComboBox* alignWith_ = nullptr;
  QPushButton* teachProducts_ = nullptr;
  QProgressBar* gripperBar_ = nullptr;
  std::optional<geometry::RobotPose> truth_;  ///< simulator ground truth of the newest telemetry
  bool missionActive_ = false;
  bool teaching_ = false;
  std::string alignObject_;      ///< the step the running mission ends with ("" none)
  bool alignSawActive_ = false;  ///< the launched mission has started (not the previous end)
  QString gripperState_;         ///< shown with the finished run's state ("" none)
  QColor gripperColour_;
  QString runState_;  ///< the run's state as the state badge shows it
  QColor runColour_;
  bool runFinished_ = false;
};

}  // namespace visnav::ui
