#include "map_bench.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "bench_clock.h"
#include "bench_machine.h"
#include "bench_statistics.h"
#include "map_localization.h"
#include "visnav/store/capture_writer.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/view_repository.h"

namespace visnav::bench {
namespace {

namespace fs = std::filesystem;
using namespace visnav::store;
using Clock = std::chrono::steady_clock;

std::vector<std::byte> randomBytes(std::size_t n, std::mt19937& rng) {
  std::vector<std::byte> out(n);
  for (auto& b : out) b = static_cast<std::byte>(rng() & 0xff);
  return out;
}

FeatureBlob syntheticFeatures(int count, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0, 640), v(0, 480), phi(0, 360), sigma(1, 20);
  std::vector<PackedKeypoint> k(static_cast<std::size_t>(count));
  for (auto& f : k) f = {u(rng), v(rng), phi(rng), sigma(rng)};
  return {count, "sift",           DescriptorType::U8,
          128,   packKeypoints(k), randomBytes(static_cast<std::size_t>(count) * 128, rng)};
}

/// A camera-like image (shading, edges, sensor noise): a few 100 KB as PNG.
RawImage texturedImage(int width, int height, std::mt19937& rng) {
  RawImage img{width, height, PixelFormat::Bgr8, {}};
  img.pixels.resize(static_cast<std::size_t>(width * height * 3));
  std::uniform_int_distribution<int> noise(-2, 2);
  std::size_t i = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) {
        const int stripe = ((x / 40) + (y / 60)) % 2 ? 60 : 0;
        img.pixels[i++] =
            static_cast<std::byte>((x * (c + 1) / 5 + y / 3 + stripe + noise(rng)) & 0xff);
      }
  return img;
}

EncodedImage fakePng(std::size_t size, std::mt19937& rng) {
  auto bytes = randomBytes(size, rng);
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  for (int i = 0; i < 8; ++i) bytes[static_cast<std::size_t>(i)] = std::byte{sig[i]};
  return {ImageFormat::Png, std::move(bytes)};
}

WaypointCapture waypoint(std::int64_t mapId, int index, ViewImage omni, ViewImage mono,
                         int features, std::mt19937& rng) {
  WaypointCapture c;
  c.mapId = mapId;
  c.type = NodeType::Corridor;
  c.name = "wp" + std::to_string(index);
  c.pose = {0.5 * index, 0.0, 0.0};
  c.views.push_back({CameraKind::Omni,
                     0,
                     0,
                     {300, 300, 320, 320, 640, 640, {}},
                     std::move(omni),
                     syntheticFeatures(features, rng)});
  c.views.push_back({CameraKind::Mono,
                     0,
                     0,
                     {500, 500, 320, 240, 640, 480, {}},
                     std::move(mono),
                     syntheticFeatures(features, rng)});
  if (index > 0) c.edgeFromPrevious = EdgeFromPrevious{};
  return c;
}

std::int64_t count(const Database& db, const std::string& what) {
  auto st = db.prepare("SELECT count(*) FROM " + what);
  st.step();
  return st.columnInt64(0);
}

/// capture_commit_ms: realistic waypoints (PNG bytes of both cameras, 500 features x 128 B per
/// view) through a CaptureWriter; the first capture encodes raw pixels on the writer thread.
nlohmann::json captureBench(const fs::path& dir, const MapBenchOptions& o, std::mt19937& rng) {
  const fs::path file = dir / "capture.db";
  std::int64_t map = 0;
  {
    auto db = Database::open(file);
    map = MapRepository(db).createMap("capture bench");
  }
  CaptureWriter writer(Database::open(file, OpenMode::MustExist));
  auto first = writer
                   .submit(waypoint(map, 0, texturedImage(640, 640, rng),
                                    texturedImage(640, 480, rng), 500, rng))
                   .get();
  if (!first.ok()) throw StoreError("bench map: " + first.error);
  Database reader = Database::open(file, OpenMode::MustExist);
  ViewRepository views(reader);
  const auto omni = views.image(first.viewIds[0]);
  const auto mono = views.image(first.viewIds[1]);
  std::vector<double> commit, latency;
  for (int i = 1; i <= o.captures; ++i) {
    auto c = waypoint(map, i, EncodedImage{ImageFormat::Png, omni},
                      EncodedImage{ImageFormat::Png, mono}, 500, rng);
    const auto t0 = Clock::now();
    const auto r = writer.submit(std::move(c)).get();
    if (!r.ok()) throw StoreError("bench map: " + r.error);
    latency.push_back(msSince(t0));
    commit.push_back(r.commitMs);
  }
  return {{"capture_commit_ms", median(commit)},
          {"capture_commit_max_ms", *std::max_element(commit.begin(), commit.end())},
          {"capture_latency_ms", median(latency)},
          {"png_encode_both_views_ms", first.encodeMs},
          {"image_kb_per_waypoint", static_cast<double>(omni.size() + mono.size()) / 1024.0}};
}

