#include "visnav/vision/time_to_contact_grid.h"

#include <algorithm>
#include <cmath>

#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {

struct CellData {
  std::vector<cv::Point2f> position, velocity;
  std::vector<double> pairTtc;  // per-pair estimates ttc_nv for eq. 3.5
};

}  // namespace

TimeToContactGrid::TimeToContactGrid(TimeToContactGridSettings settings) : settings_(settings) {
  if (settings_.cols < 1 || settings_.rows < 1) throw VisionError("TimeToContactGrid: empty grid");
}

TimeToContactField TimeToContactGrid::compute(const FlowField& flow,
                                              const geometry::CameraIntrinsics& view) const {
  const auto& s = settings_;
  TimeToContactField out;
  out.rows = s.rows;
  out.cols = s.cols;
  out.cells.assign(std::size_t(s.rows * s.cols), {});
  const double cellW = double(view.width) / s.cols, cellH = double(view.height) / s.rows;
  std::vector<CellData> data(out.cells.size());
  if (flow.dt > 0 && std::isfinite(flow.dt)) {
    for (const auto& f : flow.vectors) {
      const cv::Point2f mid = 0.5f * (f.from + f.to);
      const int c = int(std::floor(mid.x / cellW)), r = int(std::floor(mid.y / cellH));
      if (c < 0 || r < 0 || c >= s.cols || r >= s.rows) continue;
      auto& d = data[std::size_t(r * s.cols + c)];
      d.position.push_back(mid);
      d.velocity.push_back(f.displacement() * float(1.0 / flow.dt));
    }
  }
  // Per cell: divergence over the pairing window (eq. 3.3 fixed), ttc = 2 / divergence (eq. 3.2,
  // A.10).
  const double minDu = s.minSeparationFraction * cellW, minDv = s.minSeparationFraction * cellH;
  std::vector<double> allTtc;
  for (std::size_t i = 0; i < data.size(); ++i) {
    auto& d = data[i];
    auto& cell = out.cells[i];
    cell.vectors = int(d.position.size());
    double sum = 0.0;
    const std::size_t n = d.position.size();
    // Each pair contributes its du-term where |du| is large enough and its dv-term where |dv|
    // is: a near-vertical pair says nothing about d(u_dot)/du but a lot about d(v_dot)/dv.
    double sumU = 0.0, sumV = 0.0, sumLiteral = 0.0;
    int pairsU = 0, pairsV = 0;
    std::vector<double> termU, termV;
    for (std::size_t a = 0; a + 1 < n; ++a) {
      for (std::size_t b = a + 1; b < n; ++b) {
        const double du = d.position[a].x - d.position[b].x, dv = d.position[a].y - d.position[b].y;
        const double tu = (d.velocity[a].x - d.velocity[b].x) / du;  // eq. 3.3, one pair
        const double tv = (d.velocity[a].y - d.velocity[b].y) / dv;
        if (s.literalDivergence) {
          if (std::isfinite(tu + tv)) {  // literal reading: du or dv == 0 is a division by zero
            sumLiteral += tu + tv;
            ++cell.pairs;
            d.pairTtc.push_back(tu + tv > 0 ? std::min(2.0 / (tu + tv), s.maxTtc) : s.maxTtc);
          }
          continue;
        }
        if (std::abs(du) >= minDu) sumU += tu, ++pairsU, termU.push_back(tu);
        if (std::abs(dv) >= minDv) sumV += tv, ++pairsV, termV.push_back(tv);
      }
    }
    if (!s.literalDivergence) {
      cell.pairs = std::min(pairsU, pairsV);
      // Per-pair estimates for eq. 3.5: each u-term paired with the cell's mean v-term and
      // vice versa, so that every estimate is a full divergence.
      const double meanU = pairsU ? sumU / pairsU : 0.0, meanV = pairsV ? sumV / pairsV : 0.0;
      for (double t : termU)
        d.pairTtc.push_back(t + meanV > 0 ? std::min(2.0 / (t + meanV), s.maxTtc) : s.maxTtc);
      for (double t : termV)
        d.pairTtc.push_back(t + meanU > 0 ? std::min(2.0 / (t + meanU), s.maxTtc) : s.maxTtc);
      sum = meanU + meanV;
    }
    if (cell.pairs < s.minPairs) {
      d.pairTtc.clear();
      cell.pairs = 0;
      continue;
    }
    // eq. 3.3 as printed normalises by 1/n (n = vectors); fixed: by the number of pairs used.
    cell.divergence = s.literalDivergence ? sumLiteral / double(n) : sum;
    cell.ttc = cell.divergence > 0 ? std::min(2.0 / cell.divergence, s.maxTtc) : s.maxTtc;
    allTtc.insert(allTtc.end(), d.pairTtc.begin(), d.pairTtc.end());
  }
  // sigma of eq. 3.5: the standard deviation of the whole data set (all estimates of the frame),
  // so homogeneous cells get more confidence than spread-out ones.
  double sigma = 0.0;
  if (allTtc.size() > 1) {
    double mean = 0.0;
    for (double t : allTtc) mean += t;
    mean /= double(allTtc.size());
    for (double t : allTtc) sigma += (t - mean) * (t - mean);
    sigma = std::sqrt(sigma / double(allTtc.size() - 1));
  }
  for (std::size_t i = 0; i < data.size(); ++i) {
    const auto& est = data[i].pairTtc;
    auto& cell = out.cells[i];
    if (est.empty()) continue;
    double mu = 0.0;
    for (double t : est) mu += t;
    mu /= double(est.size());
    double conf = 0.0;
    for (double t : est) {
      const double dev = t - mu;
      if (sigma <= 0.0) {
        conf += 1.0;
      } else if (s.literalConfidence ? dev < sigma : std::abs(dev) < sigma) {
        conf += 1.0 - std::abs(dev) / sigma;  // eq. 3.5
      }
    }
    // Literal eq. 3.5 divides by n (flow vectors) a sum over m pair estimates; fixed: by m.
    cell.confidence =
        s.literalConfidence ? conf / std::max(1, cell.vectors) : conf / double(est.size());
  }

  // Column aggregation, side-wall rule (sec. 3.3.3 fixed) and heading choice (eq. 3.6 fixed).
  out.columnTtc.assign(std::size_t(s.cols), 0.0);
  out.columnConfidence.assign(std::size_t(s.cols), 0.0);
  out.columnDirectionRad.assign(std::size_t(s.cols), 0.0);
  out.excluded.assign(std::size_t(s.cols), 0);
  for (int c = 0; c < s.cols; ++c) {
    for (int r = 0; r < s.rows; ++r) {
      out.columnTtc[std::size_t(c)] += out.at(r, c).ttc / s.rows;
      out.columnConfidence[std::size_t(c)] += out.at(r, c).confidence / s.rows;
    }
    const double u = (c + 0.5) * cellW - 0.5;
    out.columnDirectionRad[std::size_t(c)] = std::atan((view.cx - u) / view.fx);
  }
  auto sideWall = [&](int from, int to) {
    int zero = 0;
    for (int c = from; c < to; ++c) zero += out.columnConfidence[std::size_t(c)] <= 0.0;
    if (zero <= s.sideWallColumns) return false;
    for (int c = from; c < to; ++c) {
      if (out.columnConfidence[std::size_t(c)] > 0.0) continue;
      for (int k = std::max(0, c - 1); k <= std::min(s.cols - 1, c + 1); ++k)
        out.excluded[std::size_t(k)] = 1;
    }
    return true;
  };
  out.sideWallLeft = sideWall(0, s.cols / 2);
  out.sideWallRight = sideWall(s.cols - s.cols / 2, s.cols);
  double best = -1e300;
  for (int c = 0; c < s.cols; ++c) {
    const auto j = std::size_t(c);
    if (out.excluded[j] || out.columnConfidence[j] <= 0.0) continue;
    const double score = out.columnTtc[j] * out.columnConfidence[j] -
                         s.turnWeight * std::abs(out.columnDirectionRad[j]);  // eq. 3.6 fixed
    if (score > best) {
      best = score;
      out.headingColumn = c;
    }
  }
  out.turnAround = out.headingColumn < 0;
  if (!out.turnAround) out.headingRad = out.columnDirectionRad[std::size_t(out.headingColumn)];
  return out;
}

}  // namespace visnav::vision
