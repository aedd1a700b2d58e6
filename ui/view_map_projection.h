#pragma once
// Where a view lies on the global-servoing panel's map: the scene's view directions, taken from
// the capture pose (or the camera's pose), as a plain equirectangular chart. Globe: longitude
// and latitude of the camera about the centre; semi-cylinder: azimuth of the optical axis and
// height on the axis; cuboid: azimuth and elevation of the camera about the box.

#include <Eigen/Geometry>
#include <QPointF>
#include <QString>
#include <string>

namespace visnav::ui {

struct ViewMapProjection {
  QString xTitle, yTitle;
  double xMin = -180, xMax = 180, yMin = -90, yMax = 90;
  double xStep = 30, yStep = 15;  ///< grid lines
  bool xWraps = true;             ///< x is an angle: xMin and xMax are the same place
  /// Map coordinates (x, y) of a camera pose, in the axes' units.
  QPointF (*place)(const Eigen::Isometry3d& pose) = nullptr;

  /// Shortest x difference b - a (across the seam when x wraps).
  double dx(double a, double b) const;
  /// At a pole of a wrapping chart (latitude or elevation ±90°), where x means nothing: the
  /// whole top or bottom line is that one place.
  bool atPole(const QPointF& m) const;
};

/// The projection of scene "globe", "cylinder" or "cuboid" (any other: the globe's).
ViewMapProjection viewMapProjection(const std::string& scene);

}  // namespace visnav::ui
