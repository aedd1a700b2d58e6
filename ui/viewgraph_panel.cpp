#include "viewgraph_panel.h"

#include "panel_layout.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QShortcut>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "status_colours.h"
#include "view_graph_view.h"
#include "viewgraph_timeline.h"

namespace visnav::ui {

namespace {
using viewgraph::SwitchStrategy;
const QString kSceneKey = QStringLiteral("viewgraph/v1/scene");
const QString kStrategyKey = QStringLiteral("viewgraph/v1/strategy");
const QString kPacedKey = QStringLiteral("viewgraph/v1/paced");
QString runsKey(const QString& scene) {
  return QStringLiteral("viewgraph/v1/runs/%1").arg(scene);
}

QTableWidgetItem* numberItem(double v, int decimals) {
  auto* item = new QTableWidgetItem(std::isfinite(v) ? QString::number(v, 'f', decimals)
                                                     : QStringLiteral("—"));
  item->setData(Qt::UserRole, v);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QTableWidget* table(int rows, const QStringList& columns, QWidget* parent) {
  auto* t = new QTableWidget(rows, int(columns.size()), parent);
  t->setHorizontalHeaderLabels(columns);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionMode(QAbstractItemView::NoSelection);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  t->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  return t;
}

/// A table exactly as high as its rows.
void fitHeight(QTableWidget* t) {
  int h = t->horizontalHeader()->sizeHint().height() + 2 * t->frameWidth() + 2;
  for (int r = 0; r < t->rowCount(); ++r) h += t->verticalHeader()->sectionSizeHint(r);
  t->setFixedHeight(h);
}

QString strategyName(SwitchStrategy s) {
  return QString::fromStdString(viewgraph::toString(s)).toUpper();
}
}  // namespace

ViewGraphPanel::ViewGraphPanel(QSettings& settings, QWidget* parent)
    : QWidget(parent), settings_(settings), session_(std::make_unique<ViewGraphSession>()) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  addControlsColumn(layout, buildControls(), this);

  auto* right = new QSplitter(Qt::Vertical, this);
  auto* top = new QWidget(right);
  auto* topLayout = new QVBoxLayout(top);
  topLayout->setContentsMargins(0, 0, 0, 0);
  runStatus_ = new QLabel(tr("No run yet."), top);
  runStatus_->setObjectName("viewgraphRunStatus");
  runStatus_->setWordWrap(true);
  graph_ = new ViewGraphView(top);
  topLayout->addWidget(runStatus_);
  topLayout->addWidget(graph_, 1);
  auto* bottom = new QWidget(right);
  auto* bottomLayout = new QVBoxLayout(bottom);
  bottomLayout->setContentsMargins(0, 0, 0, 0);
  timeline_ = new ViewGraphTimeline(bottom);
  resultLabel_ = new QLabel(bottom);
  resultLabel_->setObjectName("viewgraphResult");
  resultLabel_->setWordWrap(true);
  resultLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_ = new QLabel(bottom);
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: %1").arg(status::warning().name()));
  message_->hide();
  bottomLayout->addWidget(timeline_, 1);
  bottomLayout->addWidget(resultLabel_);
  bottomLayout->addWidget(message_);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 2);
  right->setSizes({600, 380});
  layout->addWidget(right, 1);

  connect(session_.get(), &ViewGraphSession::sceneReady, this, &ViewGraphPanel::showScene);
  connect(session_.get(), &ViewGraphSession::trained, this, &ViewGraphPanel::showModel);
  connect(session_.get(), &ViewGraphSession::updated, this, &ViewGraphPanel::showUpdate);
  connect(session_.get(), &ViewGraphSession::failed, this, &ViewGraphPanel::showError);
  connect(session_.get(), &ViewGraphSession::busyChanged, this, [this](bool busy) {
    if (!busy) training_ = running_ = false;
    updateEnabled();
  });
  connect(session_.get(), &ViewGraphSession::trainingProgress, this, [this](int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
    progress_->setFormat(done < total ? tr("run %v of %m") : tr("training the networks…"));
  });
  wireShortcuts();
  updateEnabled();
}

