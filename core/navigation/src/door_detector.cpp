#include "visnav/navigation/door_detector.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "door_lines.h"
#include "visnav/navigation/navigation_error.h"
#include "visnav/vision/omni_perspective_view.h"

namespace visnav::navigation {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Azimuth (robot frame, + left) and elevation (+ up) of pixel (u, v) of a pitched camera.
struct Ray {
  double azimuth, elevation;
};
Ray rayOf(const LevelCamera& c, double u, double v) {
  const double x = (u - c.k.cx) / c.k.fx, y = (v - c.k.cy) / c.k.fy;
  // Camera axes in the level frame (x right, y down, z forward) for a pitch up by p.
  const double cp = std::cos(c.pitch), sp = std::sin(c.pitch);
  const double lx = x, ly = y * cp - sp, lz = y * sp + cp;
  return {c.yaw + std::atan2(-lx, lz), std::atan2(-ly, std::hypot(lx, lz))};
}

bool inside(const cv::Mat& valid, double u, double v) {
  const int x = int(std::lround(u)), y = int(std::lround(v));
  if (x < 0 || y < 0 || x >= valid.cols || y >= valid.rows) return false;
  return valid.at<uchar>(y, x) != 0;
}

/// One post of a candidate frame: its range and lintel height from the camera geometry.
struct Post {
  bool ok = false;
  bool footVisible = false;
  double range = 0, topHeight = 0, azimuth = 0;
};

Post measurePost(const detail::VerticalLine& l, const LevelCamera& cam, const cv::Mat& valid,
                 const DoorDetectorOptions& o) {
  Post p;
  const int margin = 4;
  if (!inside(valid, l.u, l.vTop - margin)) return p;  // the top is cut off: no lintel seen
  const Ray top = rayOf(cam, l.u, l.vTop), foot = rayOf(cam, l.u, l.vBottom);
  p.azimuth = rayOf(cam, l.u, 0.5 * (l.vTop + l.vBottom)).azimuth;
  p.footVisible = inside(valid, l.u, l.vBottom + margin);
  if (p.footVisible) {
    if (foot.elevation > -1.0 * kDeg) return p;  // a foot on the floor lies below the horizon
    p.range = cam.height / std::tan(-foot.elevation);
    p.topHeight = cam.height + p.range * std::tan(top.elevation);
    if (p.topHeight < o.minTopHeight || p.topHeight > o.maxTopHeight) return p;
  } else {
    if (top.elevation < 1.0 * kDeg) return p;
    p.range = (o.assumedTopHeight - cam.height) / std::tan(top.elevation);
    p.topHeight = o.assumedTopHeight;
    // The floor at that range must indeed be hidden below the cut-off (within 2 deg).
    if (-std::atan(cam.height / p.range) > foot.elevation + 2.0 * kDeg) return p;
  }
  p.ok = p.range > 0.3 && p.range < o.maxRange;
  return p;
}

Eigen::Vector2d floorPoint(double range, double azimuth) {
  return {range * std::sin(azimuth), range * std::cos(azimuth)};
}

double intervalOverlap(const DoorDetection& a, const DoorDetection& b) {
  const double lo = std::max(a.bearingRight, b.bearingRight);
  const double hi = std::min(a.bearingLeft, b.bearingLeft);
  const double shorter = std::min(a.bearingLeft - a.bearingRight, b.bearingLeft - b.bearingRight);
  return shorter > 0 ? std::max(0.0, hi - lo) / shorter : 0.0;
}

/// A lintel seen obliquely slopes in the image, and the posts' upper ends need not lie on the
/// same edge of it (one post's outer edge ends at its top, the other's inner edge at its lower
/// side): when the straight check fails, the line is searched with each end moved up to
/// lintelSweep of the shorter post's span (at most lintelSweepMaxPx) and must then be backed
/// by minSweptTopSupport of its columns within +-1 row.
bool slopedLintel(const cv::Mat& edges, const detail::VerticalLine& l,
                  const detail::VerticalLine& r, const DoorDetectorOptions& o) {
  if (std::abs(l.vTop - r.vTop) <= o.minLintelSlopePx) return false;
  const double reach =
      std::clamp(o.lintelSweep * std::min(l.span(), r.span()), 3.0, o.lintelSweepMaxPx);
  for (double dl = -reach; dl <= reach; dl += 2)
    for (double dr = -reach; dr <= reach; dr += 2)
      if (detail::edgeSupport(edges, {l.u + 2, l.vTop + dl}, {r.u - 2, r.vTop + dr}, 1) >=
          o.minSweptTopSupport)
        return true;
  return false;
}

/// A door seen through a nearer doorway (from inside a room, a door across the corridor): its
/// posts lie inside the nearer frame's, and it is a single frame standing on the floor (both
/// feet ranged) more than 1 m behind it. Such a candidate is not suppressed by the nearer one.
bool seenThrough(const DoorDetection& c, const DoorDetection& k) {
  return !c.isDouble && c.footVisible && c.range > k.range + 1.0 &&
         c.bearingLeft < k.bearingLeft - 0.5 * kDeg && c.bearingRight > k.bearingRight + 0.5 * kDeg;
}

}  // namespace

