#pragma once
// The robot's heading relative to a taught omnidirectional view, from the azimuths of the
// features the two views share. A feature at azimuth a in the taught view appears at a - delta
// when the robot stands there turned left by delta (docs/frames.md: azimuth + left). Standing
// beside the taught place adds each feature's parallax, which varies around the circle as
// (tx cos a - tz sin a) / depth: the shifts are fitted with delta + A cos a + B sin a, robustly
// (RANSAC over matches with a fixed seed, then least squares on the consensus), and delta is
// the heading. Used where a mission starts on a recognised node to orient the course frame
// (course_frame.h).

#include <optional>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/vision/augmented_feature.h"

namespace visnav::navigation {

struct OmniHeadingSettings {
  double ratio = 0.8;      ///< Lowe ratio of the matches
  int minInliers = 12;     ///< matches that must agree, or no heading
  double inlierDeg = 3.0;  ///< agree: the shift within this of the fitted model
  double minShare = 0.3;   ///< the consensus holds at least this share of the matches
  int iterations = 200;    ///< RANSAC triples
};

struct OmniHeading {
  double delta = 0.0;  ///< rad, the robot's heading relative to the taught view's (+ left)
  int matches = 0;     ///< ratio-test matches between the views
  int inliers = 0;     ///< of them, agreeing with delta
};

/// Nullopt when the views share too few features that agree (different places, a bare view).
/// Both sets must come from the same extractor kind (VisionError otherwise).
std::optional<OmniHeading> omniHeading(const vision::FeatureSet& current,
                                       const vision::FeatureSet& taught,
                                       const geometry::ParabolicOmniModel& model,
                                       const OmniHeadingSettings& settings = {});

}  // namespace visnav::navigation
