#include "viewgraph_rendered.h"

#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>

#include "osg_render_service.h"
#include "panorama_texture.h"
#include "visnav/sim/feature_cylinder.h"
#include "visnav/vision/feature_extractor.h"
#include "z_up_frame.h"

namespace visnav::bench {

namespace {

sim::World plainRoom(const std::string& name, const std::filesystem::path& textureDir) {
  sim::World w;
  w.name = name;
  w.textureDir = textureDir;
  w.floor.colour = {0.3f, 0.3f, 0.3f};
  w.ceiling.colour = {0.3f, 0.3f, 0.3f};
  w.ambient = {0.9f, 0.9f, 0.9f};  // lit evenly: the thesis's scenes are textured models
  return w;
}

/// `s` with its images rendered from `world`, whose frame is the scene's turned z up at
/// `origin`: ORB, verified descriptor matches, and the local controller for real features.
ViewGraphScenario rendered(ViewGraphScenario s, const sim::World& world,
                           const Eigen::Vector3d& origin, int maxFeatures) {
  s.scene = {};  // nothing of the projected features remains
  std::shared_ptr<sim::RenderBackend> renderer;
  try {
    renderer = simosg::createOsgRenderService(world);
  } catch (const std::exception& e) {
    throw std::runtime_error(s.name + ": the renderer: " + e.what());
  }
  vision::FeatureExtractorSettings es;
  es.kind = vision::ExtractorKind::Orb;
  es.maxFeatures = maxFeatures;
  const auto extractor = std::make_shared<vision::FeatureExtractor>(es);
  const Eigen::Isometry3d wMs = worldFromZUp(origin);
  const auto k = s.camera;
  const auto render = [renderer, extractor, wMs, k](const Eigen::Isometry3d& sMc) {
    viewgraph::ViewImage v;
    v.features = extractor->extract(renderer->renderPerspective(wMs * sMc, k));
    return v;
  };
  // Rendering is noise-free and deterministic: every run's camera is the same.
  s.imaging = [render](std::uint64_t) { return ViewCamera{render, render}; };
  s.matcher = viewgraph::verifiedDescriptorMatcher();
  // Depth from the mean pair distance (eq. 5.7): with the mean scale (eq. 5.6) of ORB's pyramid
  // levels the loop stalls 19 mm short of the globe's goal view (docs/viewgraph.md).
  s.controller.moments.depth = servo::DepthMoment::MeanDistance;
  // Two views a grid step apart share a strip of the texture, on which the tilt moments can be
  // unobservable: servo the other four DOFs until the strip widens instead of holding still.
  s.controller.moments.servoWithoutTilt = true;
  for (auto& v : s.views) v.image = render(*v.pose);
  return s;
}

/// A directory of its own under the system's temporary one, removed with the object.
struct ScratchDirectory {
  explicit ScratchDirectory(const std::string& stem) {
    std::random_device entropy;
    path = std::filesystem::temp_directory_path() /
           (stem + "-" + std::to_string(std::uniform_int_distribution<unsigned>()(entropy)));
    std::filesystem::create_directories(path);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  std::filesystem::path path;
};

}  // namespace

ViewGraphScenario renderedGlobeScenario(const std::filesystem::path& textureDir,
                                        const RenderedGlobeSettings& settings) {
  ViewGraphScenario s = globeScenario(settings.seed, settings.distance);
  s.name = "globe (rendered)";
  // Rendered runs cost far more than projected ones (the three rendered scenes take 8 min with
  // 150 runs each): 150, not the projected globe's 2 000.
  s.trainingRuns = 150;
  // The globe's frame (z to the north pole, x to latitude 0 longitude 0) is sim::Sphere's
  // texture mapping turned z up.
  const Eigen::Vector3d centre(0, 1.3, 0);
  sim::World w = plainRoom("globe rendered", textureDir);
  sim::Sphere globe;
  globe.name = "globe";
  globe.centre = centre;
  globe.radius = 0.3;
  globe.material.texture = settings.texture;
  w.spheres.push_back(globe);
  return rendered(std::move(s), w, centre, settings.maxFeatures);
}

ViewGraphScenario renderedCylinderScenario(const std::filesystem::path& textureDir,
                                           const RenderedCylinderSettings& settings) {
  ViewGraphScenario s = cylinderScenario(settings.seed);
  s.name = "cylinder (rendered)";
  s.trainingRuns = 150;  // as the rendered globe's
  const sim::CylinderSettings c;
  // The panorama is composed into a scratch directory; the renderer has read it once the
  // reference views are rendered.
  const ScratchDirectory dir("visnav-panorama");
  PanoramaTextureSettings ps;
  ps.skyFraction = (c.top - c.skyAbove) / (c.top - c.bottom);
  ps.photoFraction = (c.skyAbove - c.groundBelow) / (c.top - c.bottom);
  ps.widthOverHeight = c.radius * std::numbers::pi / (c.top - c.bottom);
  composePanoramaTexture(textureDir, dir.path / "panorama.png", ps);
  // The cylinder's frame (z up the axis, azimuth 0 along x, 90 deg along y) turned z up is
  // sim::Panorama's (azimuth 90 deg along -z).
  const Eigen::Vector3d axis(0, 1.0, 0);
  sim::World w = plainRoom("semi-cylinder rendered", dir.path);
  sim::Panorama wall;
  wall.name = "panorama";
  wall.centre = {axis.x(), axis.z()};
  wall.radius = c.radius;
  wall.bottom = axis.y() + c.bottom;
  wall.top = axis.y() + c.top;
  wall.fromDeg = -90.0;
  wall.toDeg = 90.0;
  wall.material.texture = "panorama.png";
  w.panoramas.push_back(wall);
  return rendered(std::move(s), w, axis, settings.maxFeatures);
}

ViewGraphScenario renderedCuboidScenario(const std::filesystem::path& textureDir,
                                         const RenderedCuboidSettings& settings) {
  ViewGraphScenario s = cuboidScenario(settings.seed);
  s.name = "cuboid (rendered)";
  const ScratchDirectory dir("visnav-box");
  // The long sides (+-x), the ends (W's +-z: the scene's -+y), the top and the bottom.
  composeFaceAtlas(textureDir, dir.path / "box.png",
                   {"poster_coffee.jpg", "poster_rocket.jpg", "poster_astronaut.jpg",
                    "poster_camera.jpg", "poster_chelsea.jpg", "map_citylights.jpg"});
  // The scene's frame (z up, the box centred on its origin, 6 x 16 x 4.5 cm along x, y, z) turned
  // z up: its y is W's -z.
  const Eigen::Vector3d centre(0, 1.0, 0);
  sim::World w = plainRoom("product box rendered", dir.path);
  sim::Box box;
  box.name = "product";
  box.centre = {centre.x(), centre.z()};
  box.size = {0.06, 0.16};
  box.bottom = centre.y() - 0.0225;
  box.height = 0.045;
  box.material.texture = "box.png";
  box.faceAtlas = true;
  w.boxes.push_back(box);
  return rendered(std::move(s), w, centre, settings.maxFeatures);
}

}  // namespace visnav::bench
