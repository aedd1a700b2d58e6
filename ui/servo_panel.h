#pragma once
// The visual-servoing panel (issue 5, capability 7 and 4): load a servo scenario or servo to a
// taught object reference view; controller and gains; start / stop / step; live plots of the
// six feature errors (what the controller sees) and the six task-space errors (the simulator's
// ground truth); reference and current views side by side with their matches; the final numbers.
// Teaching: jog the free-flying camera in Cartesian space (buttons, Ctrl+arrow keys), capture the
// reference and its auxiliary views, store them as an object reference-view set in the map
// database, then servo to it from the scenario's displaced start. The loop runs on a worker
// thread (ServoSession).

#include <QWidget>
#include <filesystem>
#include <memory>

#include "servo_session.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSettings;
class QTableWidget;

namespace visnav::store {
class Database;
}

namespace visnav::ui {

class ServoErrorChart;
class ServoMatchView;

class ServoPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ServoPanel(QSettings& settings, QWidget* parent = nullptr);
  ~ServoPanel() override;

  /// The renderer factory (null: projected-feature camera only) and the map database for taught
  /// references (null: references are kept in memory only). Creates the worker session.
  void setEnvironment(RendererFactory factory, store::Database* database);
  /// Reads and loads a scenario file; false (message shown) when it cannot be read.
  bool loadScenarioFile(const QString& file);
  /// The scenario files offered in the combo box (resources/scenarios).
  static QStringList shippedScenarios();

  void start();
  void stop();
  void step();
  void capture();
  void displacedStart();
  /// Cartesian jog by the panel's step sizes: axis 0..2 translate x, y, z; 3..5 rotate about
  /// x, y, z; sign +1 / -1.
  void jog(int axis, int sign);

  ServoSession* session() const { return session_.get(); }
  ServoErrorChart* featureChart() const { return featureChart_; }
  ServoErrorChart* taskChart() const { return taskChart_; }
  ServoMatchView* matchView() const { return matchView_; }
  const ServoSummary& summary() const { return summary_; }
  ServoSetupPtr setup() const { return setup_; }
  QString resultText() const;
  QString sourceText() const;
  std::int64_t storedObjectSet() const { return storedObjectSet_; }
  vision::SelectionCounts lastCounts() const { return counts_; }
  QComboBox* controllerBox() const { return controller_; }
  QCheckBox* pacedBox() const { return paced_; }
  QPushButton* stopButton() const { return stopButton_; }
  /// Name of the object reference-view set the next capture stores.
  void setReferenceName(const QString& name);

 signals:
  void setupApplied();
  void frameShown(int iteration);
  void runFinished();
  void referenceStored(qint64 objectSetId);
  void errorShown(const QString& what);

 private:
  QWidget* buildControls();
  void wireShortcuts();
  void showSetup(const ServoSetupPtr& s);
  void showUpdate(const ServoUpdatePtr& u);
  void storeCapture(const ReferenceCapturePtr& c);
  void showError(const QString& what);
  bench::ServoScenario fieldsFromWidgets() const;
  void fillWidgets(const bench::ServoScenario& s);
  void updateEnabled();

  QSettings& settings_;
  std::unique_ptr<ServoSession> session_;
  store::Database* database_ = nullptr;
  bench::ServoScenario scenario_;
  bool scenarioLoaded_ = false, fillOnSetup_ = false, fieldsDirty_ = false;
  ServoSetupPtr setup_;
  ServoSummary summary_;
  std::int64_t storedObjectSet_ = 0;
  vision::SelectionCounts counts_;
  qint64 lastImageMs_ = -1000;

  QComboBox *scenarios_ = nullptr, *controller_ = nullptr, *dofs_ = nullptr, *depth_ = nullptr;
  QTableWidget* gains_ = nullptr;
  QDoubleSpinBox *ibvsGain_ = nullptr, *satLinear_ = nullptr, *satAngular_ = nullptr;
  QDoubleSpinBox *stepMm_ = nullptr, *stepDeg_ = nullptr;
  QCheckBox* paced_ = nullptr;
  QPushButton *startButton_ = nullptr, *stopButton_ = nullptr, *stepButton_ = nullptr;
  QPushButton *captureButton_ = nullptr, *displaceButton_ = nullptr;
  QLineEdit* objectName_ = nullptr;
  QLabel *source_ = nullptr, *result_ = nullptr, *teachStatus_ = nullptr, *message_ = nullptr;
  ServoMatchView* matchView_ = nullptr;
  ServoErrorChart *featureChart_ = nullptr, *taskChart_ = nullptr;
};

}  // namespace visnav::ui
