#include "replay_panel.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QShortcut>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "themed_icon.h"

namespace visnav::ui {

namespace {

constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};

QList<QPointF> points(const std::vector<recording::TelemetryLine>& lines) {
  QList<QPointF> p;
  p.reserve(qsizetype(lines.size()));
  for (const auto& l : lines) p.append({hardware::toSeconds(l.t), l.twist.omega});
  return p;
}

}  // namespace

ReplayPanel::ReplayPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("replayPanel");
  buildUi();
  timer_ = new QTimer(this);
  timer_->setInterval(100);
  connect(timer_, &QTimer::timeout, this, &ReplayPanel::refresh);
  updateTransport();
}

ReplayPanel::~ReplayPanel() = default;

void ReplayPanel::buildUi() {
  open_ = new QPushButton(themedIcon(":/icons/replay.svg"), tr("Open recording…"));
  open_->setObjectName("replayOpen");
  open_->setToolTip(tr("Replay a recording folder as hardware (Ctrl+O)"));
  file_ = new QLabel(tr("No recording open"));
  file_->setWordWrap(true);
  auto* openRow = new QHBoxLayout;
  openRow->addWidget(open_);
  openRow->addWidget(file_, 1);

  play_ = new QPushButton(tr("Play"));
  play_->setObjectName("replayPlay");
  step_ = new QPushButton(tr("Step"));
  step_->setObjectName("replayStep");
  step_->setToolTip(tr("One engine cycle of both controllers"));
  speedBox_ = new QComboBox;
  speedBox_->setObjectName("replaySpeed");
  for (double s : kSpeeds) speedBox_->addItem(QStringLiteral("%1×").arg(s), s);
  speedBox_->addItem(tr("lock-step"), 0.0);
  speedBox_->setCurrentIndex(2);
  speedBox_->setToolTip(
      tr("Recorded time per wall-clock time; lock-step runs as fast as the "
         "controllers compute and gives exactly the recorded cycles"));
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setObjectName("replaySeek");
  slider_->setToolTip(tr("Seek by recorded time (to the first frame at or after it)"));
  time_ = new QLabel(tr("0.00 / 0.00 s"));
  time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance("000.00 / 000.00 s"));
  auto* transport = new QHBoxLayout;
  transport->addWidget(play_);
  transport->addWidget(step_);
  transport->addWidget(speedBox_);
  transport->addWidget(slider_, 1);
  transport->addWidget(time_);

  gainsA_ = new QLabel(tr("recorded gains"));
  auto* boxA = new QGroupBox(tr("A — as recorded"));
  (new QVBoxLayout(boxA))->addWidget(gainsA_);
  for (int i = 0; i < 2; ++i) {
    auto* s = gainB_[std::size_t(i)] = new QDoubleSpinBox;
    s->setObjectName(i == 0 ? "replayGain0B" : "replayGain1B");
    s->setRange(0.0, 20.0);
    s->setDecimals(3);
    s->setSingleStep(0.1);
  }
  gainBLabel_ = {new QLabel(tr("k_y (lateral, eq. 3.1)")),
                 new QLabel(tr("k_ψ (heading, eq. 3.1)"))};
  applyB_ = new QPushButton(tr("Apply"));
  applyB_->setObjectName("replayApplyB");
  auto* boxB = new QGroupBox(tr("B — changed gains"));
  auto* fb = new QFormLayout(boxB);
  fb->addRow(gainBLabel_[0], gainB_[0]);
  fb->addRow(gainBLabel_[1], gainB_[1]);
  fb->addRow(applyB_);
  auto* controllers = new QHBoxLayout;
  controllers->addWidget(boxA, 1);
  controllers->addWidget(boxB, 1);

  chart_ = new QChart;
  chart_->setTitle(tr("Turn rate ω commanded by the controller"));
  seriesA_ = new QLineSeries;
  seriesA_->setName(tr("A (recorded gains)"));
  seriesB_ = new QLineSeries;
  seriesB_->setName(tr("B (changed gains)"));
  QPen pb(QColor(0xe6, 0x7e, 0x22));
  pb.setWidthF(2.0);
  pb.setStyle(Qt::DashLine);
  seriesB_->setPen(pb);
  QPen pa(QColor(0x1f, 0x77, 0xb4));
  pa.setWidthF(2.0);
  seriesA_->setPen(pa);
  chart_->addSeries(seriesA_);
  chart_->addSeries(seriesB_);
  xAxis_ = new QValueAxis;
  xAxis_->setTitleText(tr("recorded time (s)"));
  yAxis_ = new QValueAxis;
  yAxis_->setTitleText(tr("ω (rad/s)"));
  chart_->addAxis(xAxis_, Qt::AlignBottom);
  chart_->addAxis(yAxis_, Qt::AlignLeft);
  for (auto* s : {seriesA_, seriesB_}) {
    s->attachAxis(xAxis_);
    s->attachAxis(yAxis_);
  }
  yAxis_->setRange(-0.5, 0.5);
  auto* view = new QChartView(chart_);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(220);

  difference_ = new QLabel;
  difference_->setObjectName("replayDifference");
  message_ = new QLabel;
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b03030;");

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(openRow);
  layout->addLayout(transport);
  layout->addLayout(controllers);
  layout->addWidget(view, 1);
  layout->addWidget(difference_);
  layout->addWidget(message_);

  connect(open_, &QPushButton::clicked, this, &ReplayPanel::openDialog);
  auto* openKey = new QShortcut(QKeySequence(tr("Ctrl+O")), this);
  openKey->setContext(Qt::WindowShortcut);
  connect(openKey, &QShortcut::activated, this, &ReplayPanel::openDialog);
  connect(play_, &QPushButton::clicked, this, [this] { paused_ ? play() : pause(); });
  connect(step_, &QPushButton::clicked, this, &ReplayPanel::step);
  connect(speedBox_, &QComboBox::activated, this,
          [this](int i) { setSpeed(speedBox_->itemData(i).toDouble()); });
  connect(slider_, &QSlider::sliderPressed, this, [this] { sliderHeld_ = true; });
  connect(slider_, &QSlider::sliderReleased, this, [this] {
    sliderHeld_ = false;
    seekTo(slider_->value() / 1000.0);
  });
  connect(slider_, &QSlider::actionTriggered, this, [this](int action) {
    if (action != QAbstractSlider::SliderMove && !sliderHeld_)  // page / arrow keys
      QTimer::singleShot(0, this, [this] { seekTo(slider_->value() / 1000.0); });
  });
  connect(applyB_, &QPushButton::clicked, this,
          [this] { setGainsB(gainB_[0]->value(), gainB_[1]->value()); });
}

