#pragma once
// The scenes of global servoing on rendered images (`bench viewgraph`, part "scenes_rendered";
// issue 8 item 5). sim-osg draws the scene at 640x480 (f 600 px, as the projected scenes), ORB
// features are extracted (a pinned count) and matched by descriptor (ratio test, then epipolar
// RANSAC: viewgraph::verifiedDescriptorMatcher). The reference views' grid, the start, the goal
// and the training starts are the projected scene's (viewgraph_scenario.h); what a view sees is
// the rendered texture. The sparse views (the globe's oceans, the cylinder's sky and ground) are
// the projected scene's.
//
//   globe: a sphere of radius 0.3 m with the Blue Marble map (sec. 6.4.1);
//   cylinder: the inside of a half cylinder of radius 0.5 m, a panorama of the texture photos
//     between a sky band and a ground band (panorama_texture.h; sec. 6.4.2);
//   cuboid: the product box (6 x 16 x 4.5 cm) with a photo on each face, the camera on the
//     6-DOF arm (sec. 6.4.3).

#include <cstdint>
#include <filesystem>

#include "viewgraph_scenario.h"

namespace visnav::bench {

struct RenderedGlobeSettings {
  std::uint64_t seed = 1;
  int maxFeatures = 500;  ///< pinned ORB features per image
  /// The views' distance from the centre (m): 0.2 m above the surface, the 2700 px map
  /// magnified 2.1 times, and the globe's limb just outside the image (at 0.6 m the limb, the
  /// same circle in every view, matched every view; at the projected globe's 0.45 m the map
  /// is magnified 2.8 times, a blur).
  double distance = 0.5;
  std::string texture = "globe_bluemarble.jpg";
};

/// The rendered globe; std::runtime_error naming the renderer when it cannot start.
ViewGraphScenario renderedGlobeScenario(const std::filesystem::path& textureDir,
                                        const RenderedGlobeSettings& settings = {});

struct RenderedCylinderSettings {
  std::uint64_t seed = 1;
  int maxFeatures = 500;  ///< pinned ORB features per image
};

/// The rendered semi-cylinder (the projected one's geometry: radius 0.5 m, wall from -0.35 m to
/// 0.6 m, azimuths -90 to 90 deg); std::runtime_error naming the renderer or a missing photo.
ViewGraphScenario renderedCylinderScenario(const std::filesystem::path& textureDir,
                                           const RenderedCylinderSettings& settings = {});

struct RenderedCuboidSettings {
  std::uint64_t seed = 1;
  int maxFeatures = 500;  ///< pinned ORB features per image
};

/// The rendered product box (the projected cuboid's geometry, views and arm), floating above a
/// plain floor; std::runtime_error naming the renderer or a missing photo.
ViewGraphScenario renderedCuboidScenario(const std::filesystem::path& textureDir,
                                         const RenderedCuboidSettings& settings = {});

}  // namespace visnav::bench
