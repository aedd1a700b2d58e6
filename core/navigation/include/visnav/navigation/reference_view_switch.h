#pragma once
// The reference-view switch of visual homing (thesis sec. 4.4.4, fig. 4.8): an edge carries a
// sequence of monocular reference views, each with the features of the omni view it was
// taught from. While homing on view k, the omni view is matched against view k+1's omni
// features; when enough of them are visible (matched) for a few frames in a row, homing moves
// on to view k+1. Convergence on view k also moves on (the thesis's rule for (a)).

#include <cstddef>
#include <string>

namespace visnav::vision {
struct FeatureSet;
}

namespace visnav::navigation {

struct ReferenceSwitchSettings {
  int minVisible = 12;       ///< matched omni features of the next view
  double minFraction = 0.3;  ///< ... and at least this share of them
  int consecutive = 3;       ///< frames in a row
};

class ReferenceViewSwitch {
 public:
  explicit ReferenceViewSwitch(std::size_t views, ReferenceSwitchSettings s = {})
      : views_(views), s_(s) {}

  std::size_t current() const { return current_; }
  std::size_t views() const { return views_; }
  bool onLast() const { return views_ == 0 || current_ + 1 >= views_; }

  /// One omni observation: `visible` of the next view's `total` omni features are matched in
  /// the current omni view. Returns true when it switched to the next view.
  bool observe(int visible, int total);
  /// Converged on the current view: move on (true) unless it is the last one.
  bool converged();
  void reset() {
    current_ = 0;
    streak_ = 0;
  }
  const std::string& lastReason() const { return reason_; }

 private:
  bool advance(std::string why);
  std::size_t views_;
  ReferenceSwitchSettings s_;
  std::size_t current_ = 0;
  int streak_ = 0;
  std::string reason_;
};

/// Matches of `omni` (the current omni view's features) against `nextOmni` (the next view's
/// taught omni features) with the vision matcher (ratio 0.8): how many are visible.
int visibleFeatures(const vision::FeatureSet& omni, const vision::FeatureSet& nextOmni);

}  // namespace visnav::navigation
