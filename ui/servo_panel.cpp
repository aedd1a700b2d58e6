#include "servo_panel.h"

#include "panel_layout.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QShortcut>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <numbers>

#include "app_paths.h"
#include "servo_error_chart.h"
#include "servo_match_view.h"
#include "servo_reference_store.h"
#include "status_colours.h"

namespace visnav::ui {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
const QString kScenarioKey = QStringLiteral("servo/v1/scenario");
const QString kControllerKey = QStringLiteral("servo/v1/controller");
const QString kPacedKey = QStringLiteral("servo/v1/paced");
const QString kStepMmKey = QStringLiteral("servo/v1/jogStepMm");
const QString kStepDegKey = QStringLiteral("servo/v1/jogStepDeg");
const QString kObjectKey = QStringLiteral("servo/v1/objectName");
const QStringList kDofNames{"x", "y", "z", "α", "β", "γ"};
const QStringList kControllers{"moments", "ibvs", "virtual-plane"};
const QStringList kDepths{"desired", "current", "mean"};

QStringList taskNames() {
  return {"x mm", "y mm", "z mm", "θu_x deg", "θu_y deg", "θu_z deg"};
}
}  // namespace

ServoPanel::ServoPanel(QSettings& settings, QWidget* parent)
    : QWidget(parent), settings_(settings) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  addControlsColumn(layout, buildControls(), this);

  auto* right = new QSplitter(Qt::Vertical, this);
  auto* top = new QWidget(right);
  auto* topLayout = new QVBoxLayout(top);
  topLayout->setContentsMargins(0, 0, 0, 0);
  source_ = new QLabel(tr("Camera: —"), top);
  source_->setObjectName("servoSourceLabel");
  matchView_ = new ServoMatchView(top);
  result_ = new QLabel(tr("No run yet."), top);
  result_->setObjectName("servoResultLabel");
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_ = new QLabel(top);
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: %1").arg(status::warning().name()));
  message_->hide();
  topLayout->addWidget(source_);
  topLayout->addWidget(matchView_, 1);
  topLayout->addWidget(result_);
  topLayout->addWidget(message_);
  auto* charts = new QSplitter(Qt::Horizontal, right);
  featureChart_ =
      new ServoErrorChart(tr("Feature errors (controller, normalised)"), tr("error"), charts);
  taskChart_ =
      new ServoErrorChart(tr("Task-space error (simulator ground truth)"), tr("mm / deg"), charts);
  taskChart_->setSeriesNames(taskNames());
  right->setStretchFactor(0, 1);
  right->setStretchFactor(1, 1);
  layout->addWidget(right, 1);
  wireShortcuts();
  updateEnabled();
}

ServoPanel::~ServoPanel() {
  settings_.setValue(kPacedKey, paced_->isChecked());
  settings_.setValue(kStepMmKey, stepMm_->value());
  settings_.setValue(kStepDegKey, stepDeg_->value());
  settings_.setValue(kObjectKey, objectName_->text());
  settings_.setValue(kControllerKey, controller_->currentText());
}

