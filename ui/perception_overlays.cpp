#include "perception_overlays.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace visnav::ui {

namespace {
constexpr double kDegree = M_PI / 180.0;

void setPixelFont(QPainter& p, double pixels, bool bold = false) {
  QFont f = p.font();
  f.setPixelSize(std::max(1, int(std::lround(pixels))));
  f.setBold(bold);
  p.setFont(f);
}

/// A pen of `width` image pixels that stays at least ~1 screen pixel wide when scaled down.
QPen pen(const QColor& c, double width) {
  QPen pen(c, width);
  pen.setCosmetic(false);
  pen.setCapStyle(Qt::RoundCap);
  return pen;
}
}  // namespace

std::shared_ptr<const vision::PerceptionFrame> perceptionOf(const TelemetryPtr& t) {
  if (!t) return nullptr;
  return t->products.get<vision::PerceptionFrame>("perception");
}

QColor ttcColour(double s) {
  // Hue 0 (red) at <= 1 s to 120 (green) at >= 10 s, on a log scale: the difference between 1
  // and 2 s matters more than between 8 and 9 s.
  const double x = std::clamp(std::log(std::max(s, 1e-3)) / std::log(10.0), 0.0, 1.0);
  return QColor::fromHsvF(float(x / 3.0), 0.85f, 0.95f);
}

void paintKeypoints(QPainter& p, const vision::FeatureSet& set) {
  const QColor c(80, 220, 255);
  p.setBrush(Qt::NoBrush);
  for (const auto& f : set.features) {
    const double r = std::max(1.0, double(f.sigma));
    p.setPen(pen(c, std::clamp(r / 12.0, 0.8, 2.0)));
    const QPointF centre(f.u, f.v);
    p.drawEllipse(centre, r, r);
    // phi is OpenCV's angle, clockwise as displayed because v points down.
    const double a = f.phi * kDegree;
    p.drawLine(centre, centre + QPointF(r * std::cos(a), r * std::sin(a)));
  }
}

void paintMatches(QPainter& p, const vision::FeatureProducts& fp) {
  if (!fp.reference) return;
  const QColor line(255, 200, 40), end(255, 90, 200);
  for (const auto& m : fp.matches) {
    if (m.query < 0 || m.train < 0 || std::size_t(m.query) >= fp.features.size() ||
        std::size_t(m.train) >= fp.reference->size())
      continue;
    const auto& a = fp.features.features[std::size_t(m.query)];
    const auto& b = fp.reference->features[std::size_t(m.train)];
    p.setPen(pen(line, 1.2));
    p.drawLine(QPointF(a.u, a.v), QPointF(b.u, b.v));
    p.setPen(pen(end, 2.5));
    p.drawPoint(QPointF(a.u, a.v));
  }
}

void paintFlow(QPainter& p, const vision::FlowField& flow, const QColor& colour) {
  for (const auto& v : flow.vectors) {
    const QPointF a(v.from.x, v.from.y), b(v.to.x, v.to.y);
    p.setPen(pen(colour, 0.8));
    p.drawLine(a, b);
    p.setPen(pen(colour, 2.0));
    p.drawPoint(b);
  }
}

