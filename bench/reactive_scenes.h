#pragma once
// The scenes of the reactive-layer acceptance (issue 7: obstacles, corridor centering,
// turn-around), derived from the default office world. The default world's corridor walls and
// its pillar are plain paint (deliberately textureless: optical flow sees nothing there and
// the turn-around layer turns away, sec. 4.5); the obstacle and centering scenes give the
// corridor walls a natural texture (floor_gravel.jpg) and the pillar a photograph, as the
// thesis's corridor had (fig. 3.7). Geometry, doors and lights stay those of the default world.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>

#include "reactive_scenario.h"

namespace visnav::bench {

struct ReactivePaths {
  std::filesystem::path worldFile;   ///< resources/worlds/default.json
  std::filesystem::path textureDir;  ///< resources/textures
  std::filesystem::path workDir;     ///< derived world files go here
};

/// Corridor walls (x = +-1.2) in floor_gravel.jpg, pillars in poster_chelsea.jpg.
void textureCorridor(nlohmann::json& world);

/// Which layers drive in the pillar scene.
enum class PillarLayers {
  Avoidance,       ///< turn around > obstacle avoidance > constant velocity (the claim)
  NoAvoidance,     ///< turn around > constant velocity (negative control: hits the pillar)
  TowardObstacle,  ///< obstacle avoidance turning toward the obstacle's side (negative control)
  CorridorStack,   ///< makeLayerStack(Corridor): turn around > avoidance > centering
};

/// Fig. 3.7: the default world's pillar (0.75, 20) ahead-left, or the pillar moved to (-0.75, 20)
/// ahead-right. Seeded start: the pillar 2.0-2.5 m ahead, 0.30-0.40 m to the side (on a
/// collision course: robot radius + pillar radius = 0.45 m), heading within +-2 deg. Ends 0.6 m
/// past the pillar or after 14 s.
ReactiveScenario pillarScenario(const ReactivePaths& paths, bool pillarLeft, std::uint64_t seed,
                                PillarLayers layers = PillarLayers::Avoidance);
/// Where the pillar is in the scene (floor x, z) and its radius.
struct PillarPlace {
  double x = 0.0, z = 0.0, radius = 0.2;
};
PillarPlace pillarPlace(bool pillarLeft);

/// The textured corridor with a plain (textureless) wall across it 3.0-3.6 m ahead of the
/// start (seeded, with +-0.15 m lateral and +-3 deg heading); the corridor stack drives. With
/// `turnAround` false the turn-around layer is disabled (negative control).
ReactiveScenario texturelessWallScenario(const ReactivePaths& paths, std::uint64_t seed,
                                         bool turnAround = true);
/// z of the textureless wall in that scene for `seed`.
double texturelessWallZ(std::uint64_t seed);

enum class CenteringVariant { Centering, FlippedSign, Off };
/// The textured corridor (doors closed, so both sides are wall), the robot a quarter of the
/// width (0.6 m) to the side (+ = left) at z = 12, heading along the corridor; corridor
/// centering (or its negative controls: eq. 3.1's sign flipped, constant velocity) drives for
/// `seconds`.
ReactiveScenario centeringScenario(const ReactivePaths& paths, double offset,
                                   CenteringVariant variant, double seconds = 12.0);

}  // namespace visnav::bench