void ReplayPanel::setRunFactory(ReplayRunFactory factory) {
  factory_ = std::move(factory);
  updateTransport();
}

void ReplayPanel::openDialog() {
  if (!factory_) return;
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a recording folder"));
  if (!dir.isEmpty()) openRecording(dir.toStdString());
}

bool ReplayPanel::openRecording(const std::filesystem::path& folder) {
  error_.clear();
  std::unique_ptr<ReplayRun> first;
  try {
    auto rec = recording::Recording::open(folder);
    // Controller A's run first: a recording the factory refuses (another controller's) leaves
    // the open replay as it was.
    if (factory_) {
      first = factory_(request(rec->folder(), rec->start(), true));
    }
    a_.reset();
    b_.reset();
    recording_ = std::move(rec);
  } catch (const std::exception& e) {
    error_ = QString::fromUtf8(e.what());
    message_->setText(error_);
    return false;
  }
  seekTime_ = recording_->start();
  paused_ = true;
  gainsBSet_ = false;
  const double length = hardware::toSeconds(recording_->end() - recording_->start());
  slider_->setRange(0, int(std::lround(length * 1000)));
  slider_->setSingleStep(100);
  slider_->setPageStep(1000);
  file_->setText(tr("%1 — %2 s, %3 frames%4")
                     .arg(QString::fromStdString(folder.string()))
                     .arg(length, 0, 'f', 2)
                     .arg(recording_->frameCount())
                     .arg(recording_->complete() ? QString() : tr(", not closed (cut short)")));
  restartRuns(std::move(first));
  if (a_) {
    for (int i = 0; i < 2; ++i) {
      gainB_[std::size_t(i)]->setValue(a_->gain(i));
      gainBLabel_[std::size_t(i)]->setText(QString::fromStdString(a_->gainLabel(i)));
    }
  }
  return a_ != nullptr;
}

ReplayRequest ReplayPanel::request(const std::filesystem::path& folder, hardware::Time seek,
                                   bool paused) const {
  ReplayRequest r;
  r.folder = folder;
  if (speed_ > 0) r.speed = speed_;
  r.seek = seek;
  r.paused = paused;
  return r;
}

QString ReplayPanel::gainsText() const {
  return gainsA_->text();
}

void ReplayPanel::restartRuns(std::unique_ptr<ReplayRun> preparedA) {
  a_.reset();  // stops the engines before new ones start
  b_.reset();
  if (!recording_ || !factory_) return;
  ReplayRequest r = request(recording_->folder(), seekTime_, paused_);
  try {
    a_ = preparedA ? std::move(preparedA) : factory_(r);
    if (gainsBSet_) r.gains = {gainsB_[0], gainsB_[1]};
    b_ = factory_(r);
    error_.clear();
    message_->clear();
  } catch (const std::exception& e) {
    a_.reset();
    b_.reset();
    error_ = QString::fromUtf8(e.what());
    message_->setText(error_);
  }
  if (a_) {
    const auto name = [&](int i) {  // the label up to its first space: "k_y", "k1"
      return QString::fromStdString(a_->gainLabel(i)).section(' ', 0, 0);
    };
    gainsA_->setText((a_->recordedController()
                          ? tr("%1: %2 %3, %4 %5 (the recording's run)")
                          : tr("%1: %2 %3, %4 %5 (defaults: the recording ran no controller)"))
                         .arg(QString::fromStdString(a_->controller()), name(0))
                         .arg(a_->gain(0), 0, 'g', 4)
                         .arg(name(1))
                         .arg(a_->gain(1), 0, 'g', 4));
    timer_->start();
  }
  refresh();
  updateTransport();
}

