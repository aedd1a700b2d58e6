#include "servo_match_view.h"

#include <QFontMetrics>
#include <QPainter>

namespace visnav::ui {

namespace {
constexpr int kGap = 8;  // px between the two images

QImage canvasOrImage(const cv::Mat& image, QSize size) {
  QImage q = imageFromBgr(image);
  if (!q.isNull()) return q.convertToFormat(QImage::Format_RGB32);
  QImage blank(size, QImage::Format_RGB32);
  blank.fill(QColor(70, 70, 74));
  return blank;
}
}  // namespace

ServoMatchView::ServoMatchView(QWidget* parent) : ImageView(parent) {
  setPlaceholder(tr("Load a scenario to see the reference and current views"));
  addOverlay([this](QPainter& p, const ImageOverlayContext&) { paintFeatures(p); });
}

void ServoMatchView::setReference(const cv::Mat& image, const vision::FeatureSet& features,
                                  QSize imageSize) {
  size_ = imageSize;
  reference_ = canvasOrImage(image, size_);
  refPoints_.clear();
  refRadii_.clear();
  for (const auto& f : features.features) {
    refPoints_.emplace_back(f.u, f.v);
    refRadii_.push_back(f.sigma);
  }
  current_ = {};
  curPoints_.clear();
  curRadii_.clear();
  matches_.clear();
  compose();
}

void ServoMatchView::setCurrent(const cv::Mat& image, const vision::FeatureSet& features,
                                const std::vector<vision::FeatureMatch>& matches) {
  current_ = canvasOrImage(image, size_);
  curPoints_.clear();
  curRadii_.clear();
  for (const auto& f : features.features) {
    curPoints_.emplace_back(f.u, f.v);
    curRadii_.push_back(f.sigma);
  }
  matches_.clear();
  for (const auto& m : matches)
    if (m.query >= 0 && m.train >= 0 && m.query < int(curPoints_.size()) &&
        m.train < int(refPoints_.size()))
      matches_.emplace_back(m.query, m.train);
  compose();
}

void ServoMatchView::compose() {
  const QSize s = reference_.isNull() ? size_ : reference_.size();
  QImage both(2 * s.width() + kGap, s.height(), QImage::Format_RGB32);
  both.fill(palette().window().color());
  QPainter p(&both);
  if (!reference_.isNull()) p.drawImage(0, 0, reference_);
  if (!current_.isNull()) p.drawImage(s.width() + kGap, 0, current_);
  QFont f = p.font();
  f.setPixelSize(std::max(12, s.height() / 24));
  f.setBold(true);
  p.setFont(f);
  const auto label = [&](int x, const QString& text) {  // white on a dark box: readable anywhere
    const QRect box = QFontMetrics(f).boundingRect(text).adjusted(-6, -3, 6, 3);
    p.fillRect(box.translated(x + 6 - box.left(), 4 - box.top()), QColor(0, 0, 0, 150));
    p.setPen(Qt::white);
    p.drawText(QPointF(x + 6 - box.left(), 4 - box.top()), text);
  };
  label(0, tr("reference"));
  label(s.width() + kGap, tr("current"));
  p.end();
  setImage(both);
}

void ServoMatchView::paintFeatures(QPainter& p) const {
  if (reference_.isNull()) return;
  const double dx = (reference_.width() + kGap);
  p.setRenderHint(QPainter::Antialiasing);
  p.setBrush(Qt::NoBrush);
  std::vector<bool> refMatched(refPoints_.size()), curMatched(curPoints_.size());
  for (const auto& [c, r] : matches_)
    refMatched[std::size_t(r)] = curMatched[std::size_t(c)] = true;
  const auto circles = [&](const std::vector<QPointF>& pts, const std::vector<double>& radii,
                           const std::vector<bool>& matched, double offset) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      p.setPen(QPen(matched[i] ? QColor(60, 230, 90) : QColor(255, 170, 40, 160), 1.2));
      const double r = std::clamp(radii[i], 2.0, 30.0);
      p.drawEllipse(pts[i] + QPointF(offset, 0), r, r);
    }
  };
  circles(refPoints_, refRadii_, refMatched, 0.0);
  circles(curPoints_, curRadii_, curMatched, dx);
  p.setPen(QPen(QColor(80, 200, 255, 110), 1.0));
  for (const auto& [c, r] : matches_)
    p.drawLine(refPoints_[std::size_t(r)], curPoints_[std::size_t(c)] + QPointF(dx, 0));
}

}  // namespace visnav::ui
