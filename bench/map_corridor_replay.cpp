// Corridor replay (fig. 3.3): ten waypoints taught in front of the doors of the default
// corridor, then the corridor driven again unchanged, laterally offset, and under changed
// lighting with every door closed. The localizer sees only the omni images; the camera poses
// are the scenario's ground truth and are used only to score its answers.

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "bench_clock.h"
#include "map_localization.h"
#include "osg_render_service.h"
#include "visnav/navigation/localizer.h"
#include "visnav/navigation/place_features.h"
#include "visnav/navigation/place_loader.h"
#include "visnav/sim/world_loader.h"
#include "visnav/store/capture_writer.h"
#include "visnav/store/database.h"
#include "visnav/store/feature_codec.h"
#include "visnav/store/map_repository.h"
#include "visnav/vision/feature_extractor.h"

namespace visnav::bench {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

Eigen::Isometry3d omniAt(double x, double z, double height) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();  // heading +z (theta = 0)
  m.translation() = Eigen::Vector3d(x, height, z);
  return m;
}

/// Centre z of the corridor doors (|x| of both posts = half the corridor width), by z.
std::vector<double> corridorDoors(const sim::World& w, double& corridorWidth) {
  std::vector<double> z;
  corridorWidth = 0;
  for (const auto& d : w.doors) {
    if (std::abs(d.a.x() - d.b.x()) > 1e-6) continue;  // doors in the side walls only
    z.push_back(0.5 * (d.a.y() + d.b.y()));
    corridorWidth = std::max(corridorWidth, 2.0 * std::abs(d.a.x()));
  }
  std::sort(z.begin(), z.end());
  return z;
}

/// Fig. 3.3 d: another time of day (dimmer, warmer light, less ambient) and every door closed.
sim::World changedLighting(sim::World w) {
  for (auto& l : w.lights) {
    l.intensity *= 0.6f;
    l.colour = {1.0f, 0.82f, 0.62f};
  }
  w.ambient *= 0.6f;
  for (auto& d : w.doors) d.open = false;
  return w;
}

}  // namespace

std::string toString(ReplayVariant v) {
  switch (v) {
    case ReplayVariant::Offset:
      return "offset";
    case ReplayVariant::Lighting:
      return "lighting";
    case ReplayVariant::Unchanged:
      break;
  }
  return "unchanged";
}

