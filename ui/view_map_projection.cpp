#include "view_map_projection.h"

#include <QObject>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace visnav::ui {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

QPointF aboutCentre(const Eigen::Isometry3d& pose) {  // longitude / azimuth, latitude / elevation
  const Eigen::Vector3d t = pose.translation();
  const double n = t.norm();
  if (n < 1e-12) return {0, 0};
  const bool onAxis = std::hypot(t.x(), t.y()) < 1e-9 * n;  // a pole: longitude 0
  return {onAxis ? 0.0 : std::atan2(t.y(), t.x()) * kDeg,
          std::asin(std::clamp(t.z() / n, -1.0, 1.0)) * kDeg};
}

QPointF onCylinderAxis(const Eigen::Isometry3d& pose) {  // azimuth of the optical axis, cm
  const Eigen::Vector3d z = pose.linear().col(2);
  return {std::atan2(z.y(), z.x()) * kDeg, 100.0 * pose.translation().z()};
}

}  // namespace

double ViewMapProjection::dx(double a, double b) const {
  double d = b - a;
  if (xWraps) {
    const double period = xMax - xMin;
    d = std::remainder(d, period);
  }
  return d;
}

bool ViewMapProjection::atPole(const QPointF& m) const {
  return xWraps && std::abs(m.y()) >= 89.0;
}

ViewMapProjection viewMapProjection(const std::string& scene) {
  ViewMapProjection p;
  if (scene == "cylinder") {
    p.xTitle = QObject::tr("azimuth (°)");
    p.yTitle = QObject::tr("height (cm)");
    p.xMin = -80, p.xMax = 80, p.yMin = -5, p.yMax = 30;
    p.xStep = 10, p.yStep = 5;
    p.xWraps = false;
    p.place = &onCylinderAxis;
  } else if (scene == "cuboid") {
    p.xTitle = QObject::tr("azimuth (°)");
    p.yTitle = QObject::tr("elevation (°)");
    p.yMin = -5, p.yMax = 95;
    p.xStep = 45, p.yStep = 22.5;
    p.place = &aboutCentre;
  } else {
    p.xTitle = QObject::tr("longitude (°)");
    p.yTitle = QObject::tr("latitude (°)");
    p.place = &aboutCentre;
  }
  return p;
}

}  // namespace visnav::ui
