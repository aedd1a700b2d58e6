#include "themed_icon.h"

#include <QApplication>
#include <QIconEngine>
#include <QPainter>
#include <QPalette>

namespace visnav::ui {

namespace {

class TintedIconEngine : public QIconEngine {
 public:
  explicit TintedIconEngine(QString resource) : resource_(std::move(resource)), svg_(resource_) {}

  void paint(QPainter* painter, const QRect& rect, QIcon::Mode mode, QIcon::State state) override {
    const qreal dpr = painter->device() ? painter->device()->devicePixelRatioF() : 1.0;
    QPixmap pm = tinted(rect.size(), dpr, mode, state);
    painter->drawPixmap(rect, pm);
  }

  QPixmap pixmap(const QSize& size, QIcon::Mode mode, QIcon::State state) override {
    return tinted(size, 1.0, mode, state);
  }

  QPixmap scaledPixmap(const QSize& size, QIcon::Mode mode, QIcon::State state,
                       qreal scale) override {
    return tinted(size, scale, mode, state);
  }

  QIconEngine* clone() const override { return new TintedIconEngine(resource_); }
  QString key() const override { return QStringLiteral("visnav-tinted"); }

 private:
  QPixmap tinted(const QSize& size, qreal dpr, QIcon::Mode mode, QIcon::State state) const {
    QPixmap pm = svg_.pixmap(size, dpr, QIcon::Normal, state);
    if (pm.isNull()) return pm;
    const QPalette pal = QApplication::palette();
    QColor colour = pal.color(QPalette::ButtonText);
    if (mode == QIcon::Disabled) colour = pal.color(QPalette::Disabled, QPalette::ButtonText);
    if (mode == QIcon::Selected) colour = pal.color(QPalette::HighlightedText);
    QPainter p(&pm);
    p.setCompositionMode(QPainter::CompositionMode_SourceIn);
    p.fillRect(pm.rect(), colour);
    p.end();
    return pm;
  }

  QString resource_;
  QIcon svg_;
};

}  // namespace

QIcon themedIcon(const QString& resource, bool keepColours) {
  if (keepColours) return QIcon(resource);
  return QIcon(new TintedIconEngine(resource));
}

}  // namespace visnav::ui