ViewGraphPanel::~ViewGraphPanel() {
  settings_.setValue(kSceneKey, sceneName());
  settings_.setValue(kStrategyKey, strategies_->currentData().toString());
  settings_.setValue(kPacedKey, paced_->isChecked());
  session_.reset();  // the worker ends before the widgets go
}

QWidget* ViewGraphPanel::buildControls() {
  auto* w = new QWidget;
  auto* v = new QVBoxLayout(w);

  auto* setup = new QGroupBox(tr("Scene and strategy"), w);
  auto* f = new QFormLayout(setup);
  scenes_ = new QComboBox(setup);
  scenes_->setObjectName("viewgraphSceneBox");
  scenes_->addItem(tr("Globe (sec. 6.4.1)"), "globe");
  scenes_->addItem(tr("Semi-cylinder (sec. 6.4.2)"), "cylinder");
  scenes_->addItem(tr("Cuboid on the arm (sec. 6.4.3)"), "cuboid");
  scenes_->setCurrentIndex(std::max(0, scenes_->findData(settings_.value(kSceneKey, "globe"))));
  scenes_->setToolTip(tr("The object and its reference views (docs/viewgraph.md)"));
  strategies_ = new QComboBox(setup);
  strategies_->setObjectName("viewgraphStrategyBox");
  strategies_->addItem(tr("ORVS (optimal, cost model)"), "orvs");
  strategies_->addItem(tr("FCRVS (fixed path, convergence)"), "fcrvs");
  strategies_->addItem(tr("DBRVS (distance, true poses)"), "dbrvs");
  strategies_->setCurrentIndex(
      std::max(0, strategies_->findData(settings_.value(kStrategyKey, "orvs"))));
  strategies_->setToolTip(tr("How the reference view is switched during the run (sec. 6.3)"));
  runs_ = new QSpinBox(setup);
  runs_->setObjectName("viewgraphRunsBox");
  runs_->setRange(10, 5000);
  runs_->setValue(150);
  runs_->setToolTip(tr("Recorded servo runs the cost model is trained on (30 % held out)"));
  paced_ = new QCheckBox(tr("Real time (40 ms per iteration)"), setup);
  paced_->setChecked(settings_.value(kPacedKey, true).toBool());
  f->addRow(tr("Scene"), scenes_);
  f->addRow(tr("Strategy"), strategies_);
  f->addRow(tr("Training runs"), runs_);
  f->addRow(paced_);
  auto* buttons = new QHBoxLayout;
  trainButton_ = new QPushButton(tr("Train"), setup);
  trainButton_->setObjectName("viewgraphTrainButton");
  trainButton_->setToolTip(tr("Record the training runs and train the cost model (Ctrl+T)"));
  runButton_ = new QPushButton(tr("Run"), setup);
  runButton_->setObjectName("viewgraphRunButton");
  runButton_->setToolTip(tr("Global servoing from the scene's start to the goal (Ctrl+Return)"));
  stopButton_ = new QPushButton(tr("Stop"), setup);
  stopButton_->setObjectName("viewgraphStopButton");
  stopButton_->setToolTip(tr("Stop the training or the run (Esc)"));
  for (auto* b : {trainButton_, runButton_, stopButton_}) buttons->addWidget(b);
  f->addRow(buttons);
  connect(trainButton_, &QPushButton::clicked, this, &ViewGraphPanel::train);
  connect(runButton_, &QPushButton::clicked, this, &ViewGraphPanel::run);
  connect(stopButton_, &QPushButton::clicked, this, &ViewGraphPanel::stop);
  connect(scenes_, &QComboBox::activated, this, [this] { setScene(sceneName()); });
  connect(runs_, &QSpinBox::valueChanged, this,
          [this](int n) { settings_.setValue(runsKey(sceneName()), n); });
  v->addWidget(setup);

  auto* model = new QGroupBox(tr("Cost model"), w);
  auto* ml = new QVBoxLayout(model);
  progress_ = new QProgressBar(model);
  progress_->setObjectName("viewgraphTrainingProgress");
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat(tr("not trained"));
  trainingStatus_ = new QLabel(tr("Train the cost model to build the view graph."), model);
  trainingStatus_->setWordWrap(true);
  scores_ = table(2, {tr("r test"), tr("RMSE train"), tr("RMSE test")}, model);
  scores_->setObjectName("viewgraphScoreTable");
  scores_->setVerticalHeaderLabels({tr("with c(I)"), tr("f(I) only")});
  scores_->setToolTip(
      tr("Table 6.2: the model with and without the criteria c(I) on the held-out runs; RMSE "
         "of the predicted iterations over the model's scale"));
  fitHeight(scores_);
  ml->addWidget(progress_);
  ml->addWidget(trainingStatus_);
  ml->addWidget(new QLabel(tr("Held-out runs (table 6.2)"), model));
  ml->addWidget(scores_);
  ml->addWidget(new QLabel(tr("Correlation with the cost (table 6.1)"), model));
  correlations_ = table(0, {tr("r")}, model);
  correlations_->setObjectName("viewgraphCorrelationTable");
  correlations_->setToolTip(
      tr("Pearson's r of each criterion with the iterations still to go, "
         "over the training runs"));
  fitHeight(correlations_);
  ml->addWidget(correlations_);
  v->addWidget(model);
  v->addStretch(1);
  return w;
}