QWidget* ServoPanel::buildControls() {
  auto* w = new QWidget;
  auto* v = new QVBoxLayout(w);

  auto* scenarioBox = new QGroupBox(tr("Scenario"), w);
  auto* sl = new QGridLayout(scenarioBox);
  scenarios_ = new QComboBox(scenarioBox);
  scenarios_->setObjectName("servoScenarioBox");
  for (const auto& f : shippedScenarios()) scenarios_->addItem(QFileInfo(f).fileName(), f);
  const QString last = settings_.value(kScenarioKey).toString();  // the last one loaded
  if (!last.isEmpty() && scenarios_->findData(last) < 0)
    scenarios_->addItem(QFileInfo(last).fileName(), last);
  scenarios_->setCurrentIndex(std::max(0, scenarios_->findData(last)));
  auto* load = new QPushButton(tr("Load"), scenarioBox);
  auto* open = new QPushButton(tr("Open…"), scenarioBox);
  sl->addWidget(scenarios_, 0, 0, 1, 2);
  sl->addWidget(load, 1, 0);
  sl->addWidget(open, 1, 1);
  connect(load, &QPushButton::clicked, this,
          [this] { loadScenarioFile(scenarios_->currentData().toString()); });
  connect(open, &QPushButton::clicked, this, [this] {
    const auto f = QFileDialog::getOpenFileName(
        this, tr("Open servo scenario"),
        QString::fromStdString((app::resourceDir() / "scenarios").string()),
        tr("Servo scenarios (*.json)"));
    if (!f.isEmpty()) loadScenarioFile(f);
  });
  v->addWidget(scenarioBox);

  auto* ctl = new QGroupBox(tr("Controller"), w);
  auto* cf = new QFormLayout(ctl);
  controller_ = new QComboBox(ctl);
  controller_->setObjectName("servoControllerBox");
  controller_->addItem(tr("Image moments (PD)"), "moments");
  controller_->addItem(tr("Classical IBVS"), "ibvs");
  controller_->addItem(tr("Virtual camera plane"), "virtual-plane");
  dofs_ = new QComboBox(ctl);
  dofs_->addItem(tr("6 DOF"), 6);
  dofs_->addItem(tr("4 DOF (x, y, z, γ)"), 4);
  depth_ = new QComboBox(ctl);
  for (const auto& d : kDepths) depth_->addItem(d, d);
  gains_ = new QTableWidget(6, 2, ctl);
  gains_->setObjectName("servoGainTable");
  gains_->setHorizontalHeaderLabels({tr("kp"), tr("kd")});
  gains_->setVerticalHeaderLabels(kDofNames);
  gains_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  gains_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  gains_->setToolTip(
      tr("Per-DOF gains of eq. 5.23 (moments) and of the virtual-plane law; "
         "x, y, z in m/s per unit normalised error, α, β, γ in 1/s"));
  int rows = gains_->horizontalHeader()->sizeHint().height() + 4;
  for (int r = 0; r < 6; ++r) {
    rows += gains_->verticalHeader()->sectionSizeHint(r);
    for (int c = 0; c < 2; ++c) gains_->setItem(r, c, new QTableWidgetItem("0"));
  }
  gains_->setFixedHeight(rows);
  const auto spin = [ctl](double lo, double hi, double step, int decimals, const QString& suffix) {
    auto* s = new QDoubleSpinBox(ctl);
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    return s;
  };
  ibvsGain_ = spin(0.0, 100.0, 0.1, 2, tr(" 1/s"));
  satLinear_ = spin(0.001, 10.0, 0.01, 3, tr(" m/s"));
  satAngular_ = spin(0.1, 360.0, 1.0, 1, tr(" °/s"));
  cf->addRow(tr("Law"), controller_);
  cf->addRow(tr("Moments"), dofs_);
  cf->addRow(tr("IBVS depth"), depth_);
  cf->addRow(gains_);
  cf->addRow(tr("IBVS gain"), ibvsGain_);
  cf->addRow(tr("Saturation"), satLinear_);
  cf->addRow(QString(), satAngular_);
  const auto dirty = [this] {
    fieldsDirty_ = true;
    updateEnabled();
  };
  connect(controller_, &QComboBox::currentIndexChanged, this, dirty);
  connect(dofs_, &QComboBox::currentIndexChanged, this, dirty);
  connect(depth_, &QComboBox::currentIndexChanged, this, dirty);
  connect(gains_, &QTableWidget::itemChanged, this, dirty);
  for (auto* s : {ibvsGain_, satLinear_, satAngular_})
    connect(s, &QDoubleSpinBox::valueChanged, this, dirty);
  v->addWidget(ctl);

  auto* run = new QGroupBox(tr("Run"), w);
  auto* rl = new QGridLayout(run);
  startButton_ = new QPushButton(tr("Start"), run);
  startButton_->setObjectName("servoStartButton");
  stopButton_ = new QPushButton(tr("Stop"), run);
  stopButton_->setObjectName("servoStopButton");
  stepButton_ = new QPushButton(tr("Step"), run);
  stepButton_->setObjectName("servoStepButton");
  auto* restart = new QPushButton(tr("Restart"), run);
  restart->setToolTip(tr("Forget the run (controller history, plots); the camera stays"));
  paced_ = new QCheckBox(tr("Real time (one iteration per Δt = 40 ms)"), run);
  paced_->setChecked(settings_.value(kPacedKey, true).toBool());
  rl->addWidget(startButton_, 0, 0);
  rl->addWidget(stopButton_, 0, 1);
  rl->addWidget(stepButton_, 1, 0);
  rl->addWidget(restart, 1, 1);
  rl->addWidget(paced_, 2, 0, 1, 2);
  connect(startButton_, &QPushButton::clicked, this, &ServoPanel::start);
  connect(stopButton_, &QPushButton::clicked, this, &ServoPanel::stop);
  connect(stepButton_, &QPushButton::clicked, this, &ServoPanel::step);
  connect(restart, &QPushButton::clicked, this, [this] {
    if (session_) session_->restart();
  });
  v->addWidget(run);

  auto* teach = new QGroupBox(tr("Teach an object reference view"), w);
  auto* tl = new QGridLayout(teach);
  stepMm_ = spin(0.1, 200.0, 1.0, 1, tr(" mm"));
  stepMm_->setValue(settings_.value(kStepMmKey, 10.0).toDouble());
  stepDeg_ = spin(0.1, 45.0, 0.5, 1, tr(" °"));
  stepDeg_->setValue(settings_.value(kStepDegKey, 2.0).toDouble());
  tl->addWidget(new QLabel(tr("Step"), teach), 0, 0);
  tl->addWidget(stepMm_, 0, 1, 1, 2);
  tl->addWidget(stepDeg_, 0, 3, 1, 2);
  const QStringList axisNames{"x", "y", "z", "Rx", "Ry", "Rz"};
  for (int axis = 0; axis < 6; ++axis) {
    for (int sign : {-1, 1}) {
      auto* b = new QPushButton(axisNames[axis] + (sign > 0 ? "+" : "−"), teach);
      b->setObjectName(
          QStringLiteral("servoJog%1%2").arg(axisNames[axis], sign > 0 ? "Plus" : "Minus"));
      b->setToolTip(
          axis < 3
              ? tr("Translate the camera along its %1 axis").arg(axisNames[axis])
              : tr("Rotate the camera about its %1 axis").arg(axisNames[axis].mid(1).toLower()));
      b->setAutoRepeat(true);
      connect(b, &QPushButton::clicked, this, [this, axis, sign] { jog(axis, sign); });
      tl->addWidget(b, 1 + axis % 3, (axis / 3) * 2 + (sign > 0 ? 1 : 0) + (axis / 3));
    }
  }
  objectName_ = new QLineEdit(settings_.value(kObjectKey, tr("poster")).toString(), teach);
  objectName_->setObjectName("servoObjectName");
  captureButton_ = new QPushButton(tr("Capture reference"), teach);
  captureButton_->setObjectName("servoCaptureButton");
  captureButton_->setToolTip(
      tr("The view of the camera now and four auxiliary views ±10° "
         "about it, stored as an object reference-view set"));
  displaceButton_ = new QPushButton(tr("Displaced start"), teach);
  displaceButton_->setToolTip(
      tr("Move the camera to the scenario's start displacement from the "
         "reference"));
  teachStatus_ =
      new QLabel(tr("Jog: Ctrl+arrows x/y, Ctrl+PgUp/PgDn z; with Shift rotate."), teach);
  teachStatus_->setWordWrap(true);
  tl->addWidget(new QLabel(tr("Object"), teach), 4, 0);
  tl->addWidget(objectName_, 4, 1, 1, 4);
  tl->addWidget(captureButton_, 5, 0, 1, 3);
  tl->addWidget(displaceButton_, 5, 3, 1, 2);
  tl->addWidget(teachStatus_, 6, 0, 1, 5);
  connect(captureButton_, &QPushButton::clicked, this, &ServoPanel::capture);
  connect(displaceButton_, &QPushButton::clicked, this, &ServoPanel::displacedStart);
  v->addWidget(teach);
  v->addStretch(1);
  const int c = controller_->findData(settings_.value(kControllerKey, "moments"));
  if (c >= 0) controller_->setCurrentIndex(c);
  return w;
}