CorridorReplay corridorReplay(const CorridorReplayOptions& o,
                              const std::vector<ReplayVariant>& variants) {
  const sim::World world = sim::loadWorld(o.worldFile);
  double width = 0;
  auto doors = corridorDoors(world, width);
  if (static_cast<int>(doors.size()) < o.waypoints)
    throw std::runtime_error(o.worldFile.string() + ": " + std::to_string(doors.size()) +
                             " corridor doors, the replay needs " + std::to_string(o.waypoints));
  doors.resize(static_cast<std::size_t>(o.waypoints));
  const double h = world.robot.omniHeight;
  const vision::FeatureExtractor extractor(navigation::placeFeatureSettings(o.maxFeatures));

  CorridorReplay result;
  result.waypointZ = doors;
  const fs::path dir =
      fs::temp_directory_path() / ("visnav-corridor-replay-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::map<std::int64_t, int> waypointOf;
  std::unique_ptr<navigation::Localizer> localizer;
  {
    // Teach: one omni view per waypoint, committed like teach mode does, loaded back.
    auto renderer = simosg::createOsgRenderService(world);
    auto db = store::Database::open(dir / "corridor.db");
    const auto mapId = store::MapRepository(db).createMap("corridor replay");
    const auto& om = world.robot.omni;
    std::int64_t previous = 0;
    for (int i = 0; i < o.waypoints; ++i) {
      const auto features = extractor.extract(renderer->renderOmni(omniAt(0, doors[i], h), om));
      result.taughtFeatures.push_back(static_cast<int>(features.size()));
      store::WaypointCapture c;
      c.mapId = mapId;
      c.type = store::NodeType::Door;
      c.name = "door " + std::to_string(i);
      c.pose = {0.0, doors[i], 0.0};
      c.views.push_back({store::CameraKind::Omni,
                         0,
                         0,
                         {om.h, om.h, om.size / 2.0, om.size / 2.0, om.size, om.size, {}},
                         std::monostate{},
                         store::toFeatureBlob(features)});
      if (previous) c.edgeFromPrevious = store::EdgeFromPrevious{previous};
      const auto r = store::commitWaypoint(db, std::move(c), previous);
      if (!r.ok()) throw std::runtime_error("corridor replay: teaching failed: " + r.error);
      waypointOf[r.nodeId] = i;
      previous = r.nodeId;
    }
    auto places = navigation::loadPlaces(db, mapId);
    localizer = std::make_unique<navigation::Localizer>(
        navigation::TopologicalGraph(store::MapRepository(db).graph(mapId)),
        std::move(places.places), o.localizer);
  }
  fs::remove_all(dir);

  for (const auto variant : variants) {
    const sim::World w = variant == ReplayVariant::Lighting ? changedLighting(world) : world;
    auto renderer = simosg::createOsgRenderService(w);
    const double x = variant == ReplayVariant::Offset ? -o.offsetShare * width : 0.0;
    localizer->relocalizeHere();  // every drive starts without knowing where it is
    ReplayRun run;
    run.variant = variant;
    double extractMs = 0, localizeMs = 0;
    std::vector<bool> seen(static_cast<std::size_t>(o.waypoints), false);
    const double z0 = doors.front() - 1.5, z1 = doors.back() + 1.5;
    for (double z = z0; z <= z1 + 1e-9; z += o.step) {
      ReplayFrame f;
      f.x = x;
      f.z = z;
      double bestDist = 1e9;
      for (int i = 0; i < o.waypoints; ++i)
        if (std::abs(z - doors[i]) < bestDist - 1e-6) {
          bestDist = std::abs(z - doors[i]);
          f.nearest = i;
        }
      const auto t0 = Clock::now();
      const auto features = extractor.extract(renderer->renderOmni(omniAt(x, z, h), w.robot.omni));
      extractMs += msSince(t0);
      const auto s = localizer->localize(features);
      localizeMs += s.elapsedMs;
      f.status = s.describe();
      f.bestSimilarity = s.similarity;
      for (const auto& [node, i] : waypointOf)
        if (i == f.nearest) f.nearestActivation = s.activation(node);
      if (s.state == navigation::LocalizationState::AtNode) {
        f.atWaypoint = waypointOf.at(s.node);
        seen[static_cast<std::size_t>(f.atWaypoint)] = true;
        // bracketing waypoints: the last one at or behind z and the first one ahead
        const int k = f.atWaypoint;
        const bool brackets =
            (doors[k] <= z + 1e-6 && (k + 1 == o.waypoints || doors[k + 1] > z)) ||
            (doors[k] >= z - 1e-6 && (k == 0 || doors[k - 1] < z));
        if (!brackets)
          ++run.falseActivations;
        else if (std::abs(z - doors[k]) > bestDist + 1e-6)  // a tie (half-way) is not early
          ++run.earlyActivations;
        if (run.sequence.empty() || run.sequence.back() != f.atWaypoint)
          run.sequence.push_back(f.atWaypoint);
      }
      run.frames.push_back(f);
    }
    run.recognised = static_cast<int>(std::count(seen.begin(), seen.end(), true));
    run.inOrder = std::is_sorted(run.sequence.begin(), run.sequence.end(), std::less<>());
    run.meanExtractMs = extractMs / std::max<std::size_t>(1, run.frames.size());
    run.meanLocalizeMs = localizeMs / std::max<std::size_t>(1, run.frames.size());
    result.runs.push_back(std::move(run));
  }
  return result;
}

}  // namespace visnav::bench
