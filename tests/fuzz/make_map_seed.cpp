// Writes the seed of the map-import fuzzer: a small taught map (three waypoints, two views
// each with a few features, edges between them) exported with store::exportMap, then rewritten
// with 512-byte pages (VACUUM) so the fuzzer mutates a small file: about 6x faster per input.
//   make_map_seed OUT.visnav-map
#include <sqlite3.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "visnav/store/capture_writer.h"
#include "visnav/store/database.h"
#include "visnav/store/map_exchange.h"
#include "visnav/store/map_repository.h"

using namespace visnav::store;

namespace {

FeatureBlob features(int count, int seed) {
  std::vector<PackedKeypoint> k;
  std::vector<std::byte> d;
  for (int i = 0; i < count; ++i) {
    k.push_back({float(10 * i + seed), float(7 * i), float(30 * i), 2.0f});
    for (int c = 0; c < 32; ++c)
      d.push_back(std::byte(static_cast<unsigned char>(i * 31 + c + seed)));
  }
  return {count, "orb", DescriptorType::U8, 32, packKeypoints(k), d};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_map_seed OUT\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  const auto work = std::filesystem::path(out).concat(".work.db");
  std::filesystem::remove(work);
  std::int64_t map = 0;
  {
    CaptureWriter writer(Database::open(work));
    {
      auto db = Database::open(work, OpenMode::MustExist);
      map = MapRepository(db).createMap("seed", "fuzz seed");
    }
    for (int i = 0; i < 3; ++i) {
      WaypointCapture c;
      c.mapId = map;
      c.type = i == 1 ? NodeType::Door : NodeType::Corridor;
      c.name = "wp" + std::to_string(i);
      c.pose = {0.5 * i, 0.2 * i, 0.1 * i};
      c.views.push_back(
          {CameraKind::Omni, 0.0, 0.0, {300, 300, 320, 320, 640, 640, {}}, {}, features(4, i)});
      c.views.push_back({CameraKind::Mono,
                         0.3,
                         -0.1,
                         {500, 500, 320, 240, 640, 480, {0.1, -0.02}},
                         {},
                         features(3, 10 + i)});
      if (i > 0) c.edgeFromPrevious = EdgeFromPrevious{};
      const auto r = writer.submit(std::move(c)).get();
      if (!r.ok()) {
        std::cerr << "capture failed: " << r.error << "\n";
        return 1;
      }
    }
  }
  auto db = Database::open(work, OpenMode::MustExist);
  std::filesystem::remove(out);
  const auto counts = exportMap(db, map, out);
  sqlite3* raw = nullptr;
  if (sqlite3_open(out.c_str(), &raw) != SQLITE_OK ||
      sqlite3_exec(raw, "PRAGMA page_size = 512; VACUUM;", nullptr, nullptr, nullptr) !=
          SQLITE_OK) {
    std::cerr << "shrinking " << out.string() << " failed: " << sqlite3_errmsg(raw) << "\n";
    return 1;
  }
  sqlite3_close(raw);
  std::cout << out.string() << ": " << counts.nodes << " nodes, " << counts.views << " views, "
            << counts.edges << " edges, " << std::filesystem::file_size(out) << " bytes\n";
  std::filesystem::remove(work);
  std::filesystem::remove(std::filesystem::path(work).concat("-wal"));
  std::filesystem::remove(std::filesystem::path(work).concat("-shm"));
  return 0;
}
