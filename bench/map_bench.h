#pragma once
// `visnav-cli bench map`: the storage side of the topological map (docs/store.md) — capture
// commit time through the CaptureWriter, loading a whole map (graph + feature blobs) of 100,
// 1 000 and 10 000 synthetic nodes, and crash safety under SIGKILL — and the localization side
// (core/navigation, map_localization.h): global query time and recall against the exhaustive
// ratio test, and the corridor replay of fig. 3.3.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace visnav::bench {

struct MapBenchOptions {
  std::vector<int> nodeCounts{100, 1000, 10000};
  int descriptorsPerNode = 300;  ///< of 128 bytes each, one view per node
  int captures = 30;             ///< realistic waypoints timed through the CaptureWriter
  int kills = 20;                ///< SIGKILLs of a teaching child process
  std::uint64_t seed = 1;
  std::filesystem::path worldFile;  ///< resources/worlds/default.json (localization parts)
  std::filesystem::path cacheDir;   ///< exhaustive recall answers (empty: not cached)
  bool store = true;                ///< capture, load and crash-safety figures
  bool scale = true;                ///< global_query_ms, global_recall
  bool corridor = true;             ///< corridor_replay
  int recallQueries = 200;
  int baseViews = 200;  ///< rendered omni views the scale part's node descriptors come from
  int threads = 0;      ///< OpenCV threads of the scale part (0: OpenCV's default)
  int recallNodes = 0;  ///< map size of the recall check (0: the largest node count)
  int shortlist = 0;    ///< places ranked exactly per global query (0: LocalizerSettings default)
  int kdChecks = 0;     ///< kd-tree leaves visited per search (0: PlaceIndexSettings default)
  int replayWaypoints = 10;
  double replayStep = 0.25;  ///< m between replay frames
};

/// Runs the benchmark in a temporary folder (removed afterwards).
nlohmann::json runMapBench(const MapBenchOptions& options);
/// load_ms["1000"] <= 300, capture_commit_ms <= 20, no lost or partial waypoint, global query
/// <= 50 ms, recall >= 0.99, every replay 10/10 in order without false activation (each check
/// only when its figure was measured); returns the failed checks and adds "checks" to out.
std::vector<std::string> checkMapBench(nlohmann::json& out);

}  // namespace visnav::bench
