#pragma once
// Synthetic waypoints and maps, row counts and the crash-test child for test_map_store.

#include <unistd.h>

#include <sqlite3.h>
#include <QCryptographicHash>
#include <QFile>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>

#include <functional>

#include "visnav/store/capture_writer.h"
#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/mission_repository.h"
#include "visnav/store/view_repository.h"

namespace fixtures {

using namespace visnav::store;

inline std::vector<std::byte> randomBytes(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::byte> out(n);
  for (auto& b : out) b = static_cast<std::byte>(rng() & 0xff);
  return out;
}

/// `count` features with `cols` u8 descriptor elements; u, v inside a 640x480 image.
inline FeatureBlob features(int count, int cols, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 640), v(0, 480), phi(0, 360), sigma(1, 20);
  std::vector<PackedKeypoint> k(static_cast<std::size_t>(count));
  for (auto& f : k) f = {u(rng), v(rng), phi(rng), sigma(rng)};
  return {count, "sift",           DescriptorType::U8,
          cols,  packKeypoints(k), randomBytes(static_cast<std::size_t>(count * cols), seed + 1)};
}

/// PNG signature + random bytes: what the store checks of a PNG (it does not decode).
inline EncodedImage fakePng(std::size_t size, std::uint32_t seed) {
  auto bytes = randomBytes(size, seed);
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  for (int i = 0; i < 8; ++i) bytes[static_cast<std::size_t>(i)] = std::byte{sig[i]};
  return {ImageFormat::Png, std::move(bytes)};
}

/// A camera-like BGR image: smooth shading, edges and sensor noise (PNG of a few 100 KB).
inline RawImage texturedImage(int width, int height, std::uint32_t seed) {
  RawImage img{width, height, PixelFormat::Bgr8, {}};
  img.pixels.resize(static_cast<std::size_t>(width * height * 3));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(-2, 2);
  std::size_t i = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int stripe = ((x / 40) + (y / 60)) % 2 ? 60 : 0;
      for (int c = 0; c < 3; ++c) {
        const int value = (x * (c + 1) / 5 + y / 3 + stripe + noise(rng)) & 0xff;
        img.pixels[i++] = static_cast<std::byte>(value);
      }
    }
  }
  return img;
}

inline ViewIntrinsics intrinsics(int width, int height) {
  return {300.0, 300.0, width / 2.0, height / 2.0, width, height, {0.1, -0.02}};
}

/// A waypoint with an omni and a mono view, each with `count` features of `cols` bytes.
inline WaypointCapture waypoint(std::int64_t mapId, int index, EncodedImage omni, EncodedImage mono,
                                int count = 500, int cols = 128, bool edge = true) {
  WaypointCapture c;
  c.mapId = mapId;
  c.type = index % 3 == 0 ? NodeType::Door : NodeType::Corridor;
  c.name = "wp" + std::to_string(index);
  c.pose = {0.5 * index, 0.1 * index, 0.0};
  c.views.push_back({CameraKind::Omni,
                     0.0,
                     0.0,
                     intrinsics(640, 640),
                     {},
                     features(count, cols, static_cast<std::uint32_t>(2 * index))});
  c.views.push_back({CameraKind::Mono,
                     0.3,
                     -0.1,
                     intrinsics(640, 480),
                     {},
                     features(count, cols, static_cast<std::uint32_t>(2 * index + 1))});
  if (!omni.bytes.empty()) c.views[0].image = std::move(omni);  // empty: no image
  if (!mono.bytes.empty()) c.views[1].image = std::move(mono);
  if (edge) c.edgeFromPrevious = EdgeFromPrevious{};
  return c;
}

inline std::int64_t rows(const Database& db, const std::string& table) {
  auto st = db.prepare("SELECT count(*) FROM " + table);
  st.step();
  return st.columnInt64(0);
}

