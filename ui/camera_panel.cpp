#include "camera_panel.h"

#include <QLabel>
#include <QVBoxLayout>

namespace visnav::ui {

CameraPanel::CameraPanel(QString camera, std::function<hardware::Time()> engineClock,
                         QWidget* parent)
    : QWidget(parent),
      camera_(std::move(camera)),
      clock_(std::move(engineClock)),
      view_(new ImageView(this)),
      readout_(new QLabel(this)) {
  auto* layout = new QVBoxLayout(this);
  const int m = fontMetrics().height() / 4;
  layout->setContentsMargins(m, m, m, m);
  layout->setSpacing(m);
  readout_->setTextFormat(Qt::PlainText);
  readout_->setText(tr("waiting for frames…"));
  readout_->setToolTip(
      tr("Frame rate over the last second; latency = engine clock when shown − "
         "frame acquisition stamp"));
  layout->addWidget(readout_);
  layout->addWidget(view_, 1);
  view_->setPlaceholder(tr("No image from the “%1” camera yet").arg(camera_));
}

void CameraPanel::showTelemetry(const TelemetryPtr& t) {
  if (!t) return;
  const engine::NamedFrame* named = nullptr;
  for (const auto& f : t->frames)
    if (QString::fromStdString(f.camera) == camera_) named = &f;
  if (!named || named->frame.image.empty()) return;
  const auto& frame = named->frame;
  if (haveFrame_ && frame.sequence == lastSequence_) return;  // same frame as last time
  haveFrame_ = true;
  lastSequence_ = frame.sequence;

  stamps_.push_back(frame.stamp);
  while (stamps_.size() > 2 && frame.stamp - stamps_.front() > std::chrono::seconds(1))
    stamps_.pop_front();
  const double span = hardware::toSeconds(stamps_.back() - stamps_.front());
  fps_ = span > 0 ? static_cast<double>(stamps_.size() - 1) / span : 0.0;
  latencyMs_ = 1e3 * hardware::toSeconds((clock_ ? clock_() : t->time) - frame.stamp);

  view_->setImage(imageFromBgr(frame.image), t);
  readout_->setText(tr("%1 × %2   %3 fps   latency %4 ms")
                        .arg(frame.image.cols)
                        .arg(frame.image.rows)
                        .arg(fps_, 0, 'f', 1)
                        .arg(latencyMs_, 0, 'f', 0));
}

}  // namespace visnav::ui