void ReplayPanel::play() {
  if (!a_) return;
  if (a_->finished() && b_->finished()) {  // at the end: from the start again
    paused_ = false;
    seekTime_ = recording_->start();
    restartRuns();
    return;
  }
  paused_ = false;
  a_->clock().play();
  b_->clock().play();
  updateTransport();
}

void ReplayPanel::pause() {
  paused_ = true;
  if (a_) {
    a_->clock().pause();
    b_->clock().pause();
  }
  updateTransport();
}

void ReplayPanel::step() {
  if (!a_) return;
  if (!paused_) pause();
  a_->clock().step();
  b_->clock().step();
}

void ReplayPanel::setSpeed(double speed) {
  const bool modeChanges = (speed > 0) != (speed_ > 0);
  speed_ = speed;
  for (int i = 0; i < speedBox_->count(); ++i)
    if (speedBox_->itemData(i).toDouble() == speed) speedBox_->setCurrentIndex(i);
  if (!a_) return;
  if (modeChanges) {  // another kind of clock: restart where A is
    seekTime_ = timeNow();
    restartRuns();
  } else if (speed > 0) {
    a_->clock().setSpeed(speed);
    b_->clock().setSpeed(speed);
  }
}

void ReplayPanel::seekTo(double seconds) {
  if (!recording_) return;
  const hardware::Time target = recording_->start() + hardware::fromSeconds(seconds);
  // The first recorded frame at or after the time, over every camera.
  std::optional<hardware::Time> frame;
  for (const auto& c : recording_->manifest().cameras) {
    const auto& frames = recording_->frames(c.name);
    const auto it = std::lower_bound(frames.begin(), frames.end(), target,
                                     [](const auto& f, hardware::Time t) { return f.t < t; });
    if (it != frames.end() && (!frame || it->t < *frame)) frame = it->t;
  }
  seekTime_ = frame ? *frame : std::min(target, recording_->end());
  restartRuns();
}

void ReplayPanel::setGainsB(double gain0, double gain1) {
  gainsB_ = {gain0, gain1};
  gainsBSet_ = true;
  gainB_[0]->setValue(gain0);
  gainB_[1]->setValue(gain1);
  restartRuns();
}

hardware::Time ReplayPanel::timeNow() const {
  if (!a_) return seekTime_;
  return std::min(a_->clock().now(), recording_->end());
}

void ReplayPanel::refresh() {
  if (!recording_ || !a_) return;
  const auto la = a_->outputs(), lb = b_->outputs();
  seriesA_->replace(points(la));
  seriesB_->replace(points(lb));
  double lo = -0.1, hi = 0.1;
  for (const auto* l : {&la, &lb})
    for (const auto& x : *l) lo = std::min(lo, x.twist.omega), hi = std::max(hi, x.twist.omega);
  yAxis_->setRange(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo));
  xAxis_->setRange(hardware::toSeconds(recording_->start()),
                   std::max(hardware::toSeconds(recording_->end()),
                            hardware::toSeconds(recording_->start()) + 0.1));
  // B against A at the same recorded step; steps only one of them has reached yet (the two
  // engines run side by side, each at its own pace) are not compared.
  double dOmega = 0, dV = 0;
  std::size_t compared = 0;
  for (const auto& x : lb)
    if (const auto i = recording::sampleAt(la, x.t); i && la[*i].t == x.t) {
      dOmega = std::max(dOmega, std::abs(x.twist.omega - la[*i].twist.omega));
      dV = std::max(dV, std::abs(x.twist.v - la[*i].twist.v));
      ++compared;
    }
  difference_->setText(tr("%1 steps compared · max |ω_B − ω_A| %2 rad/s · max |v_B − v_A| %3 m/s")
                           .arg(compared)
                           .arg(dOmega, 0, 'g', 3)
                           .arg(dV, 0, 'g', 3));
  const auto now = timeNow();
  if (!sliderHeld_) {
    slider_->blockSignals(true);
    slider_->setValue(int(std::lround(hardware::toSeconds(now - recording_->start()) * 1000)));
    slider_->blockSignals(false);
  }
  time_->setText(tr("%1 / %2 s")
                     .arg(hardware::toSeconds(now - recording_->start()), 0, 'f', 2)
                     .arg(hardware::toSeconds(recording_->end() - recording_->start()), 0, 'f', 2));
  if (const auto why = a_->stopReason(); !why.empty())
    message_->setText(tr("Stopped: %1").arg(QString::fromStdString(why)));
  if (a_->finished() && b_->finished()) {
    timer_->stop();
    if (!paused_) {
      paused_ = true;
      updateTransport();
    }
  }
}

void ReplayPanel::updateTransport() {
  const bool have = a_ != nullptr;
  open_->setEnabled(factory_ != nullptr);
  for (QWidget* w : {static_cast<QWidget*>(play_), static_cast<QWidget*>(step_),
                     static_cast<QWidget*>(slider_), static_cast<QWidget*>(applyB_)})
    w->setEnabled(have);
  play_->setText(paused_ ? tr("Play") : tr("Pause"));
}

}  // namespace visnav::ui
