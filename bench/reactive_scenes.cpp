#include "reactive_scenes.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "visnav/navigation/constant_velocity.h"

namespace visnav::bench {

namespace {

constexpr double kPillarZ = 20.0, kPillarX = 0.75;

std::shared_ptr<navigation::SubsumptionArbiter> stack(
    std::vector<std::shared_ptr<navigation::Behaviour>> layers) {
  return std::make_shared<navigation::SubsumptionArbiter>(std::move(layers));
}

}  // namespace

void textureCorridor(nlohmann::json& world) {
  for (auto& wall : world["walls"]) {
    const double ax = wall["a"][0], bx = wall["b"][0];
    if (ax == bx && std::abs(ax) == 1.2)
      wall["material"] = {{"texture", "floor_gravel.jpg"}, {"tile", 1.0}};
  }
  for (auto& c : world["cylinders"])
    c["material"] = {{"texture", "poster_chelsea.jpg"}, {"tile", 0.5}};
}

PillarPlace pillarPlace(bool pillarLeft) {
  return {pillarLeft ? kPillarX : -kPillarX, kPillarZ, 0.2};
}

ReactiveScenario pillarScenario(const ReactivePaths& paths, bool pillarLeft, std::uint64_t seed,
                                PillarLayers layers) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> lateral(0.30, 0.40), ahead(2.0, 2.5), heading(-2.0, 2.0);
  const double lat = lateral(rng), dist = ahead(rng), head = heading(rng);
  const auto p = pillarPlace(pillarLeft);
  ReactiveScenario sc;
  sc.name = std::string("pillar-") + (pillarLeft ? "left-" : "right-") + std::to_string(seed);
  sc.worldFile = paths.worldFile;
  sc.textureDir = paths.textureDir;
  sc.workDir = paths.workDir;
  sc.seed = seed;
  sc.seconds = 14.0;
  const double startX = pillarLeft ? p.x - lat : p.x + lat;  // +x = the robot's left
  sc.editWorld = [=](nlohmann::json& w) {
    w["cylinders"][0]["centre"] = {p.x, p.z};
    textureCorridor(w);
    setRobotStart(w, startX, p.z - dist, head);
  };
  sc.done = [z = p.z](double, double rz, double) { return rz > z + 0.6; };
  auto memory = std::make_shared<navigation::ReactiveMemory>(sc.reactive.memory);
  auto turn = std::make_shared<navigation::TurnAround>(sc.reactive.turnAround, memory);
  auto oa = sc.reactive.obstacleAvoidance;
  oa.mirrorHeading = layers == PillarLayers::TowardObstacle;
  const double speed = sc.reactive.corridorCentering.speed;
  switch (layers) {
    case PillarLayers::Avoidance:
    case PillarLayers::TowardObstacle:
      sc.stack = stack({turn, std::make_shared<navigation::ObstacleAvoidance>(oa, memory),
                        std::make_shared<navigation::ConstantVelocity>(speed)});
      break;
    case PillarLayers::NoAvoidance:
      sc.stack = stack({turn, std::make_shared<navigation::ConstantVelocity>(speed)});
      break;
    case PillarLayers::CorridorStack:
      sc.stack = nullptr;  // runReactive builds makeLayerStack(Corridor, ...)
      break;
  }
  return sc;
}

double texturelessWallZ(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return 6.0 + std::uniform_real_distribution<double>(3.0, 3.6)(rng);
}

ReactiveScenario texturelessWallScenario(const ReactivePaths& paths, std::uint64_t seed,
                                         bool turnAround) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ahead(3.0, 3.6), lateral(-0.15, 0.15), heading(-3, 3);
  const double wallZ = 6.0 + ahead(rng), x = lateral(rng), head = heading(rng);
  ReactiveScenario sc;
  sc.name = "textureless-wall-" + std::to_string(seed);
  sc.worldFile = paths.worldFile;
  sc.textureDir = paths.textureDir;
  sc.workDir = paths.workDir;
  sc.seed = seed;
  sc.seconds = 16.0;
  sc.editWorld = [=](nlohmann::json& w) {
    textureCorridor(w);
    w["walls"].push_back({{"a", {-1.2, wallZ}},
                          {"b", {1.2, wallZ}},
                          {"material", {0.86, 0.85, 0.80}}});  // plain paint: no texture
    setRobotStart(w, x, 6.0, head);
  };
  sc.reactive.turnAround.disabled = !turnAround;
  // Done once the robot has turned around and driven back 0.5 m.
  sc.done = [](double, double z, double theta) { return std::abs(theta) > 2.6 && z < 6.0 - 0.5; };
  return sc;
}

ReactiveScenario centeringScenario(const ReactivePaths& paths, double offset,
                                   CenteringVariant variant, double seconds) {
  ReactiveScenario sc;
  sc.name = "centering";
  sc.worldFile = paths.worldFile;
  sc.textureDir = paths.textureDir;
  sc.workDir = paths.workDir;
  sc.seconds = seconds;
  sc.editWorld = [=](nlohmann::json& w) {
    textureCorridor(w);
    for (auto& d : w["doors"]) d["open"] = false;
    setRobotStart(w, offset, 12.0, 0.0);
  };
  auto cc = sc.reactive.corridorCentering;
  cc.flipSign = variant == CenteringVariant::FlippedSign;
  if (variant == CenteringVariant::Off)
    sc.stack = stack({std::make_shared<navigation::ConstantVelocity>(cc.speed)});
  else
    sc.stack = stack({std::make_shared<navigation::CorridorCentering>(cc)});
  return sc;
}

}  // namespace visnav::bench
