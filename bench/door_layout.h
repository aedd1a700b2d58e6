#pragma once
// Layouts of the labelled door set (issue 7, "Door detection"; docs/navigation.md "Doors"): the
// default office world and office floors generated in code with distractors.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "visnav/sim/world.h"

namespace visnav::bench {

struct DoorLayout {
  std::string name;
  bool heldOut = false;  ///< never used while tuning the detector
  sim::World world;
  std::vector<bool> frameContrast;  ///< per door: frame or leaf differs from the wall around it
  double xMin = -0.8, xMax = 0.8, zMin = 0.0, zMax = 1.0;  ///< the corridor, for robot poses
  struct Region {
    double xMin, xMax, zMin, zMax;
  };
  std::vector<Region> rooms;  ///< a third of the poses are drawn in one of these
};

/// The default world (file) as a layout.
DoorLayout defaultDoorLayout(const std::filesystem::path& worldFile);
/// A generated corridor with rooms, doors of every kind (textured, painted, wall-coloured leaf
/// with a dark frame, wall-coloured leaf and frame, double doors, open and closed) and
/// distractors (posters, shelves, pillars). Deterministic in `seed`.
DoorLayout generatedDoorLayout(const std::filesystem::path& textureDir, std::uint64_t seed,
                               bool heldOut);

}  // namespace visnav::bench
