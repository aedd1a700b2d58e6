#pragma once
// Shows one image scaled to fit the widget, keeping its aspect ratio (letterboxed on the
// palette's window colour), or a placeholder text when there is none. Overlays are paint
// callbacks run after the image, with the painter already in image pixel coordinates; later
// issues add feature tracks, matches, moments, ttc grids this way.

#include <QImage>
#include <QWidget>
#include <functional>
#include <map>

#include "telemetry_ptr.h"

namespace visnav::ui {

struct ImageOverlayContext {
  QSize imageSize;         ///< pixels of the shown image
  QRectF target;           ///< where the image is drawn, widget coordinates
  double scale = 1.0;      ///< widget pixels per image pixel
  TelemetryPtr telemetry;  ///< the snapshot the image came from (may be null)
};

/// Paints with the painter transformed to image coordinates (pixel (u, v) at (u, v)).
using ImageOverlay = std::function<void(QPainter&, const ImageOverlayContext&)>;

class ImageView : public QWidget {
  Q_OBJECT
 public:
  explicit ImageView(QWidget* parent = nullptr);

  void setImage(QImage image, TelemetryPtr from = {});
  void setPlaceholder(const QString& text);
  const QImage& image() const { return image_; }
  bool hasImage() const { return !image_.isNull(); }
  /// Where the image is drawn (empty without one).
  QRectF imageRect() const;

  /// Returns an id for removeOverlay.
  int addOverlay(ImageOverlay overlay);
  void removeOverlay(int id);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  QImage image_;
  TelemetryPtr telemetry_;
  QString placeholder_;
  std::map<int, ImageOverlay> overlays_;
  int nextOverlay_ = 1;
};

/// A QImage sharing a BGR8 cv::Mat's pixels (kept alive by the image), or a null image.
QImage imageFromBgr(const cv::Mat& bgr);

}  // namespace visnav::ui
