#pragma once
// Teach mode in the operator window (docs/user-guide.md, "Teaching a map"): choose or create a
// map, start teaching, then drive and capture waypoints with the button or key C (node type,
// name, and the edge from the previous waypoint: its default type follows teach::defaultEdgeType,
// the operator may pick another). The live quality of the current camera views is shown with
// its warnings BEFORE capturing; capturing a weak waypoint takes a second press of C (or the
// button) within kConfirmMs — no modal dialog, so driving and the e-stop stay at hand. The list
// shows the waypoints of the map as the database has them.
//
// The panel reads and writes maps through its own database connection (the writer thread has
// another); captures go through EngineBridge to the engine's teach task.

#include <QWidget>
#include <memory>
#include <optional>

#include "telemetry_ptr.h"
#include "visnav/store/database.h"
#include "visnav/teach/teach_status.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDialog;
class QSettings;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTableWidget;
class QTimer;

namespace visnav::ui {

class EngineBridge;
class TeachThresholdsPage;

class TeachPanel : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kConfirmMs = 5000;

  /// Requires bridge.canTeach(); opens its own connection to bridge.teachDatabasePath(). The
  /// waypoint-quality thresholds come from `settings` (TeachThresholdsPage) and go to the
  /// engine at once.
  TeachPanel(EngineBridge& bridge, QSettings& settings, QWidget* parent = nullptr);
  ~TeachPanel() override;

  /// "Capture waypoint" with shortcut C; MainWindow puts it into its Teach menu.
  QAction* captureAction() const { return capture_; }
  QComboBox* mapBox() const { return maps_; }
  QLineEdit* newMapName() const { return newMapName_; }
  QPushButton* createMapButton() const { return createMap_; }
  QPushButton* startButton() const { return start_; }
  QComboBox* nodeTypeBox() const { return nodeType_; }
  QComboBox* edgeTypeBox() const { return edgeType_; }
  QLineEdit* nameEdit() const { return name_; }
  QCheckBox* confirmWeakBox() const { return confirmWeak_; }
  QListWidget* waypointList() const { return list_; }
  QLabel* warningLabel() const { return warning_; }
  QLabel* resultLabel() const { return result_; }
  /// The map being taught (0: not teaching).
  std::int64_t teachingMap() const { return teachingMap_; }
  /// A weak waypoint waits for the confirming second press.
  bool awaitingConfirmation() const;
  /// The thresholds page (created on first use; "Thresholds…" shows it in a dialog).
  TeachThresholdsPage* thresholdsPage();
  void showThresholds();

 public slots:
  void showTelemetry(const visnav::ui::TelemetryPtr& telemetry);
  /// The button / key C: capture now, or ask for confirmation first when the view is weak.
  void requestCapture();

 signals:
  /// A waypoint was committed to the database (the map view reloads to show it).
  void waypointCaptured(qint64 mapId, qint64 nodeId);

 private:
  QWidget* buildMapBox();
  QWidget* buildCaptureBox();
  QWidget* buildQualityBox();
  void reloadMaps(std::int64_t select = 0);
  void reloadWaypoints();
  void createMap();
  void toggleTeaching();
  void showQuality(const teach::TeachStatus& status);
  void updateEdgeDefault();
  void clearConfirmation();

  EngineBridge& bridge_;
  QSettings& settings_;
  QDialog* thresholdsDialog_ = nullptr;
  TeachThresholdsPage* thresholdsPage_ = nullptr;
  std::optional<store::Database> db_;
  QString dbError_;
  QComboBox *maps_ = nullptr, *continueFrom_ = nullptr, *nodeType_ = nullptr, *edgeType_ = nullptr;
  QLineEdit *newMapName_ = nullptr, *name_ = nullptr;
  QPushButton *createMap_ = nullptr, *start_ = nullptr, *captureButton_ = nullptr;
  QCheckBox* confirmWeak_ = nullptr;
  QAction* capture_ = nullptr;
  QTableWidget* quality_ = nullptr;
  QLabel *state_ = nullptr, *warning_ = nullptr, *result_ = nullptr;
  QListWidget* list_ = nullptr;
  QTimer* confirmTimer_ = nullptr;  ///< runs while a weak capture waits for its confirmation

  std::int64_t teachingMap_ = 0;
  std::optional<teach::TeachStatus> status_;
  std::uint64_t lastOutcomeShown_ = 0;
  QString outcomeText_;
  bool outcomeOk_ = true, showingPending_ = false;
};

}  // namespace visnav::ui