/// A map of `nodes` nodes in a chain, one view each with `descriptors` features of 128 B.
void generateMap(const fs::path& file, int nodes, int descriptors, std::mt19937& rng) {
  auto db = Database::open(file);
  MapRepository maps(db);
  ViewRepository views(db);
  const auto map = maps.createMap("load " + std::to_string(nodes));
  std::int64_t previous = 0;
  for (int start = 0; start < nodes; start += 500) {
    auto tx = db.beginTransaction();
    for (int i = start; i < std::min(nodes, start + 500); ++i) {
      const auto node =
          maps.addNode({0, map, NodeType::Corridor, "n" + std::to_string(i), {0.5 * i, 0.0, 0.0}});
      ViewRecord v;
      v.nodeId = node;
      v.intrinsics = {300, 300, 320, 320, 640, 640, {}};
      v.features = syntheticFeatures(descriptors, rng);
      views.addView(v);
      if (previous) maps.addEdge({0, map, previous, node, EdgeType::Corridor, {}, {}, 1.0, {}});
      previous = node;
    }
    tx.commit();
  }
}

/// load_ms: graph + every view's feature blobs (checked), each time on a fresh connection
/// (open_ms, with its quick_check, apart); median of 5 (3 for 10 000 nodes).
nlohmann::json loadBench(const fs::path& dir, const MapBenchOptions& o, std::mt19937& rng) {
  nlohmann::json load, generate, open, size;
  for (const int n : o.nodeCounts) {
    const fs::path file = dir / ("load-" + std::to_string(n) + ".db");
    const auto g0 = Clock::now();
    generateMap(file, n, o.descriptorsPerNode, rng);
    generate[std::to_string(n)] = msSince(g0) / 1000.0;
    std::vector<double> times, opens;
    for (int rep = 0; rep < (n <= 1000 ? 5 : 3); ++rep) {
      const auto t0 = Clock::now();
      auto db = Database::open(file, OpenMode::MustExist);
      opens.push_back(msSince(t0));
      const auto t1 = Clock::now();
      const auto graph = MapRepository(db).graph(1);
      const auto features = ViewRepository(db).loadMapFeatures(1);
      times.push_back(msSince(t1));
      if (graph.nodes.size() != static_cast<std::size_t>(n) ||
          features.views.size() != static_cast<std::size_t>(n) || !features.damaged.empty())
        throw StoreError("bench map: the generated map of " + std::to_string(n) +
                         " nodes reads back wrong");
    }
    load[std::to_string(n)] = median(times);
    open[std::to_string(n)] = median(opens);
    size[std::to_string(n)] = static_cast<double>(fs::file_size(file)) / (1024.0 * 1024.0);
    fs::remove(file);
  }
  return {{"load_ms", load}, {"open_ms", open}, {"generate_s", generate}, {"database_mb", size}};
}

[[noreturn]] void teachUntilKilled(const fs::path& file, std::int64_t mapId, int fd,
                                   std::uint32_t seed) {
  try {
    std::mt19937 rng(seed);
    CaptureWriter writer(Database::open(file, OpenMode::MustExist));
    for (int i = 0; i < 100000; ++i) {
      const auto r =
          writer.submit(waypoint(mapId, i, fakePng(40'000, rng), fakePng(30'000, rng), 300, rng))
              .get();
      if (!r.ok() || ::write(fd, &r.nodeId, sizeof r.nodeId) != sizeof r.nodeId) _exit(3);
    }
  } catch (...) {
    _exit(4);
  }
  _exit(0);
}

