#pragma once
// The perception panel and its overlays (issue 4, "In the GUI"). The panel shows the omni
// camera's reconstructed views as in thesis fig. 3.5 — left peripheral, frontal, right
// peripheral side by side — with the ttc grid over the frontal view (fig. 3.7 b) and the
// peripheral ttc on the side views, plus a readout of feature and match counts, heading and
// stage timings, and any perception error (in red, naming the camera).
//
// It owns the overlay toggles (checkable actions, persisted in QSettings under
// "perception/v1/overlay/..."): keypoints, matches against the reference view, flow vectors and
// the ttc grid, drawn on the pan-tilt camera panel and on the views. Perception runs in the
// engine only while needed: the panel requires it ("gui") while it is visible or an overlay of
// the pan-tilt camera is on. The settings page (PerceptionSettingsPage) applies live.

#include <QWidget>
#include <memory>

#include "telemetry_ptr.h"

class QAction;
class QDialog;
class QLabel;
class QMenu;
class QSettings;
class QToolBar;

namespace visnav::app {
class PerceptionControl;
}

namespace visnav::ui {

class CameraPanel;
class ImageView;
class PerceptionSettingsPage;

class PerceptionPanel : public QWidget {
  Q_OBJECT
 public:
  /// `control` may be null (no perception task in this session): the panel says so.
  PerceptionPanel(std::shared_ptr<app::PerceptionControl> control, QSettings& settings,
                  CameraPanel* panTiltCamera, QWidget* parent = nullptr);
  ~PerceptionPanel() override;

  QAction* keypointsAction() const { return keypoints_; }
  QAction* matchesAction() const { return matches_; }
  QAction* flowAction() const { return flow_; }
  QAction* ttcGridAction() const { return ttcGrid_; }
  QAction* referenceAction() const { return reference_; }
  QAction* settingsAction() const { return settingsAction_; }
  /// The overlay toggles, reference and settings actions, for the window's Perception menu.
  void populateMenu(QMenu* menu) const;

  ImageView& frontalView() const { return *frontal_; }
  ImageView& leftView() const { return *left_; }
  ImageView& rightView() const { return *right_; }
  /// The settings page (created on first use of settingsAction).
  PerceptionSettingsPage* settingsPage();
  QString readout() const;
  QString errorText() const;
  /// Whether the panel currently asks the engine for perception.
  bool perceptionRequired() const { return required_; }

 public slots:
  void showTelemetry(const visnav::ui::TelemetryPtr& telemetry);

 protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private:
  QAction* toggle(const QString& key, const QString& text, const QString& tip, bool on);
  void updateRequirement();
  void showSettings();

  std::shared_ptr<app::PerceptionControl> control_;
  QSettings& settings_;
  CameraPanel* panTilt_;
  QToolBar* bar_;
  QAction *keypoints_, *matches_, *flow_, *ttcGrid_, *reference_, *settingsAction_;
  ImageView *left_, *frontal_, *right_;
  QLabel *status_, *error_;
  QDialog* settingsDialog_ = nullptr;
  PerceptionSettingsPage* page_ = nullptr;
  std::shared_ptr<const void> frame_;  // the PerceptionFrame shown (type-erased)
  std::uint64_t shownNumber_ = 0;
  bool required_ = false;
};

}  // namespace visnav::ui
