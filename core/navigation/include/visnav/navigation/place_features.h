#pragma once
// The features of places: what teach mode stores for a waypoint and what localization extracts
// from the current view must come from the same extractor settings, or their similarity
// (share of matched features) is not comparable. Place recognition works on the 640x640 omni
// image, whose fine detail lives in SIFT's upsampled first octave, so it keeps OpenCV's
// first octave -1; the pan-tilt perception path uses the faster 0 (docs/perception.md).

#include "visnav/vision/feature_extractor.h"

namespace visnav::navigation {

inline vision::FeatureExtractorSettings placeFeatureSettings(int maxFeatures = 1000) {
  vision::FeatureExtractorSettings s;
  s.kind = vision::ExtractorKind::Sift;
  s.maxFeatures = maxFeatures;
  s.siftFirstOctave = -1;
  return s;
}

}  // namespace visnav::navigation