void ViewGraphPanel::wireShortcuts() {
  const auto key = [this](const QKeySequence& k, void (ViewGraphPanel::*slot)()) {
    auto* s = new QShortcut(k, this);
    s->setContext(Qt::WidgetWithChildrenShortcut);
    connect(s, &QShortcut::activated, this, slot);
  };
  key(QKeySequence(Qt::CTRL | Qt::Key_T), &ViewGraphPanel::train);
  key(QKeySequence(Qt::CTRL | Qt::Key_Return), &ViewGraphPanel::run);
  key(QKeySequence(Qt::CTRL | Qt::Key_Enter), &ViewGraphPanel::run);
  key(QKeySequence(Qt::Key_Escape), &ViewGraphPanel::stop);
}

QString ViewGraphPanel::sceneName() const {
  return scenes_->currentData().toString();
}

SwitchStrategy ViewGraphPanel::strategy() const {
  return viewgraph::parseSwitchStrategy(strategies_->currentData().toString().toStdString());
}

int ViewGraphPanel::trainingRuns() const {
  return runs_->value();
}

void ViewGraphPanel::setScene(const QString& name) {
  const int i = scenes_->findData(name);
  if (i < 0) return showError(tr("Unknown scene '%1'.").arg(name));
  scenes_->setCurrentIndex(i);
  if (requestedScene_ == name) return;
  requestedScene_ = name;
  scene_.reset();
  model_.reset();
  result_.reset();
  graph_->setScene(nullptr);
  timeline_->clear();
  correlations_->setRowCount(0);
  fitHeight(correlations_);
  scores_->clearContents();
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat(tr("not trained"));
  trainingStatus_->setText(tr("Loading the scene…"));
  session_->loadScene(name);
  updateEnabled();
}

void ViewGraphPanel::setStrategy(SwitchStrategy s) {
  strategies_->setCurrentIndex(
      std::max(0, strategies_->findData(QString::fromStdString(viewgraph::toString(s)))));
}

void ViewGraphPanel::setTrainingRuns(int runs) {
  runs_->setValue(runs);
}

void ViewGraphPanel::setPaced(bool paced) {
  paced_->setChecked(paced);
}