/// crash_safety: a child teaches through a CaptureWriter and reports each returned node id on a
/// pipe; it is SIGKILLed after a random 100-600 ms (seeded), then the database is checked.
nlohmann::json crashBench(const fs::path& dir, const MapBenchOptions& o, std::mt19937& rng) {
  const fs::path file = dir / "crash.db";
  std::int64_t map = 0;
  {
    auto db = Database::open(file);
    map = MapRepository(db).createMap("crash");
  }
  std::set<std::int64_t> returned;
  std::int64_t lost = 0, partial = 0, selfExits = 0;
  bool integrity = true;
  for (int k = 0; k < o.kills; ++k) {
    int fds[2];
    if (::pipe(fds) != 0) throw StoreError("bench map: pipe() failed");
    const auto seed = static_cast<std::uint32_t>(rng());
    const pid_t child = ::fork();
    if (child < 0) throw StoreError("bench map: fork() failed");
    if (child == 0) {
      ::close(fds[0]);
      teachUntilKilled(file, map, fds[1], seed);
    }
    ::close(fds[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(100 + rng() % 500));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    if (!WIFSIGNALED(status)) ++selfExits;
    std::int64_t id = 0;
    while (::read(fds[0], &id, sizeof id) == sizeof id) returned.insert(id);
    ::close(fds[0]);

    auto db = Database::open(file, OpenMode::MustExist);
    integrity = integrity && count(db, "pragma_integrity_check WHERE integrity_check <> 'ok'") == 0;
    lost = 0;
    for (const auto n : returned) {
      auto st = db.prepare(
          "SELECT count(*) FROM views v JOIN features f ON f.view_id = v.id WHERE v.node_id = ?1");
      st.bind(1, n);
      st.step();
      if (st.columnInt64(0) != 2) ++lost;
    }
    partial = count(db,
                    "nodes n WHERE (SELECT count(*) FROM views v JOIN features f ON "
                    "f.view_id = v.id WHERE v.node_id = n.id) <> 2");
    const auto checked = ViewRepository(db).loadMapFeatures(map);  // every blob's CRC
    partial += static_cast<std::int64_t>(checked.damaged.size());
  }
  return {{"kills", o.kills},          {"lost_committed", lost},
          {"partial", partial},        {"waypoints_returned", returned.size()},
          {"integrity_ok", integrity}, {"children_that_ended_early", selfExits}};
}

/// global_query_ms and global_recall (map_localization.h).
nlohmann::json scaleBench(const MapBenchOptions& o) {
  nlohmann::json out;
  ScaleOptions so;
  so.worldFile = o.worldFile;
  so.nodeCounts = o.nodeCounts;
  so.descriptorsPerNode = o.descriptorsPerNode;
  so.recallNodes = o.recallNodes > 0 ? o.recallNodes
                                     : *std::max_element(o.nodeCounts.begin(), o.nodeCounts.end());
  so.recallQueries = o.recallQueries;
  so.cacheDir = o.cacheDir;
  so.seed = o.seed;
  so.threads = o.threads;
  so.baseViews = o.baseViews;
  if (o.shortlist > 0) so.localizer.shortlist = o.shortlist;
  if (o.kdChecks > 0) so.localizer.index.checks = o.kdChecks;
  const auto s = globalScale(so);

  nlohmann::json q, p95, build;
  for (const auto& [n, ms] : s.queryMs) q[std::to_string(n)] = ms;
  for (const auto& [n, ms] : s.queryP95Ms) p95[std::to_string(n)] = ms;
  for (const auto& [n, ms] : s.buildMs) build[std::to_string(n)] = ms;
  out["global_query_ms"] = q;
  out["global_query_p95_ms"] = p95;
  out["global_index_build_ms"] = build;
  nlohmann::json cpu, rank;
  for (const auto& [n, ms] : s.queryCpuMs) cpu[std::to_string(n)] = ms;
  for (const auto& [n, ms] : s.rankCpuMs) rank[std::to_string(n)] = ms;
  out["global_query_cpu_ms"] = cpu;
  out["global_shortlist_rank_cpu_ms"] = rank;
  out["global_recall"] = s.recall;
  nlohmann::json misses = nlohmann::json::array();
  for (const auto& m : s.misses)
    misses.push_back({{"exhaustive_node", m.exhaustiveNode},
                      {"exhaustive_similarity", m.exhaustiveSimilarity},
                      {"global_node", m.globalNode},
                      {"global_similarity", m.globalSimilarity}});
  out["global_recall_detail"] = {
      {"nodes", s.recallNodes},
      {"queries", s.recallQueries},
      {"exhaustive_from_cache", s.exhaustiveFromCache},
      {"exhaustive_computed", s.exhaustiveComputed},
      {"exhaustive_cache_file", fs::path(s.cacheFile).filename()},
      {"exhaustive_equals_brute_force",
       {{"similarities_compared", s.verifyCompared}, {"differing", s.verifyMismatches}}},
      {"min_descriptors_per_base_view", s.minDescriptors},
      {"misses", misses},
      {"exact_ties_counted", s.recallTies},
      {"method", s.method}};
  out["global_pinned"] = {{"seed", so.seed},
                          {"base_views", so.baseViews},
                          {"descriptors_per_node", so.descriptorsPerNode},
                          {"opencv_threads", s.threads},
                          {"timed_queries_per_node_count", so.queries},
                          {"shortlist", so.localizer.shortlist},
                          {"ratio", so.localizer.ratio},
                          {"kd_trees", so.localizer.index.trees},
                          {"kd_checks", so.localizer.index.checks},
                          {"neighbours_voted", so.localizer.index.neighbours}};
  out["global_setup_s"] = {{"render_and_extract_base_views", s.renderS},
                           {"base_views_rendered_not_cached", s.baseViewsRendered},
                           {"hash_map_for_cache", s.hashS}};
  for (const auto& [n, ms] : s.exhaustiveMs)
    out["global_recall_detail"]["exhaustive_query_ms"][std::to_string(n)] = ms;
  return out;
}

/// corridor_replay (fig. 3.3, map_localization.h).
nlohmann::json corridorBench(const MapBenchOptions& o) {
  nlohmann::json out;
  CorridorReplayOptions ro;
  ro.worldFile = o.worldFile;
  ro.waypoints = o.replayWaypoints;
  ro.step = o.replayStep;
  const auto replay = corridorReplay(
      ro, {ReplayVariant::Unchanged, ReplayVariant::Offset, ReplayVariant::Lighting});
  nlohmann::json cr;
  for (const auto& run : replay.runs) {
    nlohmann::json frames = nlohmann::json::array();
    for (const auto& f : run.frames)
      frames.push_back({{"z", f.z},
                        {"status", f.status},
                        {"best", f.bestSimilarity},
                        {"nearest_activation", f.nearestActivation}});
    cr[toString(run.variant)] = {{"recognised", run.recognised},
                                 {"in_order", run.inOrder},
                                 {"false_activations", run.falseActivations},
                                 {"early_activations", run.earlyActivations},
                                 {"sequence", run.sequence},
                                 {"frames", run.frames.size()},
                                 {"mean_extract_ms", run.meanExtractMs},
                                 {"mean_localize_ms", run.meanLocalizeMs},
                                 {"trace", frames}};
  }
  cr["waypoints"] = replay.waypointZ.size();
  cr["waypoint_z"] = replay.waypointZ;
  cr["taught_features"] = replay.taughtFeatures;
  cr["step_m"] = ro.step;
  out["corridor_replay"] = cr;
  return out;
}

}  // namespace

