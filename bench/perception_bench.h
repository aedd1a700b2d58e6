#pragma once
// `visnav-cli bench perception`: feature extraction and matching cost per extractor, flow, ttc
// grid and omni views per frame on a rendered 640x480 natural scene, and the rendered
// acceptance scenarios of issue 4 (rotation estimate, scale vs distance, selection on a box
// with repeated texture, ttc against ground truth, obstacle ahead). tests/vision/
// test_perception.cpp runs the same scenarios on fewer seeds.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "visnav/vision/augmented_feature.h"
#include "visnav/vision/time_to_contact_grid.h"

namespace visnav::bench {

/// Rotation about the optical axis in front of a textured poster (fig. 5.1, table 5.1).
struct RotationSweepResult {
  double meanAbsDeg = 0.0, maxAbsDeg = 0.0;
  double meanAbsPlainMeanDeg = 0.0;  ///< negative control: eq. 5.1 read literally (plain mean)
  int steps = 0, failedSteps = 0;    ///< failed = too few matches to estimate
  double meanMatches = 0.0;
};
RotationSweepResult rotationSweep(const std::filesystem::path& textureDir, int steps,
                                  double tiltDeg, vision::ExtractorKind kind, int maxFeatures);

/// Mean scale of matched features against a reference at 0.8 m, for distances z (fig. 5.2).
struct ScaleResult {
  std::vector<double> z, scaleTimesZ;  ///< mean(sigma) * z normalised by its median (ideal 1)
  double maxRelDeviation = 0.0;
};
ScaleResult scaleVersusDistance(const std::filesystem::path& textureDir,
                                const std::vector<double>& z);

/// Wrong-match share with and without the three-stage selection on a box whose texture repeats
/// on its faces (thesis fig. 6.13).
struct SelectionResult {
  int matchesWithout = 0, wrongWithout = 0;
  int matchesWith = 0, wrongWith = 0;
  int candidates = 0, afterSimilarity = 0, afterMultiView = 0;
  double wrongShareWithout() const {
    return matchesWithout ? double(wrongWithout) / matchesWithout : 0.0;
  }
  double wrongShareWith() const { return matchesWith ? double(wrongWith) / matchesWith : 0.0; }
};
SelectionResult selectionOnRepeatedBox(const std::filesystem::path& textureDir, int testViews);

/// The robot drives at 0.4 m/s from 4 m toward a wall; ttc of the grid vs ground truth.
struct TtcApproachResult {
  double medianRelError = 0.0;  ///< over frames with true ttc in [2, 6] s
  double meanConfidence = 0.0;  ///< mean cell confidence over those frames
  int frames = 0;
  std::vector<double> trueTtc, measuredTtc;
};
enum class TtcCamera { PanTilt, OmniFrontal };
TtcApproachResult ttcApproach(const std::filesystem::path& textureDir, TtcCamera camera,
                              bool texturedWall, int frames);

/// A pillar ahead-left (or right): how many seeded runs choose a heading to the free side.
struct ObstacleResult {
  int runs = 0, toFreeSide = 0;
  std::vector<double> headingDeg;    ///< chosen heading per run, + = left
  std::vector<std::string> columns;  ///< per run: "ttc*conf" of each column, for diagnosis
  std::vector<vision::TimeToContactField> fields;  ///< per run, for diagnosis
  std::vector<vision::FlowField> flows;  ///< per run: the frontal view's flow (for other grids)
  geometry::CameraIntrinsics view;       ///< the frontal view's intrinsics
};
/// How many of `r`'s runs choose the free side with grid settings `grid` (same flows).
int toFreeSide(const ObstacleResult& r, bool pillarLeft,
               const vision::TimeToContactGridSettings& grid);
ObstacleResult obstacleAhead(const std::filesystem::path& textureDir, bool pillarLeft, int runs,
                             unsigned firstSeed = 1,
                             const vision::TimeToContactGridSettings& grid = {});

struct PerceptionBenchOptions {
  std::filesystem::path textureDir;  ///< resources/textures
  int repetitions = 30;              ///< timed repetitions per step (medians)
  int maxFeatures = 1000;            ///< pinned feature count
  int threads = 2;                   ///< cv::setNumThreads
  int obstacleRuns = 10;
};

/// Runs everything; the JSON has the fields (extractors.{sift,orb,akaze}.{detect_ms,
/// match_ms,features}, flow_ms, ttc_ms, omni_views_ms, rotation_error_deg.{mean_abs,max_abs},
/// ttc_rel_error_median) plus the scenario results and provenance.
nlohmann::json runPerceptionBench(const PerceptionBenchOptions& options);
/// The targets; returns the failed checks and adds "checks" to out.
std::vector<std::string> checkPerceptionBench(nlohmann::json& out);

}  // namespace visnav::bench
