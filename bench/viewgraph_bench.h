#pragma once
// `visnav-cli bench viewgraph [--seed S] [--runs N] [--seeds N] [--starts N]
// [--parts scenes,scenes_rendered,pose,pose_rendered,manipulation] [--kinds orb|sift]
// --json OUT [--check]`: the measured acceptance of global servoing (issue 8, docs/benchmarks.md
// "Global servoing"): part "scenes", the cost model on held-out runs, the three strategies per
// scene (globe, semi-cylinder, cuboid on the 6-DOF arm) and the limit-cycle check over seeded
// starts with and without hysteresis; part "scenes_rendered", the globe on rendered images
// (bench/viewgraph_rendered.h); part "pose", look-then-move pose estimation
// (docs/look-then-move.md) on the projected-feature camera, part "pose_rendered" the same on
// rendered images (bench/pose_rendered.h); part "manipulation", dock + align missions
// (`mobile_manipulation`, bench/manipulation_bench.h; the long one: ~2 min a run).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace visnav::bench {

struct ViewGraphBenchOptions {
  std::uint64_t seed = 1;
  int runs = 0;                 ///< recorded training runs per scene (0: the scene's trainingRuns)
  int cycleStarts = 50;         ///< seeded starts of the limit-cycle check
  int manipulationStarts = 10;  ///< dock + align missions
  std::vector<std::string> parts = {"scenes", "scenes_rendered", "pose", "pose_rendered",
                                    "manipulation"};
  std::filesystem::path textureDir;  ///< the renderer's textures (part "pose_rendered")
  std::string poseFeatures = "orb";  ///< the rendered pose part's extractor: orb | sift
  /// (stage, done, total) for a progress display.
  std::function<void(const std::string&, int, int)> progress;
};

nlohmann::json runViewGraphBench(const ViewGraphBenchOptions& options);
/// The failed checks (empty when every target is met).
std::vector<std::string> checkViewGraphBench(const nlohmann::json& out);

}  // namespace visnav::bench
