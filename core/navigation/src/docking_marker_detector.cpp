#include "visnav/navigation/docking_marker_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "docking_pose_fit.h"

namespace visnav::navigation {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

/// Mean grey inside and around a fitted ellipse, and the grey-weighted centre of the blob.
bool measureBlob(const cv::Mat& grey, const cv::RotatedRect& e, MarkerBlob& blob) {
  const double a = 0.5 * e.size.width, b = 0.5 * e.size.height;
  if (!(a > 0.5 && b > 0.5)) return false;
  const double c = std::cos(e.angle * kPi / 180.0), s = std::sin(e.angle * kPi / 180.0);
  const double reach = 2.1 * std::max(a, b) + 1.0;
  const int u0 = std::max(0, int(std::floor(e.center.x - reach)));
  const int u1 = std::min(grey.cols - 1, int(std::ceil(e.center.x + reach)));
  const int v0 = std::max(0, int(std::floor(e.center.y - reach)));
  const int v1 = std::min(grey.rows - 1, int(std::ceil(e.center.y + reach)));
  double inner = 0, ring = 0;
  int nInner = 0, nRing = 0;
  for (int v = v0; v <= v1; ++v) {
    const auto* row = grey.ptr<std::uint8_t>(v);
    for (int u = u0; u <= u1; ++u) {
      const double dx = u - e.center.x, dy = v - e.center.y;
      const double x = (c * dx + s * dy) / a, y = (-s * dx + c * dy) / b;
      const double rho = std::sqrt(x * x + y * y);
      if (rho <= 0.7) {
        inner += row[u];
        ++nInner;
      } else if (rho >= 1.4 && rho <= 2.0) {
        ring += row[u];
        ++nRing;
      }
    }
  }
  if (nInner == 0 || nRing < 8) return false;
  inner /= nInner;
  ring /= nRing;
  blob.contrast = ring - inner;
  // Grey-weighted centre over the blob and its rim: each pixel weighs by how much darker than
  // the surrounding face it is (sub-pixel, robust to the threshold's staircase).
  double sw = 0, su = 0, sv = 0;
  for (int v = v0; v <= v1; ++v) {
    const auto* row = grey.ptr<std::uint8_t>(v);
    for (int u = u0; u <= u1; ++u) {
      const double dx = u - e.center.x, dy = v - e.center.y;
      const double x = (c * dx + s * dy) / a, y = (-s * dx + c * dy) / b;
      if (x * x + y * y > 1.3 * 1.3) continue;
      const double w = std::max(0.0, ring - row[u]);
      sw += w;
      su += w * u;
      sv += w * v;
    }
  }
  if (!(sw > 0)) return false;
  blob.u = su / sw;
  blob.v = sv / sw;
  return true;
}

std::vector<MarkerBlob> findBlobs(const cv::Mat& grey, const DockingMarkerSettings& s) {
  cv::Mat dark = grey < s.maxMarkerGrey;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(dark, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<MarkerBlob> blobs;
  for (const auto& contour : contours) {
    if (contour.size() < 5) continue;
    // Pixel area of the region (the contour runs through the boundary pixels' centres).
    const double area = cv::contourArea(contour) + 0.5 * double(contour.size());
    const double radius = std::sqrt(area / kPi);
    if (radius < s.minRadiusPx || radius > s.maxRadiusPx) continue;
    const cv::RotatedRect e = cv::fitEllipse(contour);
    const double major = std::max(e.size.width, e.size.height);
    const double minor = std::min(e.size.width, e.size.height);
    if (!(minor > 0) || major / minor > s.maxElongation) continue;
    const double fill = area / (kPi * 0.25 * double(e.size.width) * double(e.size.height));
    if (fill < s.minFill || fill > 1.0 / s.minFill) continue;
    MarkerBlob b;
    b.radiusPx = radius;
    if (!measureBlob(grey, e, b) || b.contrast < s.minContrast) continue;
    blobs.push_back(b);
  }
  std::sort(blobs.begin(), blobs.end(),
            [](const MarkerBlob& a, const MarkerBlob& b) { return a.contrast > b.contrast; });
  return blobs;
}

struct Fit {
  bool ok = false;
  double rms = 1e9;
  std::string failure;
  std::array<PlanePoint, 4> pixels{}, plane{};
  double distance = 0.0;
};

}  // namespace

std::string DockingMarkerSettings::validate() const {
  if (maxMarkerGrey < 1 || maxMarkerGrey > 255) return "maxMarkerGrey must be in 1..255";
  if (!(minRadiusPx > 0) || !(maxRadiusPx > minRadiusPx))
    return "marker radius range must satisfy 0 < minRadiusPx < maxRadiusPx";
  if (!(minFill > 0 && minFill <= 1)) return "minFill must be in (0, 1]";
  if (!(maxElongation >= 1)) return "maxElongation must be >= 1";
  if (maxCandidates < 4 || maxCandidates > 16) return "maxCandidates must be in 4..16";
  if (!(maxReprojectionPx > 0)) return "maxReprojectionPx must be > 0";
  if (!(maxTiltDeg > 0 && maxTiltDeg < 90)) return "maxTiltDeg must be in (0, 90)";
  if (!(maxSizeRatio >= 1)) return "maxSizeRatio must be >= 1";
  return {};
}

DockingMarkerDetector::DockingMarkerDetector(DockingTemplate tmpl,
                                             geometry::CameraIntrinsics camera,
                                             DockingMarkerSettings settings)
    : template_(tmpl), camera_(camera), settings_(settings) {
  if (const auto e = template_.validate(); !e.empty()) throw std::invalid_argument(e);
  if (const auto e = settings_.validate(); !e.empty())
    throw std::invalid_argument("docking marker settings: " + e);
  if (camera_.width <= 0 || camera_.height <= 0 || !(camera_.fx > 0) || !(camera_.fy > 0))
    throw std::invalid_argument("docking marker detector: camera intrinsics are not usable");
}

DockingMarkerDetection DockingMarkerDetector::detect(const cv::Mat& image, double pan,
                                                     double tilt) const {
  DockingMarkerDetection out;
  if (image.empty()) {
    out.reason = "no pan-tilt image";
    return out;
  }
  if (image.cols != camera_.width || image.rows != camera_.height || image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3)) {
    out.reason = "pan-tilt image is " + std::to_string(image.cols) + "x" +
                 std::to_string(image.rows) + " with " + std::to_string(image.channels()) +
                 " channels, expected " + std::to_string(camera_.width) + "x" +
                 std::to_string(camera_.height) + " 8-bit grey or BGR";
    return out;
  }
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;
  out.candidates = findBlobs(grey, settings_);
  const std::size_t n = std::min<std::size_t>(out.candidates.size(), settings_.maxCandidates);
  if (n < 4) {
    out.reason = std::to_string(out.candidates.size()) + " dark round blobs (need 4)";
    return out;
  }