void ViewGraphPanel::ensureScene() {
  if (requestedScene_.isEmpty()) setScene(sceneName());
}

void ViewGraphPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  ensureScene();  // the scene is built when the panel is first seen, not at start
}

void ViewGraphPanel::train() {
  if (training_ || running_) return;
  ensureScene();
  message_->hide();
  training_ = true;
  model_.reset();
  graph_->setModel(nullptr);
  graph_->clearRun();
  progress_->setRange(0, runs_->value());
  progress_->setValue(0);
  progress_->setFormat(tr("run %v of %m"));
  trainingStatus_->setText(tr("Recording %1 training runs…").arg(runs_->value()));
  session_->train(runs_->value());
  updateEnabled();
}

void ViewGraphPanel::trainAndRun(const QString& name) {
  if (training_ || running_) return;
  if (scenes_->findData(name) < 0) return showError(tr("Unknown scene '%1'.").arg(name));
  setScene(name);
  connect(this, &ViewGraphPanel::trainingFinished, this, &ViewGraphPanel::run,
          Qt::SingleShotConnection);
  // A scene loaded before (when the panel was first shown) does not announce itself again.
  if (scene_ && QString::fromStdString(scene_->name) == name)
    train();
  else
    connect(this, &ViewGraphPanel::sceneLoaded, this, &ViewGraphPanel::train,
            Qt::SingleShotConnection);
}

void ViewGraphPanel::run() {
  if (!model_ || running_) return;  // after a training still finishing: queued behind it
  running_ = true;
  message_->hide();
  runStrategy_ = strategy();
  result_.reset();
  iteration_ = switches_ = 0;
  timeline_->clear();
  graph_->clearRun();
  resultLabel_->clear();
  runStatus_->setText(tr("%1: starting…").arg(strategyName(runStrategy_)));
  session_->run(runStrategy_, paced_->isChecked());
  updateEnabled();
}

void ViewGraphPanel::stop() {
  session_->stop();
}

void ViewGraphPanel::showScene(const ViewGraphScenePtr& s) {
  if (QString::fromStdString(s->name) != requestedScene_) return;  // superseded
  scene_ = s;
  graph_->setScene(s);
  runs_->setValue(settings_.value(runsKey(requestedScene_), s->trainingRuns).toInt());
  trainingStatus_->setText(
      tr("%1 reference views. Train the cost model to build the view graph.").arg(s->views.size()));
  updateEnabled();
  emit sceneLoaded();
}

void ViewGraphPanel::showModel(const ViewGraphModelPtr& m) {
  training_ = false;
  if (m->scenario != scene_) return updateEnabled();
  model_ = m;
  const auto& t = m->training;
  const auto score = [this](int row, const viewgraph::CostModelScore& s) {
    scores_->setItem(row, 0, numberItem(s.rTest, 3));
    scores_->setItem(row, 1, numberItem(s.rmseTrain, 4));
    scores_->setItem(row, 2, numberItem(s.rmseTest, 4));
  };
  score(0, t.scoreWith);
  score(1, t.scoreWithout);
  correlations_->setRowCount(int(t.correlations.size()));
  QStringList names;
  for (int i = 0; i < int(t.correlations.size()); ++i) {
    names << QString::fromStdString(t.correlations[std::size_t(i)].name);
    correlations_->setItem(i, 0, numberItem(t.correlations[std::size_t(i)].r, 2));
  }
  correlations_->setVerticalHeaderLabels(names);
  fitHeight(correlations_);
  const auto& plan = m->plan;
  trainingStatus_->setText(
      tr("%1 of %2 runs converged, %3 samples (%4 / %5 runs train / test), %6 s. Graph: %7 "
         "views, %8 edges, %9 of them reach the goal.")
          .arg(t.stats.converged)
          .arg(t.stats.runs)
          .arg(t.stats.samples)
          .arg(t.split.trainRuns)
          .arg(t.split.testRuns)
          .arg(t.seconds, 0, 'f', 1)
          .arg(m->graph.size())
          .arg(m->graph.edges().size())
          .arg(std::count_if(plan.hops.begin(), plan.hops.end(), [](int h) { return h >= 0; })));
  progress_->setFormat(tr("trained on %m runs"));
  graph_->setModel(m);
  updateEnabled();
  emit trainingFinished();
}