/// SHA-256 of a database file and its -wal file: proves nothing was written.
inline QByteArray fileHash(const QString& path) {
  QCryptographicHash h(QCryptographicHash::Sha256);
  for (const QString& f : {path, path + "-wal"}) {
    QFile in(f);
    if (in.open(QIODevice::ReadOnly)) h.addData(in.readAll());
  }
  return h.result();
}

/// Zeroes the descriptors of the last feature row of the database file `path` (its length and
/// CRC check then fail): a damaged map file for the import's negative controls.
inline void zeroLastFeatureBlob(const QString& path) {
  sqlite3* raw = nullptr;
  sqlite3_open(QFile::encodeName(path).constData(), &raw);
  sqlite3_exec(raw,
               "UPDATE features SET descriptors = zeroblob(length(descriptors)) "
               "WHERE rowid = (SELECT max(rowid) FROM features)",
               nullptr, nullptr, nullptr);
  sqlite3_close(raw);
}

/// The crash-test child: teaches waypoints in a loop through a CaptureWriter and writes the id
/// of every committed node to `fd` once its future has resolved. Never returns normally.
[[noreturn]] inline void teachUntilKilled(const std::string& path, std::int64_t mapId, int fd,
                                          std::uint32_t seed) {
  try {
    CaptureWriter writer(Database::open(path, OpenMode::MustExist));
    for (int i = 0; i < 100000; ++i) {
      auto capture =
          waypoint(mapId, i, fakePng(40'000, seed + i), fakePng(30'000, seed - i), 300, 128, i > 0);
      const CaptureResult r = writer.submit(std::move(capture)).get();
      if (!r.ok()) _exit(3);
      if (::write(fd, &r.nodeId, sizeof r.nodeId) != sizeof r.nodeId) _exit(4);
    }
  } catch (...) {
    _exit(5);
  }
  _exit(0);
}

inline QString storeErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const StoreError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Counts {
  std::int64_t maps, nodes, views, features, edges;
  bool operator==(const Counts&) const = default;
  static Counts of(const Database& db) {
    return {rows(db, "maps"), rows(db, "nodes"), rows(db, "views"), rows(db, "features"),
            rows(db, "edges")};
  }
};

/// A small map: 3 nodes with two views each, edges 1->2, 2->3, 3->1, an object set with a
/// view, a mission with a finished run.
inline std::int64_t buildMap(Database& db, const std::string& name) {
  MapRepository maps(db);
  ViewRepository views(db);
  const auto map = maps.createMap(name, "test map");
  std::int64_t node[3];
  for (int i = 0; i < 3; ++i) {
    node[i] =
        maps.addNode({0, map, NodeType::Corridor, "n" + std::to_string(i), {1.0 * i, 2, 0.1}});
    for (auto cam : {CameraKind::Omni, CameraKind::Mono}) {
      ViewRecord v;
      v.nodeId = node[i];
      v.camera = cam;
      v.intrinsics = fixtures::intrinsics(640, 480);
      auto png = fixtures::fakePng(5000, static_cast<std::uint32_t>(node[i]));
      v.imageFormat = png.format;
      v.image = std::move(png.bytes);
      v.features = fixtures::features(50, 32, static_cast<std::uint32_t>(node[i] * 7));
      views.addView(v);
    }
  }
  for (int i = 0; i < 3; ++i)
    maps.addEdge({0, map, node[i], node[(i + 1) % 3], EdgeType::Door, {"door_pass"}, {}, 2.0, {}});
  const auto set = views.createObjectSet(map, "cup");
  ViewRecord ov;
  ov.objectSetId = set;
  ov.intrinsics = fixtures::intrinsics(640, 480);
  ov.features = fixtures::features(20, 128, 99);
  views.addView(ov);
  MissionRepository missions(db);
  const auto mission = missions.createMission(map, "to n2", node[2]);
  missions.finishRun(missions.startRun(mission), MissionOutcome::Succeeded);
  return map;
}

}  // namespace fixtures