  const cv::Matx33d K(camera_.fx, 0, camera_.cx, 0, camera_.fy, camera_.cy, 0, 0, 1);
  const std::vector<double> dist(camera_.distortion.begin(), camera_.distortion.end());
  std::vector<cv::Point2f> pixels;
  for (std::size_t i = 0; i < n; ++i)
    pixels.emplace_back(float(out.candidates[i].u), float(out.candidates[i].v));
  std::vector<cv::Point2f> normalised;
  cv::undistortPoints(pixels, normalised, K, dist);
  std::vector<PlanePoint> plane(n);
  std::vector<bool> onPlane(n);
  for (std::size_t i = 0; i < n; ++i)
    onPlane[i] = toVerticalVirtualPlane(normalised[i].x, normalised[i].y, pan, tilt, plane[i]);

  std::vector<cv::Point3d> object;
  for (const auto& m : template_.markers) object.emplace_back(m.x, -m.y, 0.0);  // y down
  const double cosMaxTilt = std::cos(settings_.maxTiltDeg * kPi / 180.0);

  Fit best;
  std::array<std::size_t, 4> idx{};
  for (idx[0] = 0; idx[0] < n; ++idx[0])
    for (idx[1] = idx[0] + 1; idx[1] < n; ++idx[1])
      for (idx[2] = idx[1] + 1; idx[2] < n; ++idx[2])
        for (idx[3] = idx[2] + 1; idx[3] < n; ++idx[3]) {
          if (!onPlane[idx[0]] || !onPlane[idx[1]] || !onPlane[idx[2]] || !onPlane[idx[3]])
            continue;
          // Template order on the virtual plane: the upper pair has the smaller y (y down).
          auto order = idx;
          std::sort(order.begin(), order.end(),
                    [&](std::size_t a, std::size_t b) { return plane[a].y < plane[b].y; });
          if (plane[order[0]].x > plane[order[1]].x) std::swap(order[0], order[1]);
          if (plane[order[2]].x > plane[order[3]].x) std::swap(order[2], order[3]);
          std::vector<cv::Point2d> img;
          for (const auto i : order) img.emplace_back(pixels[i].x, pixels[i].y);
          cv::Vec3d rvec, tvec;
          Fit f;
          if (!detail::fitPlanarPose(object, img, K, dist, rvec, tvec)) continue;
          std::vector<cv::Point2d> back;
          cv::projectPoints(object, rvec, tvec, K, dist, back);
          double ss = 0;
          for (int i = 0; i < 4; ++i) {
            const auto d = back[std::size_t(i)] - img[std::size_t(i)];
            ss += d.dot(d);
          }
          f.rms = std::sqrt(ss / 4.0);
          cv::Matx33d R;
          cv::Rodrigues(rvec, R);
          f.distance = cv::norm(tvec);
          // The template's y axis (down on the face), for the upright check below.
          const cv::Vec3d faceDown(R(0, 1), R(1, 1), R(2, 1));
          PlanePoint faceDownV{}, faceOriginV{};
          const cv::Vec3d t0 = tvec, t1 = tvec + 0.1 * faceDown;
          const bool upOk =
              toVerticalVirtualPlane(t0[0] / t0[2], t0[1] / t0[2], pan, tilt, faceOriginV) &&
              toVerticalVirtualPlane(t1[0] / t1[2], t1[1] / t1[2], pan, tilt, faceDownV);
          // The face normal (object +z, into the face) must point away from the camera.
          const double facing = R(2, 2);
          double sizeRatio = 1.0;
          for (int i = 0; i < 4; ++i) {
            const cv::Vec3d p = R * cv::Vec3d(object[std::size_t(i)]) + tvec;
            const double range = cv::norm(p);
            const double cosView = std::abs(cv::Vec3d(R(0, 2), R(1, 2), R(2, 2)).dot(p) / range);
            const double expected =
                camera_.fx * template_.markerRadius * std::sqrt(cosView) / range;
            const double r = out.candidates[order[std::size_t(i)]].radiusPx / expected;
            sizeRatio = std::max(sizeRatio, std::max(r, 1.0 / r));
          }
          // Upright in the world: the face's down axis, seen on the vertical virtual plane,
          // points down (a vertical line stays vertical on that plane).
          bool upright = false;
          if (upOk) {
            const double dx = faceDownV.x - faceOriginV.x, dy = faceDownV.y - faceOriginV.y;
            upright = dy > 0 && dy / std::hypot(dx, dy) >= cosMaxTilt;
          }
          if (f.rms > settings_.maxReprojectionPx)
            f.failure = fmt("best template fit %.2f px RMS (limit %.2f)", f.rms,
                            settings_.maxReprojectionPx);
          else if (!upright)
            f.failure = "the 4 blobs fit the template only tilted or upside down";
          else if (facing < 0.17)
            f.failure = "the 4 blobs fit the template only seen from behind or edge-on";
          else if (sizeRatio > settings_.maxSizeRatio)
            f.failure = fmt("marker sizes disagree with the template fit (ratio %.2f, limit %.2f)",
                            sizeRatio, settings_.maxSizeRatio);
          else
            f.ok = true;
          if (!f.ok && best.ok) continue;
          if (f.ok && !best.ok) best = Fit{};
          if (f.rms >= best.rms) continue;
          for (int i = 0; i < 4; ++i) {
            f.pixels[std::size_t(i)] = {img[std::size_t(i)].x, img[std::size_t(i)].y};
            f.plane[std::size_t(i)] = plane[order[std::size_t(i)]];
          }
          best = f;
        }
  if (!best.ok) {
    out.reason = "no 4 of " + std::to_string(n) + " blobs fit the docking template: " +
                 (best.failure.empty() ? std::string("no usable subset") : best.failure);
    out.reprojectionPx = best.rms < 1e8 ? best.rms : 0.0;
    return out;
  }
  out.found = true;
  out.pixels = best.pixels;
  out.virtualPoints = best.plane;
  out.reprojectionPx = best.rms;
  out.distance = best.distance;
  out.reason = fmt("4 markers, fit %.2f px RMS, %.2f m", best.rms, best.distance);
  return out;
}

}  // namespace visnav::navigation
