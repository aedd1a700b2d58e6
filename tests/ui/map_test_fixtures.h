#pragma once
// Maps for the map-view tests and the user guide's screenshot, built through the store API.

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <cmath>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "visnav/store/database.h"
#include "visnav/store/feature_codec.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/view_repository.h"
#include "visnav/teach/edge_rules.h"
#include "visnav/vision/feature_extractor.h"
#include "visnav_build_paths.h"

namespace mapfixtures {

using namespace visnav::store;

inline std::vector<std::byte> pngBytes(const QImage& image) {
  QByteArray data;
  QBuffer buffer(&data);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  const auto* p = reinterpret_cast<const std::byte*>(data.constData());
  return {p, p + data.size()};
}

/// A view of `image` with `features` attached.
inline std::int64_t addView(Database& db, std::int64_t node, CameraKind camera, const QImage& image,
                            const FeatureBlob& features) {
  ViewRecord v;
  v.nodeId = node;
  v.camera = camera;
  v.intrinsics = {
      300, 300, image.width() / 2.0, image.height() / 2.0, image.width(), image.height(), {}};
  v.imageFormat = ImageFormat::Png;
  v.image = pngBytes(image);
  v.features = features;
  return ViewRepository(db).addView(v);
}

/// `count` keypoints on a diagonal of a 320x240 image: u = 10 + 10 i, v = 8 + 8 i.
inline FeatureBlob diagonalFeatures(int count) {
  std::vector<PackedKeypoint> k;
  for (int i = 0; i < count; ++i) k.push_back({10.0f + 10 * i, 8.0f + 8 * i, 30.0f * i, 4.0f});
  std::vector<std::byte> d(static_cast<std::size_t>(count) * 32, std::byte{7});
  return {count, "orb", DescriptorType::U8, 32, packKeypoints(k), d};
}

inline QImage testImage(int seed) {
  QImage img(320, 240, QImage::Format_RGB888);
  img.fill(QColor(40 + 20 * seed, 90, 140));
  QPainter p(&img);
  p.setBrush(Qt::white);
  p.drawRect(40 + 10 * seed, 60, 80, 100);
  return img;
}

struct SmallMap {
  std::int64_t map = 0, a = 0, b = 0, c = 0;
  std::int64_t ab = 0, bc = 0, cb = 0, ac = 0;
};

/// Three nodes: A corridor (0, 0), B door (0, 3), C room (2, 3); edges A->B corridor,
/// B->C door, C->B door, A->C open space; one view with 25 features each.
inline SmallMap buildSmallMap(Database& db, const std::string& name) {
  MapRepository maps(db);
  SmallMap m;
  m.map = maps.createMap(name);
  m.a = maps.addNode({0, m.map, NodeType::Corridor, "A", {0, 0, 0}});
  m.b = maps.addNode({0, m.map, NodeType::Door, "B", {0, 3, 0}});
  m.c = maps.addNode({0, m.map, NodeType::Room, "C", {2, 3, 1.57}});
  int seed = 0;
  for (auto n : {m.a, m.b, m.c})
    addView(db, n, CameraKind::Mono, testImage(seed++), diagonalFeatures(25));
  const auto edge = [&](std::int64_t f, std::int64_t t, EdgeType type,
                        std::vector<std::string> behaviours = {}) {
    return maps.addEdge({0, m.map, f, t, type, std::move(behaviours), {}, 1.0, {}});
  };
  m.ab = edge(m.a, m.b, EdgeType::Corridor);
  m.bc = edge(m.b, m.c, EdgeType::Door);
  m.cb = edge(m.c, m.b, EdgeType::Door);
  // As teach mode stores it: with the type's behaviour set.
  m.ac = edge(m.a, m.c, EdgeType::OpenSpace, visnav::teach::defaultBehaviours(EdgeType::OpenSpace));
  return m;
}

/// A texture of resources/textures scaled to 640x480, as a BGR image.
inline QImage texture(const QString& file) {
  QImage img(QString::fromStdString(visnav::build_paths::sourcePath("/resources/textures/")) +
             file);
  return img.scaled(640, 480, Qt::IgnoreAspectRatio, Qt::SmoothTransformation)
      .convertToFormat(QImage::Format_BGR888);
}

inline FeatureBlob siftOf(const QImage& bgr) {
  const cv::Mat mat(bgr.height(), bgr.width(), CV_8UC3, const_cast<uchar*>(bgr.constBits()),
                    static_cast<std::size_t>(bgr.bytesPerLine()));
  visnav::vision::FeatureExtractor extractor({.maxFeatures = 300});
  return toFeatureBlob(extractor.extract(mat.clone()));
}

struct CorridorMap {
  std::int64_t map = 0;
  std::vector<std::int64_t> doors;  ///< waypoints in front of doors 0..9
  std::int64_t start = 0, room0 = 0, room1 = 0, room9 = 0;
};

/// The default world's corridor as taught (fig. 3.3 a): a start node, ten waypoints in front of
/// doors 0-9 (left doors at +x, right at -x, every 3.5 m from z 2), rooms behind doors 0, 1 and
/// 9; corridor edges both ways along the corridor, door edges into the rooms. Door views show
/// the shared door texture, the others posters; SIFT features of each image.
inline CorridorMap buildCorridorMap(Database& db) {
  MapRepository maps(db);
  CorridorMap m;
  m.map = maps.createMap("default corridor", "taught along resources/worlds/default.json");
  const auto node = [&](NodeType t, const std::string& name, double x, double z, double th,
                        const QString& tex) {
    const auto id = maps.addNode({0, m.map, t, name, {x, z, th}});
    const QImage img = texture(tex);
    addView(db, id, CameraKind::Mono, img, siftOf(img));
    return id;
  };
  const auto both = [&](std::int64_t a, std::int64_t b, EdgeType t) {
    maps.addEdge({0, m.map, a, b, t, {}, {}, 1.0, {}});
    maps.addEdge({0, m.map, b, a, t, {}, {}, 1.0, {}});
  };
  const QString posters[] = {"poster_astronaut.jpg", "poster_coffee.jpg", "poster_chelsea.jpg",
                             "poster_rocket.jpg", "poster_camera.jpg"};
  m.start = node(NodeType::Corridor, "start", 0.02, 0.0, 0.0, "wall_brick.jpg");
  std::int64_t previous = m.start;
  for (int i = 0; i < 10; ++i) {
    const double side = i % 2 == 0 ? 1.0 : -1.0;  // even doors on the left (+x)
    // Odometry drifts a little along the corridor (as taught, not ground truth).
    const double drift = 0.004 * i * i;
    const auto id = node(NodeType::Door, "door " + std::to_string(i), 0.35 * side + drift,
                         2.0 + 3.5 * i, 0.0, i % 3 == 0 ? "door_wood.jpg" : posters[i % 5]);
    both(previous, id, EdgeType::Corridor);
    m.doors.push_back(id);
    previous = id;
  }
  m.room0 = node(NodeType::Room, "room 0", 3.3, 2.4, 1.57, "carpet_grass.jpg");
  m.room1 = node(NodeType::Room, "room 1", -3.3, 5.9, -1.57, "poster_coffee.jpg");
  m.room9 = node(NodeType::Room, "room 9", -3.1, 34.3, -1.57, "poster_rocket.jpg");
  both(m.doors[0], m.room0, EdgeType::Door);
  both(m.doors[1], m.room1, EdgeType::Door);
  both(m.doors[9], m.room9, EdgeType::Door);
  maps.markDamaged(m.doors[7], "view 9: keypoints: CRC-32 mismatch");
  return m;
}

}  // namespace mapfixtures