void ServoPanel::wireShortcuts() {
  struct Key {
    int key;
    int axis, sign;
  };
  // camera frame: x right, y down, z forward (docs/frames.md)
  const Key keys[] = {{Qt::Key_Right, 0, 1}, {Qt::Key_Left, 0, -1},  {Qt::Key_Down, 1, 1},
                      {Qt::Key_Up, 1, -1},   {Qt::Key_PageUp, 2, 1}, {Qt::Key_PageDown, 2, -1}};
  for (const auto& k : keys) {
    auto* t = new QShortcut(QKeySequence(Qt::CTRL | k.key), this);
    t->setContext(Qt::WidgetWithChildrenShortcut);
    connect(t, &QShortcut::activated, this, [this, k] { jog(k.axis, k.sign); });
    // with Shift: rotate; Left/Right pan about y, Up/Down tilt about x, PgUp/PgDn roll about z
    const int rotAxis = k.axis == 0 ? 4 : k.axis == 1 ? 3 : 5;
    const int rotSign = k.axis == 1 ? k.sign : k.sign;
    auto* r = new QShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | k.key), this);
    r->setContext(Qt::WidgetWithChildrenShortcut);
    connect(r, &QShortcut::activated, this, [this, rotAxis, rotSign] { jog(rotAxis, rotSign); });
  }
}

