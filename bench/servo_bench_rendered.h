#pragma once
// The servo cycle on rendered images (`bench servo`, "rendered_timing"): the sim-osg renderer
// draws a textured 0.6 x 0.4 m poster at 640x480, real ORB or SIFT features are extracted,
// matched against the reference view by descriptor (ratio test) and the 6-DOF moments law runs;
// ms per iteration split into extraction, matching and moments/law (rendering reported apart:
// it is the simulator, not the robot's cycle).

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace visnav::bench {

/// kind: "orb" | "sift". Closed loop from a small displacement, `iterations` cycles.
nlohmann::json renderedServoTiming(const std::filesystem::path& textureDir, const std::string& kind,
                                   int iterations);

}  // namespace visnav::bench
