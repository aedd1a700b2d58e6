#pragma once
// The local spatial memory of the reactive layers (thesis sec. 3.3.2-3.3.3):
//   side-wall memory: "remembers side walls or obstacles detected at previous instances and
//     avoids them over the next n control cycles" — a side wall seen by the ttc grid (more than
//     three zero-confidence columns on one side) keeps that side's columns and their neighbours
//     out of the heading choice for n perception cycles after it was last seen;
//   textureless-plane memory: "planes without texture are abstracted as obstacles and stored in
//     a local spatial memory until visual stimuli evaluated with sufficient confidence reemerge
//     for this region" — a textureless field that filled the frontal view is stored as a sector
//     of odometry headings; headings into it are refused until confident cells are seen there
//     again, or n cycles have passed.
// The turn-around layer writes it (it is stepped first, being the highest layer), obstacle
// avoidance reads it. A cycle is one new perception frame.

#include <optional>
#include <vector>

namespace visnav::vision {
struct TimeToContactField;
}

namespace visnav::navigation {

struct ReactiveMemorySettings {
  int sideWallCycles = 20;  ///< n: cycles a side wall is still remembered after it was last seen
  int texturelessPlaneCycles = 60;  ///< n: cycles a textureless plane is remembered at most
  /// A remembered plane is forgotten once a cell in its sector has at least this confidence.
  double reemergeConfidence = 0.3;
};

/// A remembered textureless plane: the odometry headings it covered.
struct TexturelessPlane {
  double yawCentre = 0.0;  ///< rad, odometry frame
  double halfWidth = 0.0;  ///< rad
  int cyclesLeft = 0;
  /// True when `yaw` (odometry frame) points into the plane.
  bool covers(double yaw) const;
};

class ReactiveMemory {
 public:
  explicit ReactiveMemory(ReactiveMemorySettings settings = {}) : settings_(settings) {}
  const ReactiveMemorySettings& settings() const { return settings_; }

  /// One perception cycle: ages the memories, refreshes the side walls the field reports and
  /// forgets planes in whose sector confident cells reappear. `robotYaw` = odometry heading.
  void update(const vision::TimeToContactField& field, double robotYaw);
  /// Store a textureless field ahead (the whole frontal view) at odometry heading `robotYaw`.
  void rememberTexturelessPlane(double robotYaw, double halfWidth);

  /// True while the side wall on that side is seen or was seen within the last n cycles.
  bool sideWallLeft() const { return leftRemembered_; }
  bool sideWallRight() const { return rightRemembered_; }
  const std::vector<TexturelessPlane>& planes() const { return planes_; }
  /// True when heading `yaw` (odometry frame) points into a remembered textureless plane.
  bool intoTexturelessPlane(double yaw) const;

  /// Columns of `field` the heading choice may use: not excluded by the field itself, not on a
  /// remembered side wall (nor its inner neighbour), not into a remembered textureless plane.
  /// When that leaves no column, the field's own exclusions alone.
  std::vector<char> allowedColumns(const vision::TimeToContactField& field, double robotYaw) const;

  void reset();

 private:
  ReactiveMemorySettings settings_;
  int left_ = 0, right_ = 0;  // cycles of memory left after this one
  bool leftRemembered_ = false, rightRemembered_ = false;
  std::vector<TexturelessPlane> planes_;
};

/// Eq. 3.6 (fixed, docs/thesis-errata.md) over the allowed columns: first the half (left /
/// right) with the larger summed gain ttc_avg * conf_avg (sec. 3.3.3), then within it
/// argmax(ttc_avg * conf_avg - turnWeight * |direction + offset|). `offset` (rad) is how far
/// the robot has already turned from the direction the turn is measured against (0 = its
/// current heading, as in the thesis). None when no allowed column has a gain above zero.
std::optional<int> chooseHeadingColumn(const vision::TimeToContactField& field,
                                       const std::vector<char>& allowed, double turnWeight,
                                       double offset = 0.0);

}  // namespace visnav::navigation
