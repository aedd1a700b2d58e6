#include "visnav/vision/time_to_contact_grid.h"

#include <algorithm>
#include <cmath>

#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {

struct CellData {
  std::vector<cv::Point2f> position, velocity;
  std::vector<double> pairTtc;  // per-pair estimates ttc_nv for eq. 3.5 (approaching ones)
  int receding = 0;             // per-pair estimates with divergence <= 0 (no finite ttc)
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
      // An estimate whose divergence is <= 0 has no finite, positive ttc: it lies farther than
      // any sigma from the cell's mean and adds 0 to eq. 3.5 (but counts in m). Clamping it to
      // maxTtc instead would make every receding estimate of a cell equal, i.e. perfectly
      // consistent (confidence 1) - that is what occlusion edges produce (errata, eq. 3.5).
      auto estimate = [&](double divergence) {
        if (divergence > 0)
          d.pairTtc.push_back(std::min(2.0 / divergence, s.maxTtc));
        else if (s.recedingAsMaxTtc)
          d.pairTtc.push_back(s.maxTtc);
        else
          ++d.receding;
      };
      for (double t : termU) estimate(t + meanV);
      for (double t : termV) estimate(t + meanU);
      sum = meanU + meanV;
    }
    if (cell.pairs < s.minPairs) {
      d.pairTtc.clear();
      d.receding = 0;
      cell.pairs = 0;
      continue;
    }
    // eq. 3.3 as printed normalises by 1/n (n = vectors); fixed: by the number of pairs used.
    cell.divergence = s.literalDivergence ? sumLiteral / double(n) : sum;
    if (!s.literalDivergence && !s.recedingAsMaxTtc && !(cell.divergence > 0)) {
      // The cell does not approach: under forward motion with the rotation purged a static
      // scene only does that at occlusion edges (near object before a far one) or within the
      // noise. It has no time to contact value: ttc 0, confidence 0, as an empty cell (sec.
      // 3.3.2 "if there are no time to contact values ... assigned to zero"; errata eq. 3.5).
      cell.receding = true;
      d.pairTtc.clear();
      d.receding = 0;
      continue;
    }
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
    const int m = int(est.size()) + data[i].receding;  // all estimates of the cell
    if (est.empty()) continue;  // none approaching (or an empty cell): confidence 0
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
    cell.confidence = s.literalConfidence ? conf / std::max(1, cell.vectors) : conf / double(m);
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
  // Gain of a column (eq. 3.6: ttc_avg * conf_avg); excluded columns have none. Sec. 3.3.3:
  // "the gains of the two lateral planes on the left and the right contribute towards the final
  // gain ... The robot turns in the direction of the region with the highest overall gain": the
  // half with the larger summed gain is chosen first, then the column within it (errata).
  std::vector<double> gain(std::size_t(s.cols), 0.0);
  double leftGain = 0.0, rightGain = 0.0;
  const int half = s.cols / 2;  // left half: columns [0, cols - half), right: [half, cols)
  for (int c = 0; c < s.cols; ++c) {
    const auto j = std::size_t(c);
    if (!out.excluded[j]) gain[j] = out.columnTtc[j] * out.columnConfidence[j];
    if (c < s.cols - half) leftGain += gain[j];
    if (c >= half) rightGain += gain[j];
  }
  out.leftGain = leftGain;
  out.rightGain = rightGain;
  auto choose = [&](int from, int to) {
    double best = -1e300;
    int column = -1;
    for (int c = from; c < to; ++c) {
      const auto j = std::size_t(c);
      if (out.excluded[j] || out.columnConfidence[j] <= 0.0) continue;
      const double score = gain[j] - s.turnWeight * std::abs(out.columnDirectionRad[j]);  // eq. 3.6
      if (score > best) best = score, column = c;
    }
    return column;
  };
  if (!s.hemisphereChoice) {
    out.headingColumn = choose(0, s.cols);
  } else {
    const bool left = leftGain >= rightGain;
    out.headingColumn = left ? choose(0, s.cols - half) : choose(half, s.cols);
    if (out.headingColumn < 0)  // the better half has no usable column: try the other one
      out.headingColumn = left ? choose(half, s.cols) : choose(0, s.cols - half);
  }
  out.turnAround = out.headingColumn < 0;
  if (!out.turnAround) out.headingRad = out.columnDirectionRad[std::size_t(out.headingColumn)];
  return out;
}

}  // namespace visnav::vision
