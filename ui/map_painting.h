#pragma once
// Drawing primitives of the map view (map_view.h), in widget pixels: node symbols by type,
// directed edges by type with arrowheads, activation bars, the robot, the metric grid, scale
// bar, orientation arrows and the legend. Fixed colours are the node/edge type hues; everything
// else follows the palette, so the map reads on light and dark themes.

#include <QColor>
#include <QPainter>
#include <QPalette>
#include <QPointF>
#include <functional>

#include "visnav/store/map_records.h"

namespace visnav::ui::mappaint {

inline constexpr double kNodeRadius = 9.0;  ///< pixels

QColor nodeColour(store::NodeType type);
QColor edgeColour(store::EdgeType type);
Qt::PenStyle edgePenStyle(store::EdgeType type);

/// The symbol of a node type centred at `c`: circle, diamond or square.
void drawNodeSymbol(QPainter& p, const QPointF& c, store::NodeType type, double radius,
                    const QPen& pen, const QBrush& brush);
/// A directed edge on the segment a -> b with an arrowhead at b.
void drawEdge(QPainter& p, const QPointF& a, const QPointF& b, store::EdgeType type, double width);
/// Text with a halo of the palette's base colour, centred horizontally at `anchor` (top).
void drawLabel(QPainter& p, const QPointF& anchor, const QString& text, const QPalette& palette);
/// Activation bar left of a node: `value` 0..1, a tick at `threshold`, green when recognised.
void drawActivation(QPainter& p, const QPointF& node, double value, double threshold,
                    const QPalette& palette);
/// The robot at its odometry pose: an arrow along its heading.
void drawRobot(QPainter& p, const QPointF& c, double theta, const QPalette& palette);

/// Grid lines every `step` metres over the visible floor, labelled along the edges.
/// `toWidget` maps floor [x, z] to widget pixels.
void drawGrid(QPainter& p, const QRectF& widget, double scale,
              const std::function<QPointF(double, double)>& toWidget,
              const std::function<std::pair<double, double>(QPointF)>& toFloor,
              const QPalette& palette);
/// Scale bar at the bottom left and the x/z axes at the top left.
void drawScaleAndAxes(QPainter& p, const QRectF& widget, double scale, const QPalette& palette);
/// Node and edge types at the bottom right.
void drawLegend(QPainter& p, const QRectF& widget, const QPalette& palette);

/// A "nice" length (1, 2, 5 x 10^k metres) of at least `minPixels` at `scale` px/m.
double niceStep(double scale, double minPixels);

}  // namespace visnav::ui::mappaint
