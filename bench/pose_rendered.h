#pragma once
// Look-then-move pose estimation on rendered images (`bench viewgraph`, part "pose_rendered";
// issue 8 item 6, docs/look-then-move.md "Rendered"): sim-osg draws a textured can standing on a
// plain floor at 640x480; every reference view (three hemispheres, 180 / 235 / 290 mm) and every
// off-grid test view is rendered, real features are extracted and matched by descriptor (ratio
// test), and SNN, WANN, FSI and SII estimate the test views' viewpoints. The geometry of views
// and test poses is the projected-feature bench's (look_then_move.h); only the camera differs.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace visnav::bench {

struct RenderedPoseSettings {
  std::uint64_t seed = 1;
  std::string kind = "orb";                      ///< orb | sift
  int maxFeatures = 400;                         ///< pinned feature count per image
  double canRadius = 0.05, canHeight = 0.12;     ///< m, the object
  std::string texture = "poster_astronaut.jpg";  ///< wrapped once around the can
  int viewsPerRadius = 56, testRadii = 12;       ///< 672 test views
  std::function<void(const std::string&, int, int)> progress;
};

/// The `pose_rendered` object: per variant (as `pose`) azimuth_deg, elevation_deg, radius_mm,
/// great_circle_deg, ...; the scene with what it depends on (image, extractor, features, OpenCV
/// threads). {"error": ...} when the renderer cannot start.
nlohmann::json runRenderedPoseBench(const std::filesystem::path& textureDir,
                                    const RenderedPoseSettings& settings);
/// Misses against issue 8's bar on rendered images (SII with correction <= 1.3 deg azimuth,
/// 1.0 deg elevation, 39 mm radius; SII better than SNN); empty when met.
std::vector<std::string> checkRenderedPose(const nlohmann::json& pose);

}  // namespace visnav::bench