std::vector<DoorDetection> detectDoors(const cv::Mat& image, const LevelCamera& camera,
                                       const DoorDetectorOptions& o, const cv::Mat& validIn) {
  if (image.empty() || (image.type() != CV_8UC3 && image.type() != CV_8UC1))
    throw NavigationError("door detector: the image must be BGR8 or grey, non-empty");
  if (image.cols != camera.k.width || image.rows != camera.k.height)
    throw NavigationError("door detector: image " + std::to_string(image.cols) + "x" +
                          std::to_string(image.rows) + " does not match the camera's " +
                          std::to_string(camera.k.width) + "x" + std::to_string(camera.k.height));
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;
  cv::Mat valid = validIn.empty() ? cv::Mat(image.size(), CV_8UC1, cv::Scalar(255)) : validIn;
  // Image processing: edges (Canny's non-maximum suppression leaves them one pixel thin),
  // without the border of the valid region.
  cv::Mat edges;
  cv::GaussianBlur(grey, grey, cv::Size(3, 3), 0.8);
  cv::Canny(grey, edges, o.cannyLow, o.cannyHigh, 3, true);
  if (!validIn.empty()) {
    cv::Mat inner;
    cv::erode(valid, inner, cv::Mat(), cv::Point(-1, -1), 3);
    edges &= inner;
  }
  // Line processing: linked chains -> segments -> merged vertical post lines.
  const auto segments =
      detail::splitIntoSegments(detail::linkEdges(edges), o.lineTolerancePx, o.minSegmentPx);
  auto lines =
      detail::mergeVerticals(segments, o.verticalToleranceDeg, o.mergeOffsetPx, o.mergeGapPx);
  std::erase_if(lines, [&](const detail::VerticalLine& l) {
    return l.span() < o.minPostPx || l.coverage() < o.minPostCoverage;
  });
  std::sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) { return a.u < b.u; });
  std::vector<Post> posts;
  for (const auto& l : lines) posts.push_back(measurePost(l, camera, valid, o));

  // Door frame recognition: pairs of posts joined by a top segment, simple or double pattern.
  std::vector<DoorDetection> candidates;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!posts[i].ok) continue;
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      if (!posts[j].ok || lines[j].u - lines[i].u < o.minSeparationPx) continue;
      const auto &l = lines[i], &r = lines[j];
      const Post &pl = posts[i], &pr = posts[j];
      if (std::abs(pl.topHeight - pr.topHeight) > 0.25) continue;
      const Eigen::Vector2d fl = floorPoint(pl.range, pl.azimuth),
                            fr = floorPoint(pr.range, pr.azimuth);
      const double width = (fl - fr).norm();
      // Obliqueness: the angle between the door's normal and the line of sight to its centre.
      const Eigen::Vector2d centre = 0.5 * (fl + fr), along = (fl - fr) / std::max(1e-9, width);
      const double oblique =
          std::acos(std::min(1.0, std::abs(along.x() * centre.y() - along.y() * centre.x()) /
                                      std::max(1e-9, centre.norm())));
      if (oblique > o.maxObliqueDeg * kDeg) continue;
      const bool single = width >= o.minSingleWidth && width <= o.maxSingleWidth;
      const bool dbl = width >= o.minDoubleWidth && width <= o.maxDoubleWidth;
      if (!single && !dbl) continue;
      // The top segment joins the posts' upper ends (either end may stop short of it).
      const double hi = std::min(l.vTop, r.vTop), lo = std::max(l.vTop, r.vTop);
      const double support =
          std::max({detail::edgeSupport(edges, {l.u + 2, l.vTop}, {r.u - 2, r.vTop}, 2),
                    detail::edgeSupport(edges, {l.u + 2, hi}, {r.u - 2, hi}, 2),
                    detail::edgeSupport(edges, {l.u + 2, lo}, {r.u - 2, lo}, 2)});
      if (support < o.minTopSupport && !slopedLintel(edges, l, r, o)) continue;
      // The posts end at the lintel: no edge continues straight up from their tops.
      const double ext = std::max(6.0, 0.25 * (std::max(l.vBottom, r.vBottom) - hi));
      const double aboveL = detail::verticalSupport(edges, l.uTop, l.vTop - ext, l.vTop - 3, 1),
                   aboveR = detail::verticalSupport(edges, r.uTop, r.vTop - ext, r.vTop - 3, 1);
      if (std::max(aboveL, aboveR) > o.maxPostExtension) continue;
      DoorDetection d;
      d.view = "pan-tilt";
      d.uLeft = l.u;
      d.uRight = r.u;
      d.vTop = 0.5 * (l.vTop + r.vTop);
      d.vBottomLeft = l.vBottom;
      d.vBottomRight = r.vBottom;
      d.footVisible = pl.footVisible && pr.footVisible;
      d.bearingLeft = pl.azimuth;
      d.bearingRight = pr.azimuth;
      d.bearing = rayOf(camera, 0.5 * (l.u + r.u), d.vTop).azimuth;
      d.range = 0.5 * (pl.range + pr.range);
      d.width = width;
      d.isDouble = dbl;
      const double coverage = std::min(l.coverage(), r.coverage());
      const double heightFit =
          1.0 -
          std::min(1.0, std::abs(0.5 * (pl.topHeight + pr.topHeight) - o.assumedTopHeight) / 0.3);
      d.confidence = 0.5 * support + 0.3 * std::min(1.0, coverage) + 0.2 * heightFit;
      candidates.push_back(d);
    }
  }
  // A double frame is two leaves under one lintel: a single frame that shares one post with it
  // must end at its middle (the seam). Otherwise the wide pair is a door plus something beside
  // it. Nor may a single frame cover most of it (>= 70 % of its columns): then one of its posts
  // stands inside a door (an open leaf's edge, a jamb seen beside the post) — a true double
  // frame is >= 1.35 m wide, its single-width pairs (<= 1.1 m) end at its seam.
  const auto falseDouble = [&](const DoorDetection& d) {
    if (!d.isDouble) return false;
    const double mid = 0.5 * (d.uLeft + d.uRight), span = d.uRight - d.uLeft;
    return std::any_of(candidates.begin(), candidates.end(), [&](const DoorDetection& s) {
      if (s.isDouble) return false;
      const bool left = std::abs(s.uLeft - d.uLeft) <= 3,
                 right = std::abs(s.uRight - d.uRight) <= 3;
      const double cover = std::max(0.0, std::min(s.uRight, d.uRight) - std::max(s.uLeft, d.uLeft));
      if (!(left && right) && cover >= 0.7 * span) return true;
      if (left == right) return false;
      const double inner = left ? s.uRight : s.uLeft;
      return inner < d.uRight - 3 && inner > d.uLeft + 3 && std::abs(inner - mid) > 0.15 * span;
    });
  };
  // Decided on the full candidate list first, then removed (the predicate reads the list).
  std::vector<char> drop;
  for (const auto& c : candidates) drop.push_back(falseDouble(c) ? 1 : 0);
  std::size_t next = 0;
  std::erase_if(candidates, [&](const DoorDetection&) { return drop[next++] != 0; });
  // One frame per door: double patterns first (a double door also contains single-width
  // pairs), then the widest (a door's posts beat a post paired with an open leaf's edge or a
  // room corner seen through the doorway); overlapping candidates are suppressed, except a door
  // seen through the nearer doorway.
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    if (a.isDouble != b.isDouble) return a.isDouble;
    return a.uRight - a.uLeft > b.uRight - b.uLeft;
  });
  std::vector<DoorDetection> out;
  for (const auto& c : candidates)
    if (std::none_of(out.begin(), out.end(), [&](const auto& k) {
          return intervalOverlap(c, k) > 0.4 && !seenThrough(c, k);
        }))
      out.push_back(c);
  return out;
}

