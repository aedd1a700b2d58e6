#pragma once
// The rendered counterpart of a servo scenario's poster (docs/servo-scenarios.md): a simulator
// World (y up, docs/frames.md) holding one textured poster of the scenario's size in front of a
// plain wall, lit from above the camera, and the fixed transform from the scenario frame S
// (poster in z = 0, facing -z, x right, y down) to that world frame W.

#include <Eigen/Geometry>
#include <filesystem>

#include "servo_bench_scenario.h"
#include "visnav/sim/world.h"

namespace visnav::ui {

struct ServoPosterWorld {
  sim::World world;
  Eigen::Isometry3d wMs = Eigen::Isometry3d::Identity();  ///< scenario frame in the world
};

/// `textureDir` holds `texture` (resources/textures). Throws std::invalid_argument for a
/// scenario whose scene is not a poster (the cuboid has no rendered counterpart yet).
ServoPosterWorld servoPosterWorld(const bench::ServoScenario& s,
                                  const std::filesystem::path& textureDir,
                                  const std::string& texture = "poster_astronaut.jpg");

}  // namespace visnav::ui
