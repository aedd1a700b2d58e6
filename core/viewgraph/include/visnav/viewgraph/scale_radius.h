#pragma once
// The distance to the object from the features' keypoint scale (sec. 5.1: sigma ~ 1 / depth), for
// SII where the triangles' angles fix it poorly (docs/look-then-move.md, docs/thesis-errata.md).

#include <vector>

#include "visnav/viewgraph/view_image.h"

namespace visnav::viewgraph {

/// The distance from the features' scale (sigma ~ 1 / depth, sec. 5.1). Per feature matched in
/// the current view and in one direction's views on every radius, 1 / sigma is a line in the
/// radius (exactly so for a point at depth r - z along the direction); the current sigma then
/// gives the feature's radius. The estimate is the median over the features of every direction,
/// its standard error 1.4826 MAD / sqrt(n). `refs[j * radii.size() + k]`: direction j, radius k.
/// None for ORB features, whose scale is their pyramid level's.
struct ScaleRadius {
  bool ok = false;  ///< at least 3 features
  double radius = 0.0;
  double stdError = 0.0;  ///< m
  int features = 0;
};
ScaleRadius scaleRadius(const ViewImage& current, const std::vector<const ViewImage*>& refs,
                        const std::vector<const std::vector<vision::FeatureMatch>*>& matches,
                        const std::vector<double>& radii);

}  // namespace visnav::viewgraph
