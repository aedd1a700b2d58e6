#include "visnav/navigation/reference_view_switch.h"

#include "visnav/vision/matcher.h"

namespace visnav::navigation {

bool ReferenceViewSwitch::advance(std::string why) {
  if (onLast()) return false;
  ++current_;
  streak_ = 0;
  reason_ = std::move(why);
  return true;
}

bool ReferenceViewSwitch::observe(int visible, int total) {
  if (onLast()) return false;
  const bool enough =
      total > 0 && visible >= s_.minVisible && double(visible) >= s_.minFraction * double(total);
  streak_ = enough ? streak_ + 1 : 0;
  if (streak_ < s_.consecutive) return false;
  return advance("next reference view visible in the omni view (" + std::to_string(visible) +
                 " of " + std::to_string(total) + " features)");
}

bool ReferenceViewSwitch::converged() {
  return advance("converged on the reference view");
}

int visibleFeatures(const vision::FeatureSet& omni, const vision::FeatureSet& nextOmni) {
  if (omni.empty() || nextOmni.empty() || omni.kind != nextOmni.kind) return 0;
  return int(vision::Matcher().match(nextOmni, omni).size());
}

}  // namespace visnav::navigation
