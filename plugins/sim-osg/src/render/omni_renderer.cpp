#include "omni_renderer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "frames.h"
#include "pinhole_projection.h"
#include "world_scene.h"

namespace visnav::simosg {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
/// Face focal length as a fraction of the omni image's outer radius R. A face samples f..2f
/// px/rad horizontally (centre..edge); the omni ring needs r px/rad azimuthally (h at the
/// horizon, R at the rim). 0.5 R matches the horizon band and keeps the four faces at about
/// the pixel count of one 640x480 image (render time budget, see the report in the tests).
constexpr double kFaceFocalPerOuterRadius = 0.5;
/// Largest |tan| of a face's vertical half-angle (steeper elevations are clamped to the face).
constexpr double kMaxFaceTan = 3.0;

/// Rotation from face camera i (OpenCV frame: x right, y down, z forward) to O. Face i looks
/// along azimuth i * 90 deg; its right is towards decreasing azimuth.
Eigen::Matrix3d omniFromFace(int i) {
  const Eigen::Matrix3d opencvFromAzimuth0 = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  return Eigen::AngleAxisd(i * 0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()) *
         opencvFromAzimuth0;
}

bool sameModel(const geometry::ParabolicOmniModel& a, const geometry::ParabolicOmniModel& b) {
  return a.size == b.size && a.h == b.h && a.minElevationDeg == b.minElevationDeg &&
         a.maxElevationDeg == b.maxElevationDeg;
}

/// Highest and lowest tan(e)/cos(phi) over a face (|phi| <= 45 deg) of a ray at elevation e:
/// at the corners when it points away from the horizon's side, at the face centre otherwise.
double highestFaceTan(double e) {
  const double t = std::tan(e);
  return std::clamp(t > 0 ? t * std::numbers::sqrt2 : t, -kMaxFaceTan, kMaxFaceTan);
}
double lowestFaceTan(double e) {
  const double t = std::tan(e);
  return std::clamp(t < 0 ? t * std::numbers::sqrt2 : t, -kMaxFaceTan, kMaxFaceTan);
}

}  // namespace

OmniRenderer::OmniRenderer(SceneViewer& viewer, osg::Node* scene) : viewer_(viewer) {
  for (auto& face : faces_) {
    face = std::make_unique<FboCamera>(scene, kCameraVisibleMask);
    viewer_.add(*face);
  }
}

void OmniRenderer::prepare(const geometry::ParabolicOmniModel& model) {
  if (prepared_ && sameModel(model, model_)) return;
  if (model.size <= 0 || model.h <= 0 || model.minElevationDeg >= model.maxElevationDeg ||
      model.minElevationDeg <= -90 || model.maxElevationDeg >= 90)
    throw std::invalid_argument("visnav render: invalid parabolic omni model");
  // Vertical extent of a face in tan units: from the lowest to the highest ray it must hold.
  const double tanTop = highestFaceTan(model.maxElevationDeg * kDeg);
  const double tanBottom = -lowestFaceTan(model.minElevationDeg * kDeg);
  const double focal = std::max(16.0, kFaceFocalPerOuterRadius * model.outerRadius());
  face_ = {};
  face_.width = int(std::ceil(2 * focal));
  face_.fx = face_.fy = 0.5 * face_.width;  // 90 deg horizontal field of view
  face_.cx = 0.5 * (face_.width - 1);
  face_.height = std::max(8, int(std::ceil(face_.fy * (tanTop + tanBottom))) + 2);
  face_.cy = face_.fy * tanTop + 0.5;  // one pixel of margin above the highest ray
  for (auto& face : faces_) face->setSize(face_.width, face_.height);

  // Lookup table: omni pixel -> composite pixel (faces side by side, rows bottom-up).
  const double c = model.centre(), rMin = model.blindSpotRadius(), rMax = model.outerRadius();
  cv::Mat map(model.size, model.size, CV_32FC2, cv::Scalar::all(-10.0));  // -10: black border
  for (int v = 0; v < model.size; ++v) {
    auto* row = map.ptr<cv::Point2f>(v);
    for (int u = 0; u < model.size; ++u) {
      const double du = u - c, dv = v - c, r = std::hypot(du, dv);
      if (r < rMin || r > rMax) continue;
      const double e = model.elevationForRadius(r);  // inverse of eq. 2.8
      double phi = std::atan2(-du, -dv);             // u = c - r sin(phi), v = c - r cos(phi)
      if (phi < 0) phi += 2 * std::numbers::pi;
      const int i = int(std::floor(phi / (0.5 * std::numbers::pi) + 0.5)) % 4;
      const Eigen::Vector3d ray(std::sin(phi) * std::cos(e), std::sin(e),
                                std::cos(phi) * std::cos(e));
      const Eigen::Vector3d p = omniFromFace(i).transpose() * ray;
      const double uf = std::clamp(face_.fx * p.x() / p.z() + face_.cx, 0.0, face_.width - 1.0);
      const double vf = std::clamp(face_.fy * p.y() / p.z() + face_.cy, 0.0, face_.height - 1.0);
      row[u] = cv::Point2f(float(i * face_.width + uf), float(face_.height - 1 - vf));
    }
  }
  cv::convertMaps(map, cv::Mat(), mapXY_, mapInterpolation_, CV_16SC2);
  composite_.create(face_.height, 4 * face_.width, CV_8UC3);
  model_ = model;
  prepared_ = true;
}

cv::Mat OmniRenderer::render(const Eigen::Isometry3d& wMo,
                             const geometry::ParabolicOmniModel& model) {
  prepare(model);
  const osg::Matrixd projection = pinholeProjection(face_);
  for (int i = 0; i < 4; ++i) {
    Eigen::Isometry3d wMf = wMo;
    wMf.linear() = wMo.linear() * omniFromFace(i);
    faces_[i]->setView(viewMatrix(wMf), projection);
  }
  viewer_.renderRange(faces_);
  for (int i = 0; i < 4; ++i)
    faces_[i]->bottomUpImage().copyTo(
        composite_(cv::Rect(i * face_.width, 0, face_.width, face_.height)));
  cv::Mat image;
  cv::remap(composite_, image, mapXY_, mapInterpolation_, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar::all(0));
  return image;
}

}  // namespace visnav::simosg
