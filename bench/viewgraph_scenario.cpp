#include "viewgraph_scenario.h"

#include <algorithm>

#include "visnav/servo/moments_controller.h"
#include "visnav/sim/feature_globe.h"
#include "visnav/viewgraph/view_switcher.h"

namespace visnav::bench {

viewgraph::ViewImage viewImage(const sim::ProjectedView& view) {
  return {view.features, view.ids};
}

ViewGraphScenario globeScenario(std::uint64_t seed) {
  ViewGraphScenario s;
  s.name = "globe";
  s.camera.width = 640;
  s.camera.height = 480;
  s.camera.fx = s.camera.fy = 600.0;
  s.camera.cx = 319.5;
  s.camera.cy = 239.5;
  sim::GlobeSettings g;
  g.seed = seed;
  s.scene = sim::featureGlobe(g);
  constexpr double kDistance = 0.45;
  sim::ProjectedFeatureCamera capture(s.camera, s.scene, s.noise, seed + 1000);
  const auto add = [&](double lat, double lon, const std::string& name) {
    viewgraph::ReferenceView v;
    v.name = name;
    v.pose = sim::globeCamera(lat, lon, kDistance);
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
  s.start = sim::globeCamera(80, 180, kDistance);
  s.trainingStart = [grid, kDistance](int v, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> dLat(-16, 16), dLon(-22, 22), dRoll(-8, 8),
        dDist(0.95, 1.05);
    const auto [lat, lon] = grid.at(std::size_t(v));
    const double la = std::clamp(lat + dLat(rng), -89.0, 85.0);
    return sim::globeCamera(la, lon + dLon(rng), kDistance * dDist(rng), dRoll(rng));
  };
  return s;
}

servo::GenericMomentsSettings momentSettings(const ViewGraphScenario& scenario) {
  return servo::MomentsController(scenario.camera).settings().moments;
}

viewgraph::ReferenceViewGraph viewGraph(const ViewGraphScenario& scenario,
                                        const viewgraph::CostModel& model) {
  viewgraph::ReferenceViewGraph g;
  for (const auto& v : scenario.views) g.addView(v);
  g.connect(viewgraph::labelMatcher(),
            viewgraph::costModelEdgeCost(model, scenario.camera, momentSettings(scenario)), 5);
  return g;
}

}  // namespace visnav::bench
