#pragma once
// `visnav-cli bench map`: the storage side of the topological map (docs/store.md) — capture
// commit time through the CaptureWriter, loading a whole map (graph + feature blobs) of 100,
// 1 000 and 10 000 synthetic nodes, and crash safety under SIGKILL. The localization figures
// of the issue (global query, recall, corridor replay) belong to core/navigation and are
// written as null with a note until it exists.

#include <cstdint>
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
};

/// Runs the benchmark in a temporary folder (removed afterwards).
nlohmann::json runMapBench(const MapBenchOptions& options);
/// load_ms["1000"] <= 300, capture_commit_ms <= 20, no lost or partial waypoint; returns the
/// failed checks and adds "checks" to out.
std::vector<std::string> checkMapBench(nlohmann::json& out);

}  // namespace visnav::bench
