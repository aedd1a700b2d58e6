#include "recording_control.h"

#include <QAction>
#include <QDateTime>
#include <QLabel>

#include "status_colours.h"

namespace visnav::ui {

namespace fs = std::filesystem;

RecordingControl::RecordingControl(std::shared_ptr<recording::RecordingSwitch> recordSwitch,
                                   fs::path recordings, QObject* parent)
    : QObject(parent), switch_(std::move(recordSwitch)), recordings_(std::move(recordings)) {
  action_ = new QAction(tr("&Record"), this);
  action_->setObjectName("recordAction");
  action_->setCheckable(true);
  action_->setShortcut(QKeySequence(tr("Ctrl+R")));
  action_->setToolTip(tr("Record the running session (frames, odometry, pan-tilt, commands) to "
                         "a new folder under %1 (Ctrl+R); again to stop")
                          .arg(QString::fromStdString(recordings_.string())));
  readout_ = new QLabel;
  readout_->setObjectName("recordingReadout");
  readout_->setTextFormat(Qt::PlainText);
  readout_->setMinimumWidth(readout_->fontMetrics().horizontalAdvance(
      "● REC 9999.9 MB · 99999 frames · 999 dropped · 99:59"));
  connect(action_, &QAction::triggered, this, [this](bool on) {
    if (on && !start()) emit message(error_);
    if (!on) stop();
  });
  timer_.setInterval(250);
  connect(&timer_, &QTimer::timeout, this, &RecordingControl::refresh);
  refresh();
}

RecordingControl::~RecordingControl() {
  if (recording()) switch_->stop();
}

bool RecordingControl::recording() const {
  return switch_->recording();
}

bool RecordingControl::start(const fs::path& folder) {
  if (recording()) return true;
  folder_ =
      folder.empty()
          ? recordings_ / QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss").toStdString()
          : folder;
  try {
    switch_->start(folder_, R"({"source": "visnav operator window"})");
  } catch (const std::exception& e) {
    error_ = tr("Cannot record: %1").arg(QString::fromUtf8(e.what()));
    action_->setChecked(false);
    refresh();
    return false;
  }
  error_.clear();
  startedMs_ = QDateTime::currentMSecsSinceEpoch();
  action_->setChecked(true);
  timer_.start();
  refresh();
  emit message(tr("Recording to %1").arg(QString::fromStdString(folder_.string())));
  return true;
}

void RecordingControl::stop() {
  if (!recording()) return;
  timer_.stop();
  const auto s = switch_->stop();  // drains the writer's queue
  action_->setChecked(false);
  refresh();
  if (!s.error.empty())
    emit message(tr("Recording stopped with an error: %1").arg(QString::fromStdString(s.error)));
  else
    emit message(tr("Recorded %1: %2 MB, %3 frames")
                     .arg(QString::fromStdString(folder_.string()))
                     .arg(double(s.bytes) / 1e6, 0, 'f', 1)
                     .arg(s.framesWritten));
}

void RecordingControl::refresh() {
  const auto r = switch_->recorder();
  if (!r) {
    readout_->setText(
        folder_.empty() ? tr("not recording")
                        : tr("last: %1").arg(QString::fromStdString(folder_.filename().string())));
    readout_->setToolTip(QString::fromStdString(folder_.string()));
    readout_->setStyleSheet(QString());
    return;
  }
  const auto s = r->status();
  const qint64 secs = (QDateTime::currentMSecsSinceEpoch() - startedMs_) / 1000;
  readout_->setText(tr("● REC %1 MB · %2 frames · %3 dropped · %4:%5")
                        .arg(double(s.bytes) / 1e6, 0, 'f', 1)
                        .arg(s.framesWritten)
                        .arg(s.framesDropped)
                        .arg(secs / 60)
                        .arg(secs % 60, 2, 10, QChar('0')));
  readout_->setToolTip(QString::fromStdString(folder_.string()) +
                       (s.error.empty() ? QString() : "\n" + QString::fromStdString(s.error)));
  readout_->setStyleSheet(
      status::badgeStyle(s.error.empty() ? status::fault() : status::warning()));
}

}  // namespace visnav::ui