QStringList ServoPanel::shippedScenarios() {
  QDir dir(QString::fromStdString((app::resourceDir() / "scenarios").string()));
  QStringList out;
  for (const auto& f : dir.entryInfoList({"*.json"}, QDir::Files, QDir::Name))
    out << f.absoluteFilePath();
  return out;
}

void ServoPanel::setEnvironment(RendererFactory factory, store::Database* database) {
  database_ = database;
  session_ = std::make_unique<ServoSession>(std::move(factory), app::resourceDir() / "textures");
  connect(session_.get(), &ServoSession::setupChanged, this, &ServoPanel::showSetup);
  connect(session_.get(), &ServoSession::updated, this, &ServoPanel::showUpdate);
  connect(session_.get(), &ServoSession::captured, this, &ServoPanel::storeCapture);
  connect(session_.get(), &ServoSession::failed, this, &ServoPanel::showError);
  connect(session_.get(), &ServoSession::runningChanged, this, [this](bool) { updateEnabled(); });
  updateEnabled();
}

bool ServoPanel::loadScenarioFile(const QString& file) {
  if (!session_) setEnvironment({}, database_);
  try {
    scenario_ = bench::loadServoScenario(file.toStdString());
  } catch (const std::exception& e) {
    showError(QString::fromUtf8(e.what()));
    return false;
  }
  settings_.setValue(kScenarioKey, file);
  if (scenarios_->findData(file) < 0) scenarios_->addItem(QFileInfo(file).fileName(), file);
  scenarios_->setCurrentIndex(scenarios_->findData(file));
  scenarioLoaded_ = true;
  fillOnSetup_ = true;
  message_->hide();
  result_->setText(tr("Loading %1…").arg(QFileInfo(file).fileName()));
  session_->load(scenario_);
  updateEnabled();
  return true;
}

void ServoPanel::fillWidgets(const bench::ServoScenario& s) {
  const QSignalBlocker b1(controller_), b2(dofs_), b3(depth_), b4(gains_), b5(ibvsGain_),
      b6(satLinear_), b7(satAngular_);
  controller_->setCurrentIndex(
      std::max(0, controller_->findData(QString::fromStdString(s.controller))));
  dofs_->setCurrentIndex(std::max(0, dofs_->findData(s.momentDofs)));
  depth_->setCurrentIndex(std::max(0, depth_->findData(QString::fromStdString(s.ibvsDepth))));
  for (int r = 0; r < 6; ++r) {
    gains_->item(r, 0)->setText(QString::number(s.gains.kp[std::size_t(r)]));
    gains_->item(r, 1)->setText(QString::number(s.gains.kd[std::size_t(r)]));
  }
  ibvsGain_->setValue(s.ibvsGain);
  satLinear_->setValue(s.limits.linear);
  satAngular_->setValue(s.limits.angular / kDeg);
  fieldsDirty_ = false;
}

