#include "visnav/navigation/virtual_camera_plane.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <vector>

namespace visnav::navigation {

namespace {

/// R_ref<-C: the camera at (pan, tilt) seen from the camera at (0, 0), OpenCV axes. With
/// rMp = T R_y(pan) R_x(-tilt) and pMc = R_z(180 deg) (docs/frames.md), eq. 4.6's rotation is
/// pMc^T R_y(pan) R_x(-tilt) pMc.
Eigen::Matrix3d refFromCamera(double pan, double tilt) {
  const Eigen::Matrix3d pMc =
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d pr = (Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
  return pMc.transpose() * pr * pMc;
}

}  // namespace

VirtualPlaneKind choosePlane(double tilt) {
  return tilt > std::numbers::pi / 4 ? VirtualPlaneKind::Horizontal : VirtualPlaneKind::Vertical;
}

std::optional<PlanePoint> VirtualCameraPlane::toVirtual(double u, double v, double pan,
                                                        double tilt) const {
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(pan) || !std::isfinite(tilt))
    return std::nullopt;
  double x = (u - camera_.cx) / camera_.fx, y = (v - camera_.cy) / camera_.fy;
  if (camera_.hasDistortion()) {
    const cv::Matx33d k(camera_.fx, 0, camera_.cx, 0, camera_.fy, camera_.cy, 0, 0, 1);
    std::vector<cv::Point2d> in{{u, v}}, out;
    cv::undistortPoints(in, out, k,
                        std::vector<double>(camera_.distortion.begin(), camera_.distortion.end()));
    x = out[0].x;
    y = out[0].y;
  }
  return normalisedToVirtual(x, y, pan, tilt, kind_);
}

std::optional<PlanePoint> VirtualCameraPlane::toImage(const PlanePoint& p, double pan,
                                                      double tilt) const {
  const auto c = virtualToNormalised(p, pan, tilt, kind_);
  if (!c) return std::nullopt;
  return PlanePoint{camera_.cx + camera_.fx * c->x, camera_.cy + camera_.fy * c->y};
}

std::optional<PlanePoint> normalisedToVirtual(double xn, double yn, double pan, double tilt,
                                              VirtualPlaneKind kind, double parallel) {
  const Eigen::Vector3d b = refFromCamera(pan, tilt) * Eigen::Vector3d(xn, yn, 1.0);  // eq. 4.5
  if (kind == VirtualPlaneKind::Vertical) {
    if (!(b.z() > parallel)) return std::nullopt;
    return PlanePoint{b.x() / b.z(), b.y() / b.z()};
  }
  const double up = -b.y();  // the component along z_V (eq. 4.4's -b . z_V)
  if (!(up > parallel)) return std::nullopt;
  return PlanePoint{b.x() / up, b.z() / up};
}

std::optional<PlanePoint> virtualToNormalised(const PlanePoint& p, double pan, double tilt,
                                              VirtualPlaneKind kind, double parallel) {
  const Eigen::Vector3d b = kind == VirtualPlaneKind::Vertical ? Eigen::Vector3d(p.x, p.y, 1.0)
                                                               : Eigen::Vector3d(p.x, -1.0, p.y);
  const Eigen::Vector3d c = refFromCamera(pan, tilt).transpose() * b;
  if (!(c.z() > parallel) || !c.allFinite()) return std::nullopt;
  return PlanePoint{c.x() / c.z(), c.y() / c.z()};
}

std::optional<PlanePoint> turnedVirtual(const PlanePoint& p, double yaw, VirtualPlaneKind kind,
                                        double parallel) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  if (kind == VirtualPlaneKind::Horizontal)  // x right, y forward: the turn is in the plane
    return PlanePoint{c * p.x + s * p.y, -s * p.x + c * p.y};
  // x right, y down, z forward: world rays turn by R_y(yaw) in the frame of a left-turned robot.
  const double x = c * p.x + s, z = -s * p.x + c;
  if (!(z > parallel)) return std::nullopt;
  return PlanePoint{x / z, p.y / z};
}

}  // namespace visnav::navigation
