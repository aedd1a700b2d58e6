#pragma once
// A place of the topological map as localization sees it: a node id and the features of its
// reference views (sec. 3.1). Loaded from the store by loadPlaces (place_loader.h).

#include <cstdint>
#include <vector>

#include "visnav/store/view_records.h"
#include "visnav/vision/augmented_feature.h"

namespace visnav::navigation {

struct PlaceView {
  store::CameraKind camera = store::CameraKind::Omni;
  double pan = 0.0;
  double tilt = 0.0;
  vision::FeatureSet features;
};

struct Place {
  std::int64_t nodeId = 0;
  std::vector<PlaceView> views;
};

}  // namespace visnav::navigation