nlohmann::json runMapBench(const MapBenchOptions& options) {
  const fs::path dir =
      fs::temp_directory_path() / ("visnav-map-bench-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::mt19937 rng(static_cast<std::uint32_t>(options.seed));
  nlohmann::json out;
  out["bench"] = "map";
  addProvenance(out);
  out["sqlite"] = {{"journal_mode", "wal"}, {"synchronous", "full"}};
  try {
    if (options.store) {
      out.update(captureBench(dir, options, rng));
      out.update(loadBench(dir, options, rng));
      out["descriptors_per_node"] = options.descriptorsPerNode;
      out["crash_safety"] = crashBench(dir, options, rng);
    }
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
  if (options.scale) out.update(scaleBench(options));
  if (options.corridor) out.update(corridorBench(options));
  return out;
}

std::vector<std::string> checkMapBench(nlohmann::json& out) {
  std::vector<std::string> failed;
  nlohmann::json checks = nlohmann::json::object();
  auto check = [&](const std::string& name, bool ok, const std::string& why) {
    checks[name] = ok;
    if (!ok) failed.push_back(why);
  };
  if (out.contains("load_ms")) {
    const auto& load = out["load_ms"];
    check("load_ms_1000_le_300", load.contains("1000") && load["1000"].get<double>() <= 300.0,
          load.contains("1000") ? "load_ms[1000] = " + load["1000"].dump() + " > 300"
                                : "load_ms[1000] was not measured");
    check("capture_commit_ms_le_20", out["capture_commit_ms"].get<double>() <= 20.0,
          "capture_commit_ms = " + out["capture_commit_ms"].dump() + " > 20");
    const auto& crash = out["crash_safety"];
    check("crash_safety_nothing_lost_or_partial",
          crash["lost_committed"].get<int>() == 0 && crash["partial"].get<int>() == 0 &&
              crash["integrity_ok"].get<bool>(),
          "crash safety: " + crash.dump());
  }
  if (out.contains("global_query_ms")) {
    for (const auto& [n, ms] : out["global_query_ms"].items())
      check("global_query_ms_" + n + "_le_50", ms.get<double>() <= 50.0,
            "global_query_ms[" + n + "] = " + ms.dump() + " > 50");
    check("global_recall_ge_0.99", out["global_recall"].get<double>() >= 0.99,
          "global_recall = " + out["global_recall"].dump() + " < 0.99");
  }
  if (out.contains("corridor_replay")) {
    const auto& cr = out["corridor_replay"];
    for (const auto* v : {"unchanged", "offset", "lighting"}) {
      if (!cr.contains(v)) continue;
      const auto& r = cr[v];
      check(std::string("corridor_replay_") + v,
            r["recognised"].get<int>() == cr["waypoints"].get<int>() && r["in_order"].get<bool>() &&
                r["false_activations"].get<int>() == 0,
            std::string("corridor replay ") + v + ": recognised " + r["recognised"].dump() +
                ", in order " + r["in_order"].dump() + ", false activations " +
                r["false_activations"].dump());
    }
  }
  out["checks"] = checks;
  return failed;
}

}  // namespace visnav::bench
