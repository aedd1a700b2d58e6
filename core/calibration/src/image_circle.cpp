#include "visnav/calibration/image_circle.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>
#include <string>

namespace visnav::calibration {

namespace {

struct Circle {
  double cx = 0, cy = 0, r = 0;
  double distance(const cv::Point2d& p) const {
    return std::abs(std::hypot(p.x - cx, p.y - cy) - r);
  }
};

std::string fmt(double v, int digits = 1) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

cv::Mat combinedGrey(const std::vector<cv::Mat>& images) {
  if (images.empty()) throw ImageCircleError("image circle: no image given");
  cv::Mat out;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const cv::Mat& im = images[i];
    const std::string which = "image " + std::to_string(i + 1);
    if (im.empty()) throw ImageCircleError(which + ": empty");
    if (im.depth() != CV_8U || (im.channels() != 1 && im.channels() != 3))
      throw ImageCircleError(which + ": expected 8-bit grey or BGR");
    cv::Mat g;
    if (im.channels() == 3)
      cv::cvtColor(im, g, cv::COLOR_BGR2GRAY);
    else
      g = im;
    if (out.empty()) {
      out = g.clone();
    } else {
      if (g.size() != out.size())
        throw ImageCircleError(which + " is " + std::to_string(g.cols) + "x" +
                               std::to_string(g.rows) + ", image 1 is " + std::to_string(out.cols) +
                               "x" + std::to_string(out.rows));
      cv::max(out, g, out);
    }
  }
  return out;
}

/// Circle through three points; false when they are (nearly) collinear.
bool circleThrough(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c, Circle& out) {
  const double d = 2.0 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
  if (std::abs(d) < 1e-9) return false;
  const double a2 = a.dot(a), b2 = b.dot(b), c2 = c.dot(c);
  out.cx = (a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d;
  out.cy = (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d;
  out.r = std::hypot(a.x - out.cx, a.y - out.cy);
  return std::isfinite(out.r);
}

/// Algebraic fit (Kasa): x^2 + y^2 + D x + E y + F = 0 in the least-squares sense.
Circle kasaFit(const std::vector<cv::Point2d>& pts) {
  Eigen::MatrixXd a(pts.size(), 3);
  Eigen::VectorXd b(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    a(Eigen::Index(i), 0) = pts[i].x;
    a(Eigen::Index(i), 1) = pts[i].y;
    a(Eigen::Index(i), 2) = 1.0;
    b(Eigen::Index(i)) = -(pts[i].x * pts[i].x + pts[i].y * pts[i].y);
  }
  const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
  Circle c;
  c.cx = -0.5 * s(0);
  c.cy = -0.5 * s(1);
  c.r = std::sqrt(std::max(0.0, c.cx * c.cx + c.cy * c.cy - s(2)));
  return c;
}

/// Geometric fit: Gauss-Newton on sum (|p - c| - r)^2, started from c.
Circle geometricFit(const std::vector<cv::Point2d>& pts, Circle c) {
  for (int it = 0; it < 20; ++it) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const auto& p : pts) {
      const double dx = p.x - c.cx, dy = p.y - c.cy, d = std::hypot(dx, dy);
      if (d < 1e-9) continue;
      const Eigen::Vector3d j(-dx / d, -dy / d, -1.0);
      const double r = d - c.r;
      jtj += j * j.transpose();
      jtr += j * r;
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    c.cx += step(0);
    c.cy += step(1);
    c.r += step(2);
    if (step.norm() < 1e-6) break;
  }
  return c;
}

std::vector<cv::Point2d> inliersOf(const std::vector<cv::Point2d>& pts, const Circle& c,
                                   double threshold) {
  std::vector<cv::Point2d> in;
  for (const auto& p : pts)
    if (c.distance(p) <= threshold) in.push_back(p);
  return in;
}

/// Mean grey level of the pixels in the annulus [r0, r1) around c that lie in the image.
double annulusMean(const cv::Mat& grey, const Circle& c, double r0, double r1) {
  double sum = 0;
  int n = 0;
  const int steps = std::max(360, int(8 * c.r));
  for (int k = 0; k < steps; ++k) {
    const double a = 2.0 * std::numbers::pi * k / steps;
    for (double r = r0; r < r1; r += 1.0) {
      const int x = int(std::lround(c.cx + r * std::cos(a))),
                y = int(std::lround(c.cy + r * std::sin(a)));
      if (x < 0 || y < 0 || x >= grey.cols || y >= grey.rows) continue;
      sum += grey.at<std::uint8_t>(y, x);
      ++n;
    }
  }
  return n ? sum / n : 0.0;
}

/// Fraction of the 10-degree sectors of the circle whose rim point is inside the image that
/// hold at least one inlier.
double sectorCoverage(const std::vector<cv::Point2d>& inliers, const Circle& c, int w, int h) {
  constexpr int kSectors = 36;
  std::vector<int> hits(kSectors, 0);
  for (const auto& p : inliers) {
    double a = std::atan2(p.y - c.cy, p.x - c.cx);
    if (a < 0) a += 2.0 * std::numbers::pi;
    hits[std::size_t(std::min(kSectors - 1, int(a / (2.0 * std::numbers::pi) * kSectors)))]++;
  }
  int visible = 0, covered = 0;
  for (int s = 0; s < kSectors; ++s) {
    const double a = (s + 0.5) * 2.0 * std::numbers::pi / kSectors;
    const double x = c.cx + c.r * std::cos(a), y = c.cy + c.r * std::sin(a);
    if (x < 1 || y < 1 || x > w - 2 || y > h - 2) continue;
    ++visible;
    if (hits[std::size_t(s)] > 0) ++covered;
  }
  return visible ? double(covered) / visible : 0.0;
}

}  // namespace

ImageCircle estimateImageCircle(const std::vector<cv::Mat>& images, const ImageCircleSettings& s) {
  const cv::Mat grey = combinedGrey(images);
  const int w = grey.cols, h = grey.rows;
  cv::Mat smooth, mask;
  cv::medianBlur(grey, smooth, 5);  // salt-and-pepper noise off the rim
  // The surround's level from the image corners (outside the disc on an omni camera); the disc
  // is what is clearly brighter. A global split (Otsu) would cut dark scene parts (a grey
  // ceiling at the rim) out of the disc.
  const int patch = std::max(4, std::min(w, h) / 20);
  cv::Mat corners;
  for (const cv::Rect& r :
       {cv::Rect(0, 0, patch, patch), cv::Rect(w - patch, 0, patch, patch),
        cv::Rect(0, h - patch, patch, patch), cv::Rect(w - patch, h - patch, patch, patch)})
    corners.push_back(smooth(r).clone().reshape(1, patch * patch));
  cv::Mat sorted;
  cv::sort(corners, sorted, cv::SORT_EVERY_COLUMN | cv::SORT_ASCENDING);
  const double background = sorted.at<std::uint8_t>(sorted.rows / 2);
  cv::Scalar mean, sd;
  cv::meanStdDev(corners, mean, sd);
  const double level = background + std::max(20.0, 4.0 * sd[0]);
  cv::threshold(smooth, mask, std::min(level, 254.0), 255, cv::THRESH_BINARY);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const auto largest = std::max_element(contours.begin(), contours.end(), [](auto& a, auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  const double minRadius = s.minRadiusFraction * std::min(w, h);
  if (largest == contours.end() ||
      cv::contourArea(*largest) < std::numbers::pi * minRadius * minRadius)
    throw ImageCircleError("image circle: no region brighter than the surround (grey level " +
                           fmt(background, 0) +
                           " in the image corners) large enough for a "
                           "mirror disc");

  std::vector<cv::Point2d> pts;
  for (const auto& p : *largest)
    if (p.x > 0 && p.y > 0 && p.x < w - 1 && p.y < h - 1) pts.emplace_back(p.x, p.y);
  if (pts.size() < 20)
    throw ImageCircleError(
        "image circle: the bright region has no boundary "
        "inside the image (no dark surround)");

  // RANSAC over three-point circles (seeded: the same images give the same circle).
  std::mt19937 rng(s.seed);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  Circle best;
  std::size_t bestCount = 0;
  for (int it = 0; it < s.ransacIterations; ++it) {
    Circle c;
    if (!circleThrough(pts[pick(rng)], pts[pick(rng)], pts[pick(rng)], c)) continue;
    if (c.r < minRadius || c.r > 2.0 * std::max(w, h)) continue;
    std::size_t n = 0;
    for (const auto& p : pts) n += c.distance(p) <= s.inlierThresholdPx;
    if (n > bestCount) {
      bestCount = n;
      best = c;
    }
  }
  if (bestCount < 3) throw ImageCircleError("image circle: no circle fits the bright region");
  auto in = inliersOf(pts, best, s.inlierThresholdPx);
  Circle c = geometricFit(in, kasaFit(in));
  in = inliersOf(pts, c, s.inlierThresholdPx);  // once more with the refined circle
  c = geometricFit(in, c);

  ImageCircle out;
  out.width = w;
  out.height = h;
  out.cx = c.cx;
  out.cy = c.cy;
  // Boundary pixels are the disc's outermost pixels; their centres lie half a pixel inside the
  // rim on average.
  out.radius = c.r + 0.5;
  out.edgePoints = int(pts.size());
  out.inliers = int(in.size());
  double ss = 0;
  for (const auto& p : in) ss += c.distance(p) * c.distance(p);
  out.rmsPx = in.empty() ? 0.0 : std::sqrt(ss / in.size());
  out.sectorCoverage = sectorCoverage(in, c, w, h);
  out.rimContrast = annulusMean(grey, c, c.r - 6, c.r - 2) - annulusMean(grey, c, c.r + 3, c.r + 7);

  const std::string found = " (circle centre (" + fmt(out.cx) + ", " + fmt(out.cy) +
                            ") px, radius " + fmt(out.radius) + " px)";
  const double fraction = double(out.inliers) / out.edgePoints;
  if (fraction < s.minInlierFraction)
    throw ImageCircleError("image circle: the bright region is not a disc: only " +
                           fmt(100 * fraction, 0) + " % of its boundary lies on a circle" + found);
  if (out.sectorCoverage < s.minSectorCoverage)
    throw ImageCircleError("image circle: the circle's boundary is seen along " +
                           fmt(100 * out.sectorCoverage, 0) +
                           " % of its visible rim only; not a mirror disc" + found);
  if (out.rimContrast < s.minRimContrast)
    throw ImageCircleError("image circle: no dark surround: the rim's brightness step is " +
                           fmt(out.rimContrast) + " grey levels (need " + fmt(s.minRimContrast) +
                           ")" + found);
  if (out.cx < 0 || out.cy < 0 || out.cx > w - 1 || out.cy > h - 1)
    throw ImageCircleError("image circle: the centre lies outside the image" + found);
  return out;
}

geometry::ParabolicOmniModel mirrorModel(const ImageCircle& circle,
                                         const geometry::ParabolicOmniModel& nominal,
                                         double maxCentreOffsetPx) {
  if (circle.width != circle.height)
    throw ImageCircleError("mirror: the omni image is " + std::to_string(circle.width) + "x" +
                           std::to_string(circle.height) +
                           "; the mirror model needs a square image centred on the disc (crop "
                           "it around the centre (" +
                           fmt(circle.cx) + ", " + fmt(circle.cy) + "))");
  geometry::ParabolicOmniModel m = nominal;
  m.size = circle.width;
  const double dx = circle.cx - m.centre(), dy = circle.cy - m.centre();
  if (std::hypot(dx, dy) > maxCentreOffsetPx)
    throw ImageCircleError("mirror: the disc's centre (" + fmt(circle.cx) + ", " + fmt(circle.cy) +
                           ") is " + fmt(std::hypot(dx, dy)) + " px from the image centre (" +
                           fmt(m.centre()) + ", " + fmt(m.centre()) +
                           "); centre the camera on the mirror or crop the image around the "
                           "disc's centre");
  // eq. 2.8: the rim is the highest elevation, r = h tan((90 deg + e_max) / 2).
  const double t =
      0.5 * (0.5 * std::numbers::pi + nominal.maxElevationDeg * std::numbers::pi / 180.0);
  m.h = circle.radius / std::tan(t);
  return m;
}

}  // namespace visnav::calibration