void ViewGraphPanel::showUpdate(const GlobalServoUpdatePtr& u) {
  if (!model_) return;
  const auto& plan = model_->plan;
  const auto cost = [&plan](int v) {
    return v >= 0 && plan.reachable(v) ? plan.costToGoal[std::size_t(v)] : -1.0;
  };
  for (const auto& s : u->samples) {
    timeline_->append(s.iteration, cost(s.reference), s.switched);
    graph_->addCameraPose(s.pose);
  }
  iteration_ = u->iteration;
  switches_ = u->switches;
  graph_->setReference(u->reference);
  graph_->setCandidates(u->candidates);
  const auto& views = model_->scenario->views;
  const QString ref = u->reference >= 0
                          ? tr("%1 (cost to goal %2, %3 hops)")
                                .arg(QString::fromStdString(views[std::size_t(u->reference)].name))
                                .arg(cost(u->reference), 0, 'f', 0)
                                .arg(plan.hops[std::size_t(u->reference)])
                          : tr("none matchable");
  runStatus_->setText(tr("%1 · iteration %2 · reference %3 · %4 switches · last evaluation: %5 "
                         "candidates")
                          .arg(strategyName(u->strategy))
                          .arg(u->iteration)
                          .arg(ref)
                          .arg(u->switches)
                          .arg(u->candidates.size()));
  emit runUpdated(u->iteration);
  if (u->finished) {
    running_ = false;
    result_ = u->result;
    resultLabel_->setText(resultText());
    updateEnabled();
    emit runFinished();
  }
}

QString ViewGraphPanel::resultText() const {
  if (!result_) return {};
  const auto& r = *result_;
  QString route;
  for (const int v : r.sequence)
    route += (route.isEmpty() ? "" : " › ") +
             QString::fromStdString(model_->scenario->views[std::size_t(v)].name);
  QString text = r.converged ? tr("<b>%1 converged</b> after %2 iterations")
                                   .arg(strategyName(runStrategy_))
                                   .arg(r.iterations)
                             : tr("<b>%1 not converged</b> (%2 iterations run: %3)")
                                   .arg(strategyName(runStrategy_))
                                   .arg(r.iterationsRun)
                                   .arg(QString::fromStdString(r.failure).toHtmlEscaped());
  text += tr(" · %1 switches · %2 sparse views · residual %3 mm / %4° (oracle) · %5 ms per switch "
             "evaluation<br>route: %6")
              .arg(r.switches)
              .arg(r.sparseViews)
              .arg(r.residualMm, 0, 'f', 2)
              .arg(r.residualDeg, 0, 'f', 3)
              .arg(r.msPerSwitchEvaluation, 0, 'f', 2)
              .arg(route.toHtmlEscaped());
  return text;
}

void ViewGraphPanel::showError(const QString& what) {
  message_->setText(what);
  message_->show();
  if (training_) {
    progress_->setFormat(tr("not trained"));
    trainingStatus_->setText(tr("Training ended: %1").arg(what));
  }
  training_ = running_ = false;
  updateEnabled();
  emit errorShown(what);
}

void ViewGraphPanel::updateEnabled() {
  // Training or a run may be asked for while the scene still loads: the session queues them.
  const bool working = training_ || running_;
  trainButton_->setEnabled(!working);
  runButton_->setEnabled(!working && model_ != nullptr);
  stopButton_->setEnabled(working);
  for (QWidget* w : std::initializer_list<QWidget*>{scenes_, strategies_, runs_, paced_})
    w->setEnabled(!working);
}

}  // namespace visnav::ui