bench::ServoScenario ServoPanel::fieldsFromWidgets() const {
  bench::ServoScenario f = scenario_;
  f.controller = controller_->currentData().toString().toStdString();
  f.momentDofs = dofs_->currentData().toInt();
  f.ibvsDepth = depth_->currentData().toString().toStdString();
  for (int r = 0; r < 6; ++r) {
    f.gains.kp[std::size_t(r)] = gains_->item(r, 0)->text().toDouble();
    f.gains.kd[std::size_t(r)] = gains_->item(r, 1)->text().toDouble();
  }
  f.ibvsGain = ibvsGain_->value();
  f.limits.linear = satLinear_->value();
  f.limits.angular = satAngular_->value() * kDeg;
  return f;
}

void ServoPanel::start() {
  if (!session_ || !scenarioLoaded_) return showError(tr("Load a scenario first."));
  settings_.setValue(kControllerKey, controller_->currentData());
  if (fieldsDirty_) {
    session_->configure(fieldsFromWidgets());
    fieldsDirty_ = false;
  }
  session_->start(paced_->isChecked());
}

void ServoPanel::stop() {
  if (session_) session_->stop();
}

void ServoPanel::step() {
  if (!session_ || !scenarioLoaded_) return showError(tr("Load a scenario first."));
  if (fieldsDirty_) {
    session_->configure(fieldsFromWidgets());
    fieldsDirty_ = false;
  }
  session_->step();
}

void ServoPanel::jog(int axis, int sign) {
  if (!session_ || !scenarioLoaded_) return;
  Eigen::Vector3d t = Eigen::Vector3d::Zero(), r = Eigen::Vector3d::Zero();
  if (axis < 3)
    t(axis) = sign * stepMm_->value() * 1e-3;
  else
    r(axis - 3) = sign * stepDeg_->value() * kDeg;
  session_->jog(t, r);
}

void ServoPanel::capture() {
  if (!session_ || !scenarioLoaded_) return showError(tr("Load a scenario first."));
  teachStatus_->setText(tr("Capturing the reference and 4 auxiliary views…"));
  session_->capture(10.0, 4);
}

void ServoPanel::displacedStart() {
  if (session_) session_->moveToDisplacedStart();
}

void ServoPanel::setReferenceName(const QString& name) {
  objectName_->setText(name);
}

void ServoPanel::storeCapture(const ReferenceCapturePtr& c) {
  counts_ = c->counts;
  const QString counts = tr("selection: %1 features → stage 1 %2 → stage 2 %3 (%4 auxiliary views)")
                             .arg(c->counts.candidates)
                             .arg(c->counts.afterSimilarity)
                             .arg(c->counts.afterMultiView)
                             .arg(c->counts.auxiliaryViews);
  if (!database_) {
    teachStatus_->setText(
        tr("Captured (not stored: no map database in this session); %1").arg(counts));
    session_->setReference(c);
    return;
  }
  try {
    const auto name = objectName_->text().trimmed().toStdString();
    const auto id = storeObjectReference(*database_, name, *c);
    // servo to what the database holds, read back
    auto stored = std::make_shared<ReferenceCapture>(loadObjectReference(*database_, id));
    stored->sMc = c->sMc;  // the oracle's pose, for the ground-truth plot only
    stored->counts = c->counts;
    storedObjectSet_ = id;
    teachStatus_->setText(tr("Stored object set '%1' (#%2, %3 views); %4")
                              .arg(objectName_->text().trimmed())
                              .arg(id)
                              .arg(stored->images.size())
                              .arg(counts));
    session_->setReference(stored);
    emit referenceStored(id);
  } catch (const std::exception& e) {
    showError(tr("The reference view was not stored: %1").arg(QString::fromUtf8(e.what())));
    teachStatus_->setText(counts);
  }
}

void ServoPanel::showSetup(const ServoSetupPtr& s) {
  setup_ = s;
  if (fillOnSetup_) {
    fillWidgets(s->scenario);
    fillOnSetup_ = false;
  }
  QString src = tr("Camera: %1").arg(QString::fromUtf8(toString(s->source)));
  if (!s->renderNote.empty())
    src += tr(" — not rendered: %1").arg(QString::fromStdString(s->renderNote));
  src +=
      tr(" · scenario %1 · law %2 · reference %3 features")
          .arg(QString::fromStdString(s->scenario.name), QString::fromStdString(s->controllerName))
          .arg(s->reference.features.size());
  source_->setText(src);
  QStringList names;
  for (const auto& n : s->errorNames) names << QString::fromStdString(n);
  featureChart_->setSeriesNames(names);
  taskChart_->clear();
  const auto& k = s->scenario.camera;
  matchView_->setReference(s->reference.image, s->reference.features, QSize(k.width, k.height));
  summary_ = {};
  result_->setText(tr("Ready: %1.").arg(QString::fromStdString(s->controllerName)));
  updateEnabled();
  emit setupApplied();
}

