#include "visnav/navigation/reactive_memory.h"

#include <algorithm>
#include <cmath>

#include "visnav/geometry/robot_pose.h"
#include "visnav/vision/time_to_contact_grid.h"

namespace visnav::navigation {

bool TexturelessPlane::covers(double yaw) const {
  return std::abs(geometry::wrapAngle(yaw - yawCentre)) <= halfWidth;
}

void ReactiveMemory::update(const vision::TimeToContactField& field, double robotYaw) {
  // Seen now, or within the last n cycles (sec. 3.3.3: "avoids them over the next n cycles").
  auto age = [&](bool seen, int& left, bool& remembered) {
    if (seen) {
      left = settings_.sideWallCycles;
      remembered = true;
    } else {
      remembered = left > 0;
      left = std::max(0, left - 1);
    }
  };
  age(field.sideWallLeft, left_, leftRemembered_);
  age(field.sideWallRight, right_, rightRemembered_);
  for (auto& p : planes_) {
    --p.cyclesLeft;
    // Sec. 3.3.2: forgotten when visual stimuli of sufficient confidence reemerge there.
    for (int c = 0; c < field.cols && p.cyclesLeft > 0; ++c) {
      if (!p.covers(robotYaw + field.columnDirectionRad[std::size_t(c)])) continue;
      for (int r = 0; r < field.rows; ++r)
        if (field.at(r, c).confidence >= settings_.reemergeConfidence) {
          p.cyclesLeft = 0;
          break;
        }
    }
  }
  planes_.erase(std::remove_if(planes_.begin(), planes_.end(),
                               [](const TexturelessPlane& p) { return p.cyclesLeft <= 0; }),
                planes_.end());
}

void ReactiveMemory::rememberTexturelessPlane(double robotYaw, double halfWidth) {
  if (settings_.texturelessPlaneCycles <= 0) return;
  planes_.push_back({geometry::wrapAngle(robotYaw), halfWidth, settings_.texturelessPlaneCycles});
}

bool ReactiveMemory::intoTexturelessPlane(double yaw) const {
  return std::any_of(planes_.begin(), planes_.end(),
                     [&](const TexturelessPlane& p) { return p.covers(yaw); });
}

std::vector<char> ReactiveMemory::allowedColumns(const vision::TimeToContactField& field,
                                                 double robotYaw) const {
  std::vector<char> allowed(std::size_t(field.cols), 1);
  const int half = field.cols / 2;
  for (int c = 0; c < field.cols; ++c) {
    const auto j = std::size_t(c);
    if (j < field.excluded.size() && field.excluded[j]) allowed[j] = 0;
    // A remembered side wall: its half and the neighbouring column (sec. 3.3.3).
    if (leftRemembered_ && c <= half) allowed[j] = 0;
    if (rightRemembered_ && c >= field.cols - half - 1) allowed[j] = 0;
    if (j < field.columnDirectionRad.size() &&
        intoTexturelessPlane(robotYaw + field.columnDirectionRad[j]))
      allowed[j] = 0;
  }
  // Both sides remembered: the memory cannot tell where to go, the field's own exclusions do.
  if (std::none_of(allowed.begin(), allowed.end(), [](char a) { return a; }))
    for (int c = 0; c < field.cols; ++c)
      allowed[std::size_t(c)] =
          !(std::size_t(c) < field.excluded.size() && field.excluded[std::size_t(c)]);
  return allowed;
}

void ReactiveMemory::reset() {
  left_ = right_ = 0;
  leftRemembered_ = rightRemembered_ = false;
  planes_.clear();
}

std::optional<int> chooseHeadingColumn(const vision::TimeToContactField& field,
                                       const std::vector<char>& allowed, double turnWeight,
                                       double offset) {
  const int cols = field.cols;
  if (cols <= 0 || int(field.columnTtc.size()) != cols) return std::nullopt;
  std::vector<double> gain(std::size_t(cols), 0.0);
  double leftGain = 0.0, rightGain = 0.0;
  const int half = cols / 2;
  for (int c = 0; c < cols; ++c) {
    const auto j = std::size_t(c);
    if (allowed[j]) gain[j] = field.columnTtc[j] * field.columnConfidence[j];
    if (c < cols - half) leftGain += gain[j];
    if (c >= half) rightGain += gain[j];
  }
  auto choose = [&](int from, int to) -> std::optional<int> {
    double best = -1e300;
    std::optional<int> column;
    for (int c = from; c < to; ++c) {
      const auto j = std::size_t(c);
      if (!allowed[j] || gain[j] <= 0.0) continue;
      const double score =
          gain[j] - turnWeight * std::abs(field.columnDirectionRad[j] + offset);  // eq. 3.6 fixed
      if (score > best) best = score, column = c;
    }
    return column;
  };
  const bool left = leftGain >= rightGain;
  auto column = left ? choose(0, cols - half) : choose(half, cols);
  if (!column) column = left ? choose(half, cols) : choose(0, cols - half);
  return column;
}

}  // namespace visnav::navigation
