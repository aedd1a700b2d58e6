#include "viewgraph_scenario.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "visnav/servo/moments_controller.h"
#include "visnav/sim/arm_models.h"
#include "visnav/sim/feature_cylinder.h"
#include "visnav/sim/feature_globe.h"
#include "visnav/sim/view_hemisphere.h"
#include "visnav/viewgraph/view_switcher.h"

namespace visnav::bench {

viewgraph::ViewImage viewImage(const sim::ProjectedView& view) {
  return {view.features, view.ids};
}

ViewGraphScenario globeScenario(std::uint64_t seed, double distance) {
  ViewGraphScenario s;
  s.name = "globe";
  s.camera = geometry::CameraIntrinsics::centred(640, 480, 600.0);
  sim::GlobeSettings g;
  g.seed = seed;
  s.scene = sim::featureGlobe(g);
  sim::ProjectedFeatureCamera capture(s.camera, s.scene, s.noise, seed + 1000);
  const auto add = [&](double lat, double lon, const std::string& name) {
    viewgraph::ReferenceView v;
    v.name = name;
    v.pose = sim::globeCamera(lat, lon, distance);
    v.image = viewImage(capture.view(*v.pose));
    s.views.push_back(std::move(v));
    s.sparse.push_back(!sim::globeIsLand(lat, lon));
  };
  std::vector<std::pair<double, double>> grid;
  for (int lat = 75; lat >= -75; lat -= 15)
    for (int lon = -180; lon < 180; lon += 20) {
      add(lat, lon, std::to_string(lat) + "/" + std::to_string(lon));
      grid.emplace_back(lat, lon);
    }
  add(-90, 0, "south pole");
  grid.emplace_back(-90, 0);
  s.goal = int(s.views.size()) - 1;
  s.start = sim::globeCamera(80, 180, distance);
  // The held-out correlation grows with the runs recorded (seeds 1 / 2 / 3, with criteria):
  // 150 runs 0.91; 1 000 runs 0.967 / 0.953 / 0.952; 2 000 runs 0.967 / 0.963 / 0.967, the
  // thesis's 0.96 on every seed. Recording and training 2 000 runs takes about 35 s.
  s.trainingRuns = 2000;
  s.trainingStart = [grid, distance](int v, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> dLat(-16, 16), dLon(-22, 22), dRoll(-8, 8),
        dDist(0.95, 1.05);
    const auto [lat, lon] = grid.at(std::size_t(v));
    const double la = std::clamp(lat + dLat(rng), -89.0, 85.0);
    return sim::globeCamera(la, lon + dLon(rng), distance * dDist(rng), dRoll(rng));
  };
  return s;
}

servo::GenericMomentsSettings momentSettings(const ViewGraphScenario& scenario) {
  return servo::MomentsController(scenario.camera, scenario.controller).settings().moments;
}

ViewGraphScenario cylinderScenario(std::uint64_t seed) {
  ViewGraphScenario s;
  s.name = "cylinder";
  s.camera = geometry::CameraIntrinsics::centred(640, 480, 600.0);
  sim::CylinderSettings c;
  c.seed = seed;
  s.scene = sim::featureCylinder(c);
  sim::ProjectedFeatureCamera capture(s.camera, s.scene, s.noise, seed + 1000);
  // Wall heights an image spans from the axis: +-radius x (half height / f).
  const double halfSpan = c.radius * 0.5 * s.camera.height / s.camera.fy;
  for (int row = 0; row < 6; ++row)
    for (int col = 0; col < 15; ++col) {
      const double h = 0.25 - 0.05 * row, azimuth = -70.0 + 10.0 * col;
      viewgraph::ReferenceView v;
      v.name = std::to_string(int(azimuth)) + "deg/" + std::to_string(int(100 * h + 0.5)) + "cm";
      v.pose = sim::cylinderCamera(azimuth, h);
      v.image = viewImage(capture.view(*v.pose));
      s.views.push_back(std::move(v));
      const double sky = std::max(0.0, h + halfSpan - c.skyAbove);
      const double ground = std::max(0.0, c.groundBelow - (h - halfSpan));
      s.sparse.push_back((sky + ground) / (2 * halfSpan) >= 0.25);
    }
  s.goal = 14;  // top row, 70°
  s.start = sim::cylinderCamera(-72, 0.26, 3);
  // 150 runs: held-out r 0.946, ORVS 331 iterations; 1 000 runs (about 130 s): 0.962, ORVS 286.
  s.trainingRuns = 1000;
  s.trainingStart = [](int v, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> dAz(-12, 12), dH(-0.06, 0.06), dRoll(-5, 5);
    const double h = 0.25 - 0.05 * (v / 15), azimuth = -70.0 + 10.0 * (v % 15);
    return sim::cylinderCamera(azimuth + dAz(rng), h + dH(rng), dRoll(rng));
  };
  return s;
}

ViewGraphScenario cuboidScenario(std::uint64_t seed) {
  ViewGraphScenario s;
  s.name = "cuboid";
  s.camera = geometry::CameraIntrinsics::centred(640, 480, 600.0);
  s.scene = sim::texturedCuboid({0.06, 0.16, 0.045}, 400, seed);
  s.scene.maxIncidenceDeg = 60.0;  // each face is seen from a cone of views only
  constexpr double kRadius = 0.25, kStep = 22.5;
  sim::ProjectedFeatureCamera capture(s.camera, s.scene, s.noise, seed + 1000);
  const auto grid = sim::hemisphereGrid(kRadius, kStep, 0.0, 0.5 * kStep);
  std::vector<std::size_t> counts;
  for (const auto& p : grid) {
    viewgraph::ReferenceView v;
    v.name = std::to_string(int(std::lround(p.azimuthDeg))) + "/" +
             std::to_string(int(std::lround(p.elevationDeg)));
    v.pose = sim::hemisphereCamera(p);
    v.image = viewImage(capture.view(*v.pose));
    counts.push_back(v.image.features.size());
    s.views.push_back(std::move(v));
  }
  // Sparse: the views that see the fewest features (the box's small end faces, edge-on tops).
  auto sorted = counts;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t median = sorted[sorted.size() / 2];
  for (const auto c : counts) s.sparse.push_back(2 * c < median);
  s.goal = int(s.views.size()) - 1;  // the top view
  // The arm's runs are short (at most 66 iterations under the 10 % rule) and its views see one
  // to three faces: 150 runs leave the model at r 0.46 on held-out runs, 400 at 0.61.
  s.trainingRuns = 400;
  s.start = sim::hemisphereCamera({3.0, 4.0, kRadius}, Eigen::Vector3d::Zero(), 2.0);
  s.trainingStart = [grid, kStep](int v, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> d(-1.1 * kStep, 1.1 * kStep), dRoll(-8, 8),
        dRadius(0.95, 1.05);
    auto p = grid.at(std::size_t(v));
    p.elevationDeg = std::clamp(p.elevationDeg + d(rng), 0.0, 90.0);
    p.azimuthDeg += d(rng);
    p.radius *= dRadius(rng);
    return sim::hemisphereCamera(p, Eigen::Vector3d::Zero(), dRoll(rng));
  };
  const auto home = sim::hemisphereCamera({0.0, 45.0, kRadius});
  s.carrier = [home](const Eigen::Isometry3d& start) -> std::unique_ptr<sim::CameraCarrier> {
    auto arm = std::make_unique<sim::EyeInHandArm>(sim::mountedArm("arm6", home));
    arm->moveTowards(start);
    return arm;
  };
  return s;
}

ViewGraphScenario scenarioByName(const std::string& name, std::uint64_t seed) {
  if (name == "globe") return globeScenario(seed);
  if (name == "cylinder") return cylinderScenario(seed);
  if (name == "cuboid") return cuboidScenario(seed);
  throw std::invalid_argument("unknown scene '" + name + "' (known: globe, cylinder, cuboid)");
}

int viewNamed(const ViewGraphScenario& s, const std::string& name) {
  for (std::size_t v = 0; v < s.views.size(); ++v)
    if (s.views[v].name == name) return int(v);
  return -1;
}

ViewCamera viewCamera(const ViewGraphScenario& s, std::uint64_t seed) {
  if (s.imaging) return s.imaging(seed);
  const auto camera =
      std::make_shared<sim::ProjectedFeatureCamera>(s.camera, s.scene, s.noise, seed);
  return {[camera](const Eigen::Isometry3d& wMc) { return viewImage(camera->view(wMc)); },
          [camera](const Eigen::Isometry3d& wMc) { return viewImage(camera->exactView(wMc)); }};
}

std::unique_ptr<sim::CameraCarrier> carrierAt(const ViewGraphScenario& scenario,
                                              const Eigen::Isometry3d& start) {
  if (scenario.carrier) return scenario.carrier(start);
  return std::make_unique<sim::FreeCameraCarrier>(start);
}

viewgraph::ReferenceViewGraph viewGraph(const ViewGraphScenario& scenario,
                                        const viewgraph::CostModel& model) {
  viewgraph::ReferenceViewGraph g;
  for (const auto& v : scenario.views) g.addView(v);
  g.connect(scenario.matcher,
            viewgraph::costModelEdgeCost(model, scenario.camera, momentSettings(scenario)), 5);
  return g;
}

}  // namespace visnav::bench
