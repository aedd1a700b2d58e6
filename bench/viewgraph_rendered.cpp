#include "viewgraph_rendered.h"

#include <memory>
#include <stdexcept>

#include "osg_render_service.h"
#include "visnav/vision/feature_extractor.h"
#include "z_up_frame.h"

namespace visnav::bench {

namespace {

sim::World globeWorld(const std::filesystem::path& textureDir, const std::string& texture,
                      const Eigen::Vector3d& centre) {
  sim::World w;
  w.name = "globe rendered";
  w.textureDir = textureDir;
  w.floor.colour = {0.3f, 0.3f, 0.3f};
  w.ceiling.colour = {0.3f, 0.3f, 0.3f};
  w.ambient = {0.9f, 0.9f, 0.9f};  // the map lit evenly: the thesis's globe is a textured model
  sim::Sphere globe;
  globe.name = "globe";
  globe.centre = centre;
  globe.radius = 0.3;
  globe.material.texture = texture;
  w.spheres.push_back(globe);
  return w;
}

}  // namespace

ViewGraphScenario renderedGlobeScenario(const std::filesystem::path& textureDir,
                                        const RenderedGlobeSettings& settings) {
  ViewGraphScenario s = globeScenario(settings.seed, settings.distance);
  s.name = "globe (rendered)";
  s.scene = {};  // nothing of the projected features remains
  const Eigen::Vector3d centre(0, 1.3, 0);
  std::shared_ptr<sim::RenderBackend> renderer;
  try {
    renderer = simosg::createOsgRenderService(globeWorld(textureDir, settings.texture, centre));
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("rendered globe: the renderer: ") + e.what());
  }
  vision::FeatureExtractorSettings es;
  es.kind = vision::ExtractorKind::Orb;
  es.maxFeatures = settings.maxFeatures;
  const auto extractor = std::make_shared<vision::FeatureExtractor>(es);
  // The globe's frame (z to the north pole, x to latitude 0 longitude 0) is sim::Sphere's
  // texture mapping turned z up.
  const Eigen::Isometry3d wMg = worldFromZUp(centre);
  const auto k = s.camera;
  const auto render = [renderer, extractor, wMg, k](const Eigen::Isometry3d& gMc) {
    viewgraph::ViewImage v;
    v.features = extractor->extract(renderer->renderPerspective(wMg * gMc, k));
    return v;
  };
  // Rendering is noise-free and deterministic: every run's camera is the same.
  s.imaging = [render](std::uint64_t) { return ViewCamera{render, render}; };
  s.matcher = viewgraph::verifiedDescriptorMatcher();
  // Depth from the mean pair distance (eq. 5.7): with the mean scale (eq. 5.6) of ORB's pyramid
  // levels the loop stalls 19 mm short of the goal view (docs/viewgraph.md).
  s.controller.moments.depth = servo::DepthMoment::MeanDistance;
  // Two views a grid step apart share a strip of the map, on which the tilt moments can be
  // unobservable: servo the other four DOFs until the strip widens instead of holding still.
  s.controller.moments.servoWithoutTilt = true;
  for (auto& v : s.views) v.image = render(*v.pose);
  return s;
}

}  // namespace visnav::bench
