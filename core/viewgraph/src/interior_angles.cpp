#include "visnav/viewgraph/interior_angles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace visnav::viewgraph {

namespace {

double angleAt(const cv::Point2f& p, const cv::Point2f& q, const cv::Point2f& r) {
  const double ux = q.x - p.x, uy = q.y - p.y, vx = r.x - p.x, vy = r.y - p.y;
  if ((ux == 0 && uy == 0) || (vx == 0 && vy == 0)) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / std::numbers::pi;
}

}  // namespace

Eigen::Vector3d interiorAngles(const cv::Point2f& a, const cv::Point2f& b, const cv::Point2f& c) {
  return {angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)};
}

double interiorAngleVariance(const cv::Point2f& a, const cv::Point2f& b, const cv::Point2f& c) {
  const auto squared = [](const cv::Point2f& p, const cv::Point2f& q) {
    const double dx = p.x - q.x, dy = p.y - q.y;
    return dx * dx + dy * dy;
  };
  const double a2 = squared(b, c), b2 = squared(a, c), c2 = squared(a, b);
  if (!(a2 > 0 && b2 > 0 && c2 > 0)) return std::numeric_limits<double>::quiet_NaN();
  const double rad2 =
      2.0 * (1.0 / a2 + 1.0 / b2 + 1.0 / c2) + (a2 * a2 + b2 * b2 + c2 * c2) / (a2 * b2 * c2);
  const double deg = 180.0 / std::numbers::pi;
  return rad2 * deg * deg;
}

namespace {

void gridTriangles(const std::vector<cv::Point2f>& points, int cells, const TriangleSettings& s,
                   std::vector<std::array<int, 3>>& out) {
  float x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double cell = std::max(x1 - x0, y1 - y0) / cells;
  if (!(cell > 0)) return;
  const int nx = std::max(1, int(std::ceil((x1 - x0) / cell - 1e-9)));
  const int ny = std::max(1, int(std::ceil((y1 - y0) / cell - 1e-9)));
  // The representative of each cell: the point nearest its centre (lowest index on a tie).
  std::vector<int> rep(std::size_t(nx * ny), -1);
  std::vector<double> best(rep.size(), std::numeric_limits<double>::infinity());
  for (int i = 0; i < int(points.size()); ++i) {
    const int cx = std::clamp(int((points[i].x - x0) / cell), 0, nx - 1);
    const int cy = std::clamp(int((points[i].y - y0) / cell), 0, ny - 1);
    const double dx = points[i].x - (x0 + (cx + 0.5) * cell);
    const double dy = points[i].y - (y0 + (cy + 0.5) * cell);
    const std::size_t k = std::size_t(cy * nx + cx);
    if (dx * dx + dy * dy < best[k]) best[k] = dx * dx + dy * dy, rep[k] = i;
  }
  const auto at = [&](int cx, int cy) { return rep[std::size_t(cy * nx + cx)]; };
  const auto add = [&](int a, int b, int c) {
    if (int(out.size()) >= s.maxTriangles) return;
    const Eigen::Vector3d ang = interiorAngles(points[a], points[b], points[c]);
    if (ang.allFinite() && ang.minCoeff() >= s.minAngleDeg && ang.maxCoeff() <= s.maxAngleDeg)
      out.push_back({a, b, c});
  };
  const auto dist2 = [&](int a, int b) {
    const double dx = points[a].x - points[b].x, dy = points[a].y - points[b].y;
    return dx * dx + dy * dy;
  };
  for (int cy = 0; cy + 1 < ny; ++cy)
    for (int cx = 0; cx + 1 < nx; ++cx) {
      const int a = at(cx, cy), b = at(cx + 1, cy), c = at(cx, cy + 1), d = at(cx + 1, cy + 1);
      const int present = (a >= 0) + (b >= 0) + (c >= 0) + (d >= 0);
      if (present == 4) {
        if (dist2(a, d) <= dist2(b, c)) {
          add(a, b, d), add(a, d, c);
        } else {
          add(a, b, c), add(b, d, c);
        }
      } else if (present == 3) {
        std::array<int, 3> t{};
        int n = 0;
        for (const int v : {a, b, d, c})
          if (v >= 0) t[std::size_t(n++)] = v;
        add(t[0], t[1], t[2]);
      }
    }
}

}  // namespace

std::vector<std::array<int, 3>> equilateralTriangles(const std::vector<cv::Point2f>& points,
                                                     const TriangleSettings& s) {
  std::vector<std::array<int, 3>> out;
  if (points.size() < 3) return out;
  for (const int cells : s.gridCells)
    if (cells >= 1) gridTriangles(points, cells, s, out);
  return out;
}

}  // namespace visnav::viewgraph
