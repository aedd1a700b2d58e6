#pragma once
// TimeToContactGrid: time to contact on a rows x cols grid of the frontal view from the
// divergence of sparse, rotation-purged optical flow (sec. 3.3.2, appendix A), with the
// per-cell confidence, column aggregation, side-wall rule and heading choice. Implements the
// intent of eq. 3.3, 3.5 and 3.6 with the fixes of docs/thesis-errata.md.

#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/vision/optical_flow.h"

namespace visnav::vision {

struct TimeToContactCell {
  double ttc = 0.0;         ///< seconds; 0 = no estimate (empty cell)
  double confidence = 0.0;  ///< [0, 1]; 0 for an empty cell
  double divergence = 0.0;  ///< 1/s, the pairing-window divergence (eq. 3.3)
  int vectors = 0;          ///< flow vectors in the cell
  int pairs = 0;            ///< pairs used by eq. 3.3
  /// Enough pairs, but divergence <= 0 (does not approach: occlusion edge or noise); such a
  /// cell has ttc 0 and confidence 0 unless TimeToContactGridSettings::recedingAsMaxTtc.
  bool receding = false;
};

struct TimeToContactField {
  int rows = 0, cols = 0;
  std::vector<TimeToContactCell> cells;  ///< row-major, row 0 at the top
  std::vector<double> columnTtc;         ///< ttc_avg_j: mean over the column's cells
  std::vector<double> columnConfidence;  ///< conf_avg_j
  std::vector<double>
      columnDirectionRad;      ///< direction of column j from the optical axis, + = left
  std::vector<char> excluded;  ///< columns excluded by the side-wall rule
  bool sideWallLeft = false, sideWallRight = false;
  /// Summed gains ttc_avg * conf_avg of the left / right half (sec. 3.3.3); the middle column of
  /// an odd grid counts in both.
  double leftGain = 0.0, rightGain = 0.0;
  int headingColumn = -1;   ///< eq. 3.6 choice; -1 when no column is usable
  double headingRad = 0.0;  ///< its direction (+ = left); 0 when none
  /// No usable column (dead end, or a textureless field filling the whole view): the
  /// turn-around behaviour takes over (sec. 3.3.3).
  bool turnAround = false;

  const TimeToContactCell& at(int row, int col) const {
    return cells[std::size_t(row * cols + col)];
  }
};

struct TimeToContactGridSettings {
  int cols = 10;
  int rows = 5;
  /// eq. 3.3 fixed: a pair's du-term counts only when |du| is at least this fraction of the cell
  /// width, its dv-term when |dv| is at least this fraction of the cell height (0.4 = 8 x 7 px on
  /// the 200x90 frontal view's 20x18 px cells).
  double minSeparationFraction = 0.4;
  int minPairs = 3;      ///< fewer pairs in a cell = empty cell
  double maxTtc = 60.0;  ///< s; upper clamp of ttc = 2 / divergence (divergence > 0)
  /// eq. 3.6 fixed: score_j = ttc_avg_j * conf_avg_j - turnWeight * |direction_j| (s per rad).
  double turnWeight = 4.0;
  /// Side wall (sec. 3.3.3): more than this many zero-confidence columns on one side.
  int sideWallColumns = 3;
  /// Negative controls only: evaluate eq. 3.3 / eq. 3.5 as printed in the thesis.
  bool literalDivergence = false;
  bool literalConfidence = false;
  /// Negative control only (session-1 behaviour): a cell whose divergence is <= 0 gets maxTtc
  /// and its receding per-pair estimates enter eq. 3.5 as maxTtc, so a cell of receding pairs
  /// (an occlusion edge) looks perfectly consistent. Default: such a cell has no ttc value
  /// (ttc 0, confidence 0, `receding` set) and receding estimates add 0 to eq. 3.5.
  bool recedingAsMaxTtc = false;
  /// Sec. 3.3.3: choose the half (left / right) with the larger summed gain ttc_avg * conf_avg
  /// first, then eq. 3.6 within it. false = eq. 3.6 over all columns (negative control).
  bool hemisphereChoice = true;
};

class TimeToContactGrid {
 public:
  explicit TimeToContactGrid(TimeToContactGridSettings settings = {});
  const TimeToContactGridSettings& settings() const { return settings_; }

  /// `flow` measured in a view with intrinsics `view` (its width/height define the grid), with
  /// the rotation already purged (purgeRotation). No flow / dt 0 gives an all-empty field
  /// (every ttc 0, confidence 0, turnAround set), never NaN.
  TimeToContactField compute(const FlowField& flow, const geometry::CameraIntrinsics& view) const;

 private:
  TimeToContactGridSettings settings_;
};

}  // namespace visnav::vision
