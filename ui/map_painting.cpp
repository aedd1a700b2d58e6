#include "map_painting.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainterPath>
#include <cmath>

namespace visnav::ui::mappaint {

QColor nodeColour(store::NodeType type) {
  switch (type) {
    case store::NodeType::Room:
      return QColor(0x5c, 0x6b, 0xc0);  // indigo
    case store::NodeType::Door:
      return QColor(0xe6, 0x7e, 0x00);  // orange
    case store::NodeType::Corridor:
      break;
  }
  return QColor(0x00, 0x89, 0x7b);  // teal
}

QColor edgeColour(store::EdgeType type) {
  switch (type) {
    case store::EdgeType::Door:
      return QColor(0xd0, 0x6a, 0x00);
    case store::EdgeType::OpenSpace:
      return QColor(0x5c, 0x6b, 0xc0);
    case store::EdgeType::Corridor:
      break;
  }
  return QColor(0x00, 0x7a, 0x6c);
}

Qt::PenStyle edgePenStyle(store::EdgeType type) {
  switch (type) {
    case store::EdgeType::Door:
      return Qt::DashLine;
    case store::EdgeType::OpenSpace:
      return Qt::DotLine;
    case store::EdgeType::Corridor:
      break;
  }
  return Qt::SolidLine;
}

void drawNodeSymbol(QPainter& p, const QPointF& c, store::NodeType type, double r, const QPen& pen,
                    const QBrush& brush) {
  p.setPen(pen);
  p.setBrush(brush);
  switch (type) {
    case store::NodeType::Room:
      p.drawRoundedRect(QRectF(c.x() - r * 0.9, c.y() - r * 0.9, r * 1.8, r * 1.8), 2, 2);
      break;
    case store::NodeType::Door: {
      const double d = r * 1.2;
      const QPointF pts[4] = {
          {c.x(), c.y() - d}, {c.x() + d, c.y()}, {c.x(), c.y() + d}, {c.x() - d, c.y()}};
      p.drawPolygon(pts, 4);
      break;
    }
    case store::NodeType::Corridor:
      p.drawEllipse(c, r, r);
      break;
  }
}

void drawEdge(QPainter& p, const QPointF& a, const QPointF& b, store::EdgeType type, double width) {
  const QPointF d = b - a;
  const double len = std::hypot(d.x(), d.y());
  if (len < 1.0) return;
  const QPointF u = d / len, n(-u.y(), u.x());
  const double head = std::min(10.0 + width, len * 0.6), half = 4.0 + width * 0.6;
  const QColor colour = edgeColour(type);
  QPen pen(colour, width, edgePenStyle(type), Qt::FlatCap);
  p.setPen(pen);
  p.setBrush(Qt::NoBrush);
  p.drawLine(a, b - u * head * 0.8);
  const QPointF pts[3] = {b, b - u * head + n * half, b - u * head - n * half};
  p.setPen(QPen(colour, 1));
  p.setBrush(colour);
  p.drawPolygon(pts, 3);
}

void drawLabel(QPainter& p, const QPointF& anchor, const QString& text, const QPalette& palette) {
  const QFontMetricsF fm(p.font());
  const double w = fm.horizontalAdvance(text);
  const QRectF box(anchor.x() - w / 2 - 2, anchor.y(), w + 4, fm.height());
  QColor bg = palette.color(QPalette::Base);
  bg.setAlpha(190);
  p.setPen(Qt::NoPen);
  p.setBrush(bg);
  p.drawRoundedRect(box, 2, 2);
  p.setPen(palette.color(QPalette::Text));
  p.drawText(box, Qt::AlignCenter, text);
}

void drawActivation(QPainter& p, const QPointF& node, double value, double threshold,
                    const QPalette& palette) {
  const double h = 30.0, w = 6.0;
  const QRectF frame(node.x() - kNodeRadius - 12 - w, node.y() - h / 2, w, h);  // outside rings
  const double v = std::clamp(value, 0.0, 1.0);
  // 0.5 fills the bar: similarities above half the view's features are rare (sec. 3.1).
  const double full = 0.5;
  const double fill = std::min(v / full, 1.0) * h;
  const QColor colour = v >= threshold         ? QColor(0x2e, 0x9d, 0x32)
                        : v >= threshold / 2.0 ? QColor(0xd8, 0x9c, 0x00)
                                               : palette.color(QPalette::Mid);
  p.setPen(Qt::NoPen);
  p.setBrush(palette.color(QPalette::Base));
  p.drawRect(frame);
  p.setBrush(colour);
  p.drawRect(QRectF(frame.left(), frame.bottom() - fill, w, fill));
  p.setPen(QPen(palette.color(QPalette::Text), 1));
  p.setBrush(Qt::NoBrush);
  p.drawRect(frame);
  const double tickY = frame.bottom() - std::min(threshold / full, 1.0) * h;
  p.drawLine(QPointF(frame.left() - 3, tickY), QPointF(frame.right() + 3, tickY));
  QFont f = p.font();
  f.setPointSizeF(f.pointSizeF() * 0.8);
  p.setFont(f);
  const QString text = QString::number(std::lround(v * 100)) + "%";
  const QFontMetricsF fm(f);
  p.drawText(QPointF(frame.center().x() - fm.horizontalAdvance(text) / 2, frame.top() - 3), text);
}

void drawRobot(QPainter& p, const QPointF& c, double theta, const QPalette& palette) {
  // Heading (sin θ, cos θ) on the floor; on screen x points left and z up (docs/frames.md).
  const QPointF u(-std::sin(theta), -std::cos(theta)), n(-u.y(), u.x());
  const double l = 14.0;
  const QPointF pts[4] = {c + u * l, c - u * l * 0.6 + n * l * 0.7, c - u * l * 0.25,
                          c - u * l * 0.6 - n * l * 0.7};
  p.setPen(QPen(palette.color(QPalette::Base), 1.5));
  p.setBrush(QColor(0xc6, 0x28, 0x28));
  p.drawPolygon(pts, 4);
}

double niceStep(double scale, double minPixels) {
  const double metres = minPixels / std::max(scale, 1e-9);
  const double base = std::pow(10.0, std::floor(std::log10(metres)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (base * m >= metres) return base * m;
  return base * 10.0;
}

namespace {
QString metres(double v) {
  if (std::abs(v) < 1e-9) v = 0;
  return QString::number(v, 'g', 4) + " m";
}
}  // namespace

void drawGrid(QPainter& p, const QRectF& w, double scale,
              const std::function<QPointF(double, double)>& toWidget,
              const std::function<std::pair<double, double>(QPointF)>& toFloor,
              const QPalette& palette) {
  const double step = niceStep(scale, 55.0);
  // The visible floor: x grows to the left, z upwards.
  const auto [xLeft, zTop] = toFloor(w.topLeft());
  const auto [xRight, zBottom] = toFloor(w.bottomRight());
  QColor line = palette.color(QPalette::Text);
  line.setAlpha(28);
  QColor axis = palette.color(QPalette::Text);
  axis.setAlpha(70);
  QColor text = palette.color(QPalette::Text);
  text.setAlpha(150);
  QFont f = p.font();
  f.setPointSizeF(f.pointSizeF() * 0.8);
  p.setFont(f);
  const QFontMetricsF fm(f);
  for (double x = std::floor(xRight / step) * step; x <= xLeft + step; x += step) {
    const double sx = toWidget(x, 0).x();
    p.setPen(QPen(std::abs(x) < step / 2 ? axis : line, 1));
    p.drawLine(QPointF(sx, w.top()), QPointF(sx, w.bottom()));
    p.setPen(text);
    p.drawText(QPointF(sx + 3, w.bottom() - 4), "x " + metres(std::round(x / step) * step));
  }
  for (double z = std::floor(zBottom / step) * step; z <= zTop + step; z += step) {
    const double sy = toWidget(0, z).y();
    p.setPen(QPen(std::abs(z) < step / 2 ? axis : line, 1));
    p.drawLine(QPointF(w.left(), sy), QPointF(w.right(), sy));
    p.setPen(text);
    p.drawText(QPointF(w.right() - fm.horizontalAdvance("z " + metres(z)) - 4, sy - 3),
               "z " + metres(std::round(z / step) * step));
  }
}

void drawScaleAndAxes(QPainter& p, const QRectF& w, double scale, const QPalette& palette) {
  const QColor ink = palette.color(QPalette::Text);
  QFont f = p.font();
  const QFontMetricsF fm(f);
  // Scale bar, bottom left, above the grid labels.
  const double len = niceStep(scale, 70.0);
  const double px = len * scale;
  const QPointF o(w.left() + 14, w.bottom() - fm.height() - 14);
  QColor bg = palette.color(QPalette::Base);
  bg.setAlpha(200);
  p.setPen(Qt::NoPen);
  p.setBrush(bg);
  p.drawRoundedRect(QRectF(o.x() - 6, o.y() - fm.height() - 8, px + 12, fm.height() + 16), 3, 3);
  p.setPen(QPen(ink, 2));
  p.drawLine(o, o + QPointF(px, 0));
  p.drawLine(o + QPointF(0, -5), o + QPointF(0, 5));
  p.drawLine(o + QPointF(px, -5), o + QPointF(px, 5));
  const QString label = metres(len);
  p.drawText(QPointF(o.x() + px / 2 - fm.horizontalAdvance(label) / 2, o.y() - 5), label);

  // Axes, top left: z up the screen, x to the left (looking down -y).
  const QPointF a(w.left() + 50, w.top() + 50);
  p.setPen(Qt::NoPen);
  p.drawRoundedRect(QRectF(a.x() - 44, a.y() - 44, 58, 58), 3, 3);
  const auto arrow = [&](QPointF to, const QString& name, QPointF textAt) {
    p.setPen(QPen(ink, 1.5));
    p.drawLine(a, to);
    const QPointF d = (to - a) / std::hypot((to - a).x(), (to - a).y());
    const QPointF n(-d.y(), d.x());
    const QPointF tri[3] = {to, to - d * 7 + n * 3.5, to - d * 7 - n * 3.5};
    p.setBrush(ink);
    p.drawPolygon(tri, 3);
    p.drawText(textAt, name);
  };
  arrow(a + QPointF(0, -32), "z", a + QPointF(5, -26));
  arrow(a + QPointF(-32, 0), "x", a + QPointF(-30, 13));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(a, 3, 3);  // y points out of the screen
}

void drawLegend(QPainter& p, const QRectF& w, const QPalette& palette) {
  const QFontMetricsF fm(p.font());
  const double row = std::max(fm.height(), 20.0);
  const struct {
    bool node;
    int type;
    QString text;
  } rows[] = {
      {true, int(store::NodeType::Corridor),
       QCoreApplication::translate("MapView", "corridor node")},
      {true, int(store::NodeType::Door), QCoreApplication::translate("MapView", "door node")},
      {true, int(store::NodeType::Room), QCoreApplication::translate("MapView", "room node")},
      {false, int(store::EdgeType::Corridor),
       QCoreApplication::translate("MapView", "corridor edge")},
      {false, int(store::EdgeType::Door), QCoreApplication::translate("MapView", "door edge")},
      {false, int(store::EdgeType::OpenSpace),
       QCoreApplication::translate("MapView", "open space edge")}};
  double textW = 0;
  for (const auto& r : rows) textW = std::max(textW, fm.horizontalAdvance(r.text));
  const QRectF box(w.right() - textW - 60, w.bottom() - row * 6 - 34, textW + 50, row * 6 + 12);
  QColor bg = palette.color(QPalette::Base);
  bg.setAlpha(215);
  p.setPen(QPen(palette.color(QPalette::Mid), 1));
  p.setBrush(bg);
  p.drawRoundedRect(box, 3, 3);
  double y = box.top() + 6 + row / 2;
  for (const auto& r : rows) {
    const QPointF c(box.left() + 18, y);
    if (r.node) {
      const auto t = store::NodeType(r.type);
      drawNodeSymbol(p, c, t, 6, QPen(nodeColour(t).darker(150), 1), nodeColour(t));
    } else {
      drawEdge(p, c - QPointF(12, 0), c + QPointF(12, 0), store::EdgeType(r.type), 2);
    }
    p.setPen(palette.color(QPalette::Text));
    p.drawText(QRectF(box.left() + 38, y - row / 2, textW + 8, row), Qt::AlignVCenter, r.text);
    y += row;
  }
}

}  // namespace visnav::ui::mappaint
