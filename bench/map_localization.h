#pragma once
// The localization side of `visnav-cli bench map` (issue 6's acceptance cases, fig. 3.3):
// corridor replay on rendered omni views of the default world, and global localization at
// scale. Ground truth (camera poses) stays in the scenario; the localizer sees images only.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "visnav/navigation/localizer.h"

namespace visnav::bench {

/// The three drives of fig. 3.3 b-d.
enum class ReplayVariant { Unchanged, Offset, Lighting };
std::string toString(ReplayVariant v);

struct CorridorReplayOptions {
  std::filesystem::path worldFile;  ///< resources/worlds/default.json
  int waypoints = 10;               ///< in front of the first doors along the corridor
  double step = 0.25;               ///< m between replay frames
  int maxFeatures = 600;            ///< SIFT features per omni view
  /// Offset drive: lateral offset as a share of the corridor width (thesis: a quarter).
  double offsetShare = 0.25;
  navigation::LocalizerSettings localizer;
};

struct ReplayFrame {
  double x = 0, z = 0;        ///< camera position (scenario ground truth)
  int nearest = -1;           ///< nearest taught waypoint (index)
  std::string status;         ///< LocalizationStatus::describe()
  int atWaypoint = -1;        ///< AtNode: waypoint index, else -1
  double bestSimilarity = 0;  ///< of the best candidate
  double nearestActivation = 0;
};

struct ReplayRun {
  ReplayVariant variant = ReplayVariant::Unchanged;
  int recognised = 0;    ///< distinct waypoints reported "at node" (of `waypoints`)
  bool inOrder = false;  ///< the reported waypoints, consecutive repeats merged, increase
  /// Frames "at node k" while the robot is neither at k nor between k and a neighbour of k in
  /// the taught order (k is not one of the two waypoints bracketing the position).
  int falseActivations = 0;
  /// Frames "at node k" while k brackets the position but another waypoint is nearer (the next
  /// node recognised before half-way).
  int earlyActivations = 0;
  std::vector<int> sequence;  ///< reported waypoints, consecutive repeats merged
  std::vector<ReplayFrame> frames;
  double meanLocalizeMs = 0, meanExtractMs = 0;
};

struct CorridorReplay {
  std::vector<double> waypointZ;  ///< taught waypoints (x = 0, heading +z)
  std::vector<int> taughtFeatures;
  std::vector<ReplayRun> runs;
};

/// Teach the waypoints (store round trip through a temporary database), then drive each of
/// `variants` along the corridor.
CorridorReplay corridorReplay(const CorridorReplayOptions& options,
                              const std::vector<ReplayVariant>& variants);

struct ScaleOptions {
  std::filesystem::path worldFile;
  std::vector<int> nodeCounts{100, 1000, 10000};
  int descriptorsPerNode = 300;
  int baseViews = 200;      ///< rendered omni views the node descriptors are drawn from
  int queries = 200;        ///< global queries per node count
  int recallNodes = 10000;  ///< node count whose top-1 is compared with the exhaustive one
  int recallQueries = 200;
  std::filesystem::path cacheDir;  ///< exhaustive answers are cached here (empty: no cache)
  std::uint64_t seed = 1;
  int threads = 0;  ///< cv::setNumThreads for the whole part (0: leave OpenCV's default)
  /// Recall queries whose product similarity to each of the first `verifyNodes` nodes is
  /// compared with the brute-force Matcher's.
  int verifyQueries = 3;
  int verifyNodes = 100;
  navigation::LocalizerSettings localizer;
};

struct ScaleResult {
  std::map<int, double> queryMs;  ///< median global query (index + exact shortlist)
  std::map<int, double> queryP95Ms;
  std::map<int, double> queryCpuMs;    ///< median process CPU time of a global query
  std::map<int, double> rankCpuMs;     ///< median CPU time of ranking its shortlist exactly
  std::map<int, double> exhaustiveMs;  ///< median exhaustive query (when measured)
  std::map<int, double> buildMs;       ///< building the index
  double recall = 0;   ///< global top-1 is an exhaustive top-1 (same node, or an exact tie)
  int recallTies = 0;  ///< of those, answers that tie the exhaustive top-1 at another node
  /// The recall queries whose global top-1 differs: the exhaustive top-1 and its similarity,
  /// the global answer and the exhaustive similarity of that answer (a near tie or a miss).
  struct Miss {
    std::int64_t exhaustiveNode = 0, globalNode = 0;
    double exhaustiveSimilarity = 0, globalSimilarity = 0;
  };
  std::vector<Miss> misses;
  int recallNodes = 0, recallQueries = 0;
  int exhaustiveComputed = 0, exhaustiveFromCache = 0;
  std::string cacheFile;
  int verifyMismatches = 0, verifyCompared = 0;  ///< product vs brute-force similarities
  int threads = 0;                               ///< cv::getNumThreads() during the part
  double renderS = 0, hashS = 0;
  int baseViewsRendered = 0;  ///< base view attempts rendered (not loaded from the cache)
  int minDescriptors = 0;     ///< fewest descriptors of a base view
  std::string method;         ///< how the node descriptors were made
};

ScaleResult globalScale(const ScaleOptions& options);

}  // namespace visnav::bench