void ServoPanel::showUpdate(const ServoUpdatePtr& u) {
  const auto& f = u->frame;
  const auto& t = f.record.task;
  if (!f.preview) {
    featureChart_->append(f.record.iteration, f.record.featureErrors);
    taskChart_->append(f.record.iteration,
                       {t.translation.x() * 1e3, t.translation.y() * 1e3, t.translation.z() * 1e3,
                        t.rotation.x() / kDeg, t.rotation.y() / kDeg, t.rotation.z() / kDeg});
    summary_ = u->summary;
  }
  // images at most ~25 Hz while running fast; always the last one
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  if (f.preview || u->summary.finished || now - lastImageMs_ >= 40) {
    matchView_->setCurrent(f.image, f.current, f.matches);
    lastImageMs_ = now;
  }
  result_->setText(resultText() +
                   (f.preview ? tr(" · camera %1 mm / %2° from the reference (ground truth), %3 "
                                   "matches")
                                    .arg(t.translationNorm() * 1e3, 0, 'f', 1)
                                    .arg(t.angle() / kDeg, 0, 'f', 2)
                                    .arg(f.matches.size())
                              : tr(" · %1 matches, %2")
                                    .arg(f.record.matches)
                                    .arg(QString::fromStdString(servo::toString(f.record.state)))) +
                   tr(" · %1 ms: image %2, features %3, matching %4, law %5")
                       .arg(f.msImage + f.msFeatures + f.msMatching + f.msLaw, 0, 'f', 0)
                       .arg(f.msImage, 0, 'f', 0)
                       .arg(f.msFeatures, 0, 'f', 0)
                       .arg(f.msMatching, 0, 'f', 0)
                       .arg(f.msLaw, 0, 'f', 1));
  if (!f.preview) emit frameShown(f.record.iteration);
  if (!f.preview && u->summary.finished) {
    updateEnabled();
    emit runFinished();
  }
}

QString ServoPanel::resultText() const {
  const auto& s = summary_;
  if (s.iterationsRun == 0) return tr("No iterations yet");
  QString text =
      tr("%1 after %2 iterations: %3 · controller %4 · residual %5 mm / %6° (median of the "
         "last %7, ground truth)")
          .arg(s.finished ? tr("Finished") : tr("Running"))
          .arg(s.iterationsRun)
          .arg(s.converged ? tr("converged at iteration %1").arg(s.iterations)
                           : tr("not converged"))
          .arg(s.controllerConverged ? tr("converged at %1").arg(s.controllerIterations)
                                     : tr("not converged"))
          .arg(s.residualMm, 0, 'f', 3)
          .arg(s.residualDeg, 0, 'f', 3)
          .arg(setup_ ? setup_->scenario.episode.residualWindow : 25);
  if (!s.failure.empty()) text += " · " + QString::fromStdString(s.failure);
  return text;
}

QString ServoPanel::sourceText() const {
  return source_->text();
}

void ServoPanel::showError(const QString& what) {
  message_->setText(what);
  message_->show();
  updateEnabled();
  emit errorShown(what);
}

void ServoPanel::updateEnabled() {
  const bool ready = session_ && scenarioLoaded_;
  const bool running = session_ && session_->running();
  startButton_->setEnabled(ready && !running);
  stopButton_->setEnabled(running);
  stepButton_->setEnabled(ready && !running);
  const bool rendered = setup_ && setup_->source == ServoImageSource::Rendered;
  captureButton_->setEnabled(ready && !running && rendered);
  captureButton_->setToolTip(rendered ? tr("The view of the camera now and four auxiliary views "
                                           "±10° about it, stored as an object reference-view set")
                                      : tr("Needs the rendered camera (sim-osg)"));
  displaceButton_->setEnabled(ready && !running);
}

}  // namespace visnav::ui