struct OmniDoorDetector::Impl {
  Options options;
  double height;
  std::vector<vision::OmniPerspectiveView> views;
  std::vector<cv::Mat> valid;
};

OmniDoorDetector::OmniDoorDetector(const geometry::ParabolicOmniModel& model, double omniHeight)
    : OmniDoorDetector(model, omniHeight, Options{}) {}

OmniDoorDetector::OmniDoorDetector(const geometry::ParabolicOmniModel& model, double omniHeight,
                                   Options options)
    : impl_(std::make_unique<Impl>()) {
  if (options.views < 1) throw NavigationError("omni door detector: views must be >= 1");
  impl_->options = options;
  impl_->height = omniHeight;
  const cv::Mat white(model.size, model.size, CV_8UC1, cv::Scalar(255));
  for (int i = 0; i < options.views; ++i) {
    vision::PerspectiveViewSpec spec;
    spec.name = "omni " + std::to_string(int(std::lround(360.0 * i / options.views)));
    spec.azimuthDeg = 360.0 * i / options.views;
    spec.horizontalOpeningDeg = options.openingDeg;
    spec.size = options.size;
    impl_->views.emplace_back(model, spec);
    impl_->valid.push_back(impl_->views.back().reconstruct(white) > 0);
  }
}

OmniDoorDetector::~OmniDoorDetector() = default;
OmniDoorDetector::OmniDoorDetector(OmniDoorDetector&&) noexcept = default;
OmniDoorDetector& OmniDoorDetector::operator=(OmniDoorDetector&&) noexcept = default;

