#include "image_view.h"

#include <QPainter>
#include <opencv2/core/mat.hpp>

namespace visnav::ui {

QImage imageFromBgr(const cv::Mat& bgr) {
  if (bgr.empty()) return {};
  QImage::Format format = QImage::Format_Invalid;
  if (bgr.type() == CV_8UC3)
    format = QImage::Format_BGR888;
  else if (bgr.type() == CV_8UC1)
    format = QImage::Format_Grayscale8;
  else
    return {};
  auto* keep = new cv::Mat(bgr);  // shares the pixels; released with the last QImage copy
  return QImage(
      keep->data, keep->cols, keep->rows, static_cast<qsizetype>(keep->step), format,
      [](void* m) { delete static_cast<cv::Mat*>(m); }, keep);
}

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void ImageView::setImage(QImage image, TelemetryPtr from) {
  image_ = std::move(image);
  telemetry_ = std::move(from);
  update();
}

void ImageView::setPlaceholder(const QString& text) {
  placeholder_ = text;
  image_ = {};
  telemetry_.reset();
  update();
}

QRectF ImageView::imageRect() const {
  if (image_.isNull() || image_.width() <= 0 || image_.height() <= 0) return {};
  QSizeF s = QSizeF(image_.size()).scaled(QSizeF(size()), Qt::KeepAspectRatio);
  return {QPointF((width() - s.width()) / 2, (height() - s.height()) / 2), s};
}

int ImageView::addOverlay(ImageOverlay overlay) {
  overlays_[nextOverlay_] = std::move(overlay);
  update();
  return nextOverlay_++;
}

void ImageView::removeOverlay(int id) {
  overlays_.erase(id);
  update();
}

QSize ImageView::sizeHint() const {
  const int h = fontMetrics().height();
  return {h * 20, h * 15};
}

QSize ImageView::minimumSizeHint() const {
  const int h = fontMetrics().height();
  return {h * 8, h * 6};
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().color(QPalette::Window).darker(115));
  if (image_.isNull()) {
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
    return;
  }
  const QRectF target = imageRect();
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(target, image_);
  if (overlays_.empty()) return;
  ImageOverlayContext ctx{image_.size(), target, target.width() / image_.width(), telemetry_};
  p.setRenderHint(QPainter::Antialiasing);
  for (const auto& [id, overlay] : overlays_) {
    p.save();
    p.translate(target.topLeft());
    p.scale(ctx.scale, ctx.scale);
    overlay(p, ctx);
    p.restore();
  }
}

}  // namespace visnav::ui