void paintTtcGrid(QPainter& p, const vision::TimeToContactField& f, QSize image) {
  if (f.rows <= 0 || f.cols <= 0 || int(f.cells.size()) != f.rows * f.cols) return;
  const double cw = double(image.width()) / f.cols, ch = double(image.height()) / f.rows;
  setPixelFont(p, std::min(ch * 0.36, cw * 0.3));
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.cols; ++c) {
      const auto& cell = f.at(r, c);
      const QRectF rect(c * cw, r * ch, cw, ch);
      if (cell.confidence > 0) {
        QColor fill = ttcColour(cell.ttc * cell.confidence);
        fill.setAlphaF(0.25f + 0.4f * float(std::clamp(cell.confidence, 0.0, 1.0)));
        p.fillRect(rect, fill);
      }
      p.setPen(QPen(QColor(255, 255, 255, 120), 0.5));
      p.setBrush(Qt::NoBrush);
      p.drawRect(rect);
      if (cell.confidence <= 0) continue;  // empty cell (ttc 0, confidence 0): left blank
      // Two numbers per cell: ttc in s and the confidence.
      const QString ttc = cell.ttc >= 59.95 ? QStringLiteral("60+")
                                            : QString::number(cell.ttc, 'f', cell.ttc < 10 ? 1 : 0);
      const QString conf =
          QString::number(cell.confidence, 'f', 2).mid(cell.confidence < 1 ? 1 : 0);
      const QRectF top(rect.x(), rect.y() + ch * 0.04, cw, ch * 0.46),
          bottom(rect.x(), rect.y() + ch * 0.5, cw, ch * 0.46);
      for (const auto& [text, box] : {std::pair{ttc, top}, std::pair{conf, bottom}}) {
        p.setPen(QColor(0, 0, 0, 200));
        p.drawText(box.translated(0.4, 0.4), Qt::AlignCenter, text);
        p.setPen(Qt::white);
        p.drawText(box, Qt::AlignCenter, text);
      }
    }
  // Columns excluded by the side-wall rule (sec. 3.3.3).
  for (int c = 0; c < f.cols && c < int(f.excluded.size()); ++c)
    if (f.excluded[std::size_t(c)])
      p.fillRect(QRectF(c * cw, 0, cw, image.height()),
                 QBrush(QColor(0, 0, 0, 110), Qt::BDiagPattern));
  // The chosen heading (eq. 3.6): a line down the chosen column and an arrow head at the top.
  if (f.headingColumn >= 0 && f.headingColumn < f.cols) {
    const double x = (f.headingColumn + 0.5) * cw;
    const QColor hc(255, 235, 0);
    p.setPen(pen(hc, std::max(1.0, cw * 0.08)));
    p.drawLine(QPointF(x, ch * 0.5), QPointF(x, image.height()));
    QPainterPath arrow;
    arrow.moveTo(x, 0);
    arrow.lineTo(x - cw * 0.35, ch * 0.6);
    arrow.lineTo(x + cw * 0.35, ch * 0.6);
    arrow.closeSubpath();
    p.fillPath(arrow, hc);
  } else if (f.turnAround) {
    setPixelFont(p, image.height() * 0.11, true);
    const QString text = QCoreApplication::translate("PerceptionOverlays", "turn around");
    QRectF box = p.fontMetrics().boundingRect(text).toRectF().adjusted(-3, -1, 3, 1);
    box.moveCenter(QPointF(image.width() / 2.0, image.height() - box.height()));
    p.fillRect(box, QColor(0, 0, 0, 170));
    p.setPen(QColor(255, 110, 110));
    p.drawText(box, Qt::AlignCenter, text);
  }
}

void paintPeripheralTtc(QPainter& p, const vision::PeripheralTimeToContact& t, QSize image) {
  setPixelFont(p, image.height() * 0.13, true);
  const QString text = t.estimates > 0
                           ? QCoreApplication::translate("PerceptionOverlays", "ttc %1 s  conf %2")
                                 .arg(t.ttc, 0, 'f', 1)
                                 .arg(t.confidence, 0, 'f', 2)
                           : QCoreApplication::translate("PerceptionOverlays", "ttc —");
  QRectF box = p.fontMetrics().boundingRect(text).toRectF().adjusted(-2, 0, 2, 0);
  box.moveTopLeft(QPointF(2, 2));
  p.fillRect(box, QColor(0, 0, 0, 170));
  p.setPen(t.estimates > 0 ? ttcColour(t.ttc * t.confidence) : QColor(220, 220, 220));
  p.drawText(box, Qt::AlignCenter, text);
}

}  // namespace visnav::ui
