#pragma once
// The operator window. Every panel is a dock widget added with one call, addPanel(); the
// emergency stop lives in a toolbar (never in a dock) and the stop banner with its Resume
// button spans the window under it. Geometry and dock state persist in QSettings under
// versioned keys (WindowLayoutStore); a saved state Qt refuses falls back to the default
// layout with a message in the status bar.
//
// The window never touches the engine: EngineBridge carries commands in and telemetry out.

#include <QMainWindow>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "about_dialog.h"
#include "keyboard_teleop.h"
#include "telemetry_ptr.h"
#include "window_layout_store.h"

class QAbstractButton;
class QDockWidget;
class QSettings;
class QToolBar;
class QToolButton;

namespace visnav::sim {
class RenderBackend;
}
namespace visnav::recording {
class RecordingSwitch;
}

namespace visnav::ui {

class CameraPanel;
class EngineBridge;
class EStopBanner;
class MapPanel;
class OperatorKeyFilter;
class GamepadInput;
class GamepadTeleop;
class OperatorStatusBar;
class RecordingControl;
class ReplayPanel;
class PerceptionPanel;
class SceneView3D;
class TeachPanel;
class MissionPanel;
class ServoPanel;
class ViewGraphPanel;
class TeleopPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  static constexpr int kLayoutVersion = 1;

  MainWindow(EngineBridge& bridge, std::shared_ptr<sim::RenderBackend> renderer, SessionInfo info,
             QSettings& settings, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Add a panel as a dock widget: placed in `area` by the default layout, listed in the View
  /// menu, its place saved with the layout. objectName must be unique and stable (it is the
  /// key of the saved state). With `tabWith`, the default layout puts it in a tab behind that
  /// dock.
  QDockWidget* addPanel(QWidget* panel, const QString& title, const QString& objectName,
                        Qt::DockWidgetArea area, const QString& iconResource = {},
                        QDockWidget* tabWith = nullptr);
  QDockWidget* dock(const QString& objectName) const;
  /// Put every panel back where the default layout has it, docked and visible.
  void resetLayout();

  SceneView3D* sceneView() const { return scene_; }
  CameraPanel* panTiltCamera() const { return panTiltCamera_; }
  CameraPanel* omniCamera() const { return omniCamera_; }
  TeleopPanel* teleopPanel() const { return teleop_; }
  MapPanel* mapPanel() const { return map_; }
  PerceptionPanel* perceptionPanel() const { return perception_; }
  /// The Teach panel, null when the session has no teach mode.
  TeachPanel* teachPanel() const { return teach_; }
  MissionPanel* missionPanel() const { return mission_; }
  /// Launch a mission to `nodeId` of the map shown in the map dock (as its "Go here" does).
  void launchMission(qint64 nodeId);
  /// The visual-servoing panel; app/gui gives it the renderer factory and the map database.
  ServoPanel* servoPanel() const { return servo_; }
  /// The global-servoing panel (scenes, cost model, view graph, runs).
  ViewGraphPanel* viewgraphPanel() const { return viewgraph_; }
  /// Replay a recording with two controllers (app/gui gives it the run factory).
  ReplayPanel* replayPanel() const { return replay_; }
  OperatorStatusBar* operatorStatusBar() const { return status_; }
  QAbstractButton* emergencyStopButton() const;
  QAbstractButton* resumeButton() const;
  bool stopBannerShown() const;
  KeyboardTeleop& keyboard() { return keys_; }
  EngineBridge& bridge() { return bridge_; }

  /// File > Connect to hardware… (Ctrl+Shift+H) calls `open` (app/gui shows the
  /// ConnectionDialog and switches the session); disabled until set.
  void setConnectHandler(std::function<void()> open);
  QAction* connectAction() const { return connectAction_; }
  /// Record (Ctrl+R, toolbar, File menu) through the session's switch into sub-folders of
  /// `recordings`; without it the action is absent.
  void setRecordingSwitch(std::shared_ptr<recording::RecordingSwitch> recordSwitch,
                          const std::filesystem::path& recordings);
  RecordingControl* recordingControl() const { return recording_; }

  /// Before the engine starts: let the layout settle and render the 3D view once, so its
  /// one-time set-up in the render service never delays a camera grab of the running engine.
  void warmUpRendering();
  /// Grab the window into `file` (PNG) after delayMs, then quit the application
  /// (exit code 0 when saved). For `visnav --screenshot`.
  void scheduleScreenshot(const QString& file, int delayMs);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  /// Dock toggles only: the toolbars with the e-stop and the stop banner cannot be hidden.
  QMenu* createPopupMenu() override;

 private:
  struct Panel {
    QDockWidget* dock;
    Qt::DockWidgetArea area;
    QDockWidget* tabWith = nullptr;
  };

  void buildToolBars();
  void buildPanels(std::shared_ptr<sim::RenderBackend> renderer);
  void buildMenus();
  void wireInput();
  void restoreLayout();
  void applyDefaultLayout();
  void sizeDefaultDocks();
  void showTelemetry(const TelemetryPtr& t);
  void showShortcuts();

  EngineBridge& bridge_;
  SessionInfo info_;
  QSettings& settings_;
  WindowLayoutStore layoutStore_;
  KeyboardTeleop keys_;

 public:
  GamepadInput* gamepad() const { return gamepad_; }
  GamepadTeleop* gamepadTeleop() const { return gamepadTeleop_; }

 private:
  std::unique_ptr<OperatorKeyFilter> keyFilter_;
  GamepadInput* gamepad_ = nullptr;  ///< SDL2 game controller, polled on the UI thread
  GamepadTeleop* gamepadTeleop_ = nullptr;
  std::vector<Panel> panels_;
  QMenu* viewMenu_ = nullptr;
  QToolBar *operatorBar_ = nullptr, *bannerBar_ = nullptr;
  QToolButton* estop_ = nullptr;
  EStopBanner* banner_ = nullptr;
  SceneView3D* scene_ = nullptr;
  CameraPanel *panTiltCamera_ = nullptr, *omniCamera_ = nullptr;
  TeleopPanel* teleop_ = nullptr;
  MapPanel* map_ = nullptr;
  PerceptionPanel* perception_ = nullptr;
  TeachPanel* teach_ = nullptr;
  MissionPanel* mission_ = nullptr;
  ServoPanel* servo_ = nullptr;
  ViewGraphPanel* viewgraph_ = nullptr;
  ReplayPanel* replay_ = nullptr;
  OperatorStatusBar* status_ = nullptr;
  QAction* connectAction_ = nullptr;
  QMenu* fileMenu_ = nullptr;
  RecordingControl* recording_ = nullptr;
  std::function<void()> connectHandler_;
  bool defaultSizesPending_ = false;
  bool shownOnce_ = false;
};

}  // namespace visnav::ui
