#include "servo_poster_world.h"

#include <numbers>
#include <stdexcept>

namespace visnav::ui {

ServoPosterWorld servoPosterWorld(const bench::ServoScenario& s,
                                  const std::filesystem::path& textureDir,
                                  const std::string& texture) {
  if (s.scene != "poster")
    throw std::invalid_argument("scenario '" + s.name + "': scene '" + s.scene +
                                "' has no rendered counterpart (only the poster is rendered)");
  constexpr double kPosterCentreHeight = 1.4;  // m above the floor in W
  ServoPosterWorld out;
  // S -> W: x stays, y (down) becomes -y (up), z (into the poster) becomes -z; S's origin
  // (the poster plane's origin) sits kPosterCentreHeight above the floor.
  out.wMs.linear() =
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  out.wMs.translation() = Eigen::Vector3d(0, kPosterCentreHeight, 0);

  sim::World& w = out.world;
  w.name = "servo-poster-" + s.name;
  w.textureDir = textureDir;
  w.floor.colour = {0.45f, 0.45f, 0.47f};
  w.ceiling.colour = {0.92f, 0.92f, 0.9f};
  w.ceilingHeight = 3.0;
  w.ambient = {0.35f, 0.35f, 0.35f};
  const double cx = s.sceneCentre.x(), cy = s.sceneCentre.y();
  sim::Poster p;
  // a on the right, b on the left: the poster faces +z of W, towards the camera (S's -z).
  p.a = {cx + 0.5 * s.posterWidth, 0.0};
  p.b = {cx - 0.5 * s.posterWidth, 0.0};
  p.bottom = kPosterCentreHeight - (cy + 0.5 * s.posterHeight);
  p.top = kPosterCentreHeight - (cy - 0.5 * s.posterHeight);
  p.material.texture = texture;
  w.posters.push_back(p);
  sim::Wall wall;  // plain (featureless) wall the poster hangs on
  wall.a = {-3.0, -0.06};
  wall.b = {3.0, -0.06};
  wall.thickness = 0.1;
  wall.height = w.ceilingHeight;
  wall.material.colour = {0.78f, 0.76f, 0.72f};
  w.walls.push_back(wall);
  sim::Light light;
  light.name = "servo-key";
  light.position = {0.3, 2.6, 1.5};
  light.intensity = 1.0f;
  w.lights.push_back(light);
  return out;
}

}  // namespace visnav::ui