const OmniDoorDetector::Options& OmniDoorDetector::options() const {
  return impl_->options;
}

std::vector<DoorDetection> OmniDoorDetector::detect(const cv::Mat& omni) const {
  DoorDetectorOptions detector = impl_->options.detector;
  detector.maxRange = std::min(detector.maxRange, impl_->options.maxRange);
  std::vector<DoorDetection> all;
  for (std::size_t i = 0; i < impl_->views.size(); ++i) {
    const auto& view = impl_->views[i];
    LevelCamera cam{view.intrinsics(), impl_->height, 0.0, view.spec().azimuthDeg * kDeg};
    for (auto d : detectDoors(view.reconstruct(omni), cam, detector, impl_->valid[i])) {
      d.view = view.spec().name;
      d.bearingLeft = std::remainder(d.bearingLeft, 2 * std::numbers::pi);
      d.bearingRight =
          d.bearingLeft - std::remainder(d.bearingLeft - d.bearingRight, 2 * std::numbers::pi);
      d.bearing = std::remainder(d.bearing, 2 * std::numbers::pi);
      all.push_back(d);
    }
  }
  // The same door seen in two overlapping views, or a part of it: keep the widest detection
  // (the part is a post paired with a line inside the doorway).
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    if (a.isDouble != b.isDouble) return a.isDouble;
    return a.bearingLeft - a.bearingRight > b.bearingLeft - b.bearingRight;
  });
  std::vector<DoorDetection> out;
  for (const auto& d : all) {
    const bool same = std::any_of(out.begin(), out.end(), [&](const DoorDetection& k) {
      // Compare in k's frame of angles (both intervals are shorter than pi): shift d's posts by
      // whole turns next to k's left post (k.bearing is wrapped on its own, k's posts are not:
      // a door straddling +-180 deg was never merged before).
      DoorDetection shifted = d;
      const double shift = std::remainder(d.bearingLeft - k.bearingLeft, 2 * std::numbers::pi) -
                           (d.bearingLeft - k.bearingLeft);
      shifted.bearingLeft += shift;
      shifted.bearingRight += shift;
      return intervalOverlap(shifted, k) > 0.4 && !seenThrough(shifted, k);
    });
    if (!same) out.push_back(d);
  }
  return out;
}

}  // namespace visnav::navigation
