// The door set's layouts (bench/door_layout.h): the default world as a layout and office floors
// generated in code with doors of every kind and distractors.

#include <algorithm>
#include <cmath>
#include <random>

#include "door_cameras.h"
#include "door_layout.h"
#include "visnav/sim/world_loader.h"

namespace visnav::bench {

namespace {

using door::v2;

double luminance(const Eigen::Vector3f& c) {
  return 0.299 * c[2] + 0.587 * c[1] + 0.114 * c[0];
}

/// Does the door stand out from the wall it sits in (frame or leaf textured or of another
/// brightness)? A door painted exactly like its wall, frame included, has no visible posts.
bool hasContrast(const sim::Door& d, const std::vector<sim::Wall>& walls) {
  const sim::Wall* around = nullptr;
  for (const auto& w : walls)
    for (const auto& e : {w.a, w.b})
      if ((e - d.a).norm() < 0.02 || (e - d.b).norm() < 0.02) around = &w;
  if (!around || !around->material.texture.empty()) return true;
  const auto differs = [&](const sim::Material& m) {
    return !m.texture.empty() ||
           std::abs(luminance(m.colour) - luminance(around->material.colour)) > 0.06 ||
           (m.colour - around->material.colour).norm() > 0.1;
  };
  return differs(d.frame) || (!d.open && differs(d.material));
}

sim::Material colour(float r, float g, float b) {
  sim::Material m;
  m.colour = {r, g, b};
  return m;
}
sim::Material texture(const std::string& file, double tile = 0.0) {
  sim::Material m;
  m.texture = file;
  m.textureTile_m = tile;
  return m;
}

struct Gen {
  std::mt19937_64 rng;
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  bool coin(double p) { return std::bernoulli_distribution(p)(rng); }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
  }
};

sim::Poster posterOnWall(double x, bool leftWall, double z0, double z1, double bottom, double top,
                         sim::Material m) {
  sim::Poster p;
  // Facing -x on the left (+x) wall needs a->b along -z; facing +x on the right wall along +z.
  p.a = leftWall ? v2(x, z1) : v2(x, z0);
  p.b = leftWall ? v2(x, z0) : v2(x, z1);
  p.bottom = bottom;
  p.top = top;
  p.material = std::move(m);
  return p;
}

}  // namespace

DoorLayout defaultDoorLayout(const std::filesystem::path& worldFile) {
  DoorLayout l;
  l.name = "default";
  l.world = sim::loadWorld(worldFile);
  for (const auto& d : l.world.doors) l.frameContrast.push_back(hasContrast(d, l.world.walls));
  // The rooms behind the default world's open doors (resources/worlds/make_default_world.py).
  for (const auto& d : l.world.doors) {
    if (!d.open) continue;
    const double x = 0.5 * (d.a.x() + d.b.x()), z = 0.5 * (d.a.y() + d.b.y());
    if (x > 0)
      l.rooms.push_back({x + 0.6, x + 3.4, z - 1.4, z + 1.4});
    else
      l.rooms.push_back({x - 3.4, x - 0.6, z - 1.4, z + 1.4});
  }
  l.xMin = -0.75;
  l.xMax = 0.75;
  l.zMin = -1.0;
  l.zMax = 39.0;
  return l;
}

DoorLayout generatedDoorLayout(const std::filesystem::path& textureDir, std::uint64_t seed,
                               bool heldOut) {
  Gen g{std::mt19937_64(seed * 7919 + 17)};
  DoorLayout l;
  l.name = "generated " + std::to_string(seed);
  l.heldOut = heldOut;
  sim::World& w = l.world;
  w.name = l.name;
  w.textureDir = textureDir;
  const double half = 0.5 * g.uni(2.0, 3.0), length = 26.0, height = 2.6;
  const float pr = float(g.uni(0.74, 0.9)), pg = float(g.uni(0.74, 0.9)),
              pb = float(g.uni(0.72, 0.88));
  const sim::Material paint = colour(pr, pg, pb);
  w.floor = g.coin(0.5) ? texture("floor_gravel.jpg", 1.0) : texture("carpet_grass.jpg", 1.0);
  w.ceiling = colour(0.92f, 0.92f, 0.9f);
  w.ceilingHeight = height;
  w.ambient = {0.3f, 0.3f, 0.3f};
  for (double z = 2.0; z < length; z += 6.0)
    w.lights.push_back({"corridor", {0.0, 2.5, z}, {1, 1, 1}, 0.32f});
  const std::vector<std::string> posters = {
      "poster_astronaut.jpg", "poster_coffee.jpg", "poster_chelsea.jpg", "map_bluemarble.jpg",
      "map_citylights.jpg",   "poster_rocket.jpg", "poster_camera.jpg"};
  // Doors along both walls; distractors in the gaps between them.
  struct Gap {
    double z0, z1;
  };
  std::vector<Gap> gaps[2];
  double zc[2] = {0.8, 0.8};
  std::vector<std::pair<double, double>> doorSpans[2];
  while (true) {
    const int side = g.coin(0.5) ? 0 : 1;  // 0: left wall (+x), 1: right wall (-x)
    // 0 wood, 1 painted, 2 leaf like the wall with a dark frame, 3 leaf and frame like the
    // wall, 4 double; weights 2 2 1 1 2.
    const int kind = std::vector<int>{0, 0, 1, 1, 2, 3, 4, 4}[std::size_t(g.uni(0, 8))];
    const bool dbl = kind == 4;
    const double width = dbl ? g.uni(1.6, 1.8) : g.uni(0.8, 0.95);
    const double z0 = zc[side] + g.uni(1.2, 3.0);
    if (z0 + width > length - 1.0) break;
    gaps[side].push_back({zc[side], z0});
    zc[side] = z0 + width;
    doorSpans[side].push_back({z0, z0 + width});
    const double x = side == 0 ? half : -half;
    sim::Door d;
    d.name = "door " + std::to_string(w.doors.size());
    d.a = side == 0 ? v2(x, z0) : v2(x, z0 + width);
    d.b = side == 0 ? v2(x, z0 + width) : v2(x, z0);
    d.height = 2.0;
    d.frame = colour(0.3f, 0.3f, 0.32f);
    if (g.coin(0.3))
      d.frame = colour(float(g.uni(0.1, 0.5)), float(g.uni(0.1, 0.5)), float(g.uni(0.1, 0.5)));
    switch (kind) {
      case 0:
        d.material = texture("door_wood.jpg");
        break;
      case 1:
        d.material = colour(float(g.uni(0.3, 0.7)), float(g.uni(0.3, 0.7)), float(g.uni(0.3, 0.7)));
        break;
      case 2:
        d.material = paint;
        break;
      case 3:
        d.material = paint;
        d.frame = paint;
        break;
      default:
        d.material = g.coin(0.5) ? texture("door_wood.jpg") : colour(0.55f, 0.58f, 0.62f);
    }
    d.open = kind != 3 && g.coin(0.5);
    if (d.open) {
      // A room behind the open door.
      const double s = side == 0 ? 1.0 : -1.0, depth = 3.4;
      const double r0 = z0 - 0.5, r1 = z0 + width + 0.5, xb = x + s * depth;
      const sim::Material room = colour(0.8f, 0.84f, 0.86f);
      w.walls.push_back({v2(x, r0), v2(xb, r0), height, 0.1, room});
      w.walls.push_back({v2(xb, r0), v2(xb, r1), height, 0.1,
                         g.coin(0.5) ? texture("wall_brick.jpg", 1.0) : room});
      w.walls.push_back({v2(xb, r1), v2(x, r1), height, 0.1, room});
      const double zm = z0 + 0.5 * width;
      w.posters.push_back(posterOnWall(xb - s * 0.05, side == 0, zm - 0.4, zm + 0.4, 1.0, 1.7,
                                       texture(g.pick(posters))));
      sim::Box desk;
      desk.name = "desk";
      desk.centre = v2(x + s * 2.2, zm + (g.coin(0.5) ? 0.6 : -0.6));
      desk.size = {0.8, 0.6};
      desk.height = 0.75;
      desk.material = texture("door_wood.jpg", 0.9);
      w.boxes.push_back(desk);
      w.lights.push_back({"room", {x + s * 1.7, 2.5, zm}, {1, 1, 1}, 0.4f});
      l.rooms.push_back({std::min(x + s * 0.6, xb - s * 0.5), std::max(x + s * 0.6, xb - s * 0.5),
                         r0 + 0.45, r1 - 0.45});
    } else if (dbl) {
      // The seam between the two leaves of a closed double door.
      const double zm = z0 + 0.5 * width, xs = side == 0 ? x - 0.026 : x + 0.026;
      w.posters.push_back(posterOnWall(xs, side == 0, zm - 0.006, zm + 0.006, 0.0, 2.0,
                                       colour(0.15f, 0.15f, 0.15f)));
    }
    w.doors.push_back(d);
  }
  for (int side = 0; side < 2; ++side) gaps[side].push_back({zc[side], length});
  // Corridor walls with the door gaps, then distractors in the gaps.
  w.walls.push_back({v2(-half, 0.0), v2(half, 0.0), height, 0.1, paint});
  w.walls.push_back({v2(-half, length), v2(half, length), height, 0.1, paint});
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? half : -half, s = side == 0 ? -1.0 : 1.0;  // s: into the corridor
    for (const auto& gp : gaps[side]) {
      w.walls.push_back({v2(x, gp.z0), v2(x, gp.z1), height, 0.1, paint});
      const double free0 = gp.z0 + 0.3, free1 = gp.z1 - 0.3;
      if (free1 - free0 < 0.5) continue;
      const int what = int(g.uni(0, 5));
      if (what == 0 || what == 4) {
        const double pw = std::min(free1 - free0, g.uni(0.4, 1.4)), p0 = g.uni(free0, free1 - pw);
        const double bottom = g.uni(0.8, 1.2), top = g.uni(1.6, 2.1);
        w.posters.push_back(posterOnWall(x + s * 0.05, side == 0, p0, p0 + pw, bottom, top,
                                         texture(g.pick(posters))));
      } else if (what == 1) {
        sim::Box b;
        b.name = "shelf";
        const double bw = std::min(free1 - free0, g.uni(0.6, 1.4)), b0 = g.uni(free0, free1 - bw);
        b.centre = v2(x + s * 0.25, b0 + 0.5 * bw);
        b.size = {0.35, bw};
        b.height = g.uni(0.8, 1.6);
        b.material = g.coin(0.5)
                         ? texture(g.pick(std::vector<std::string>{
                                       "door_wood.jpg", "floor_gravel.jpg", "carpet_grass.jpg"}),
                                   0.6)
                         : colour(0.45f, 0.35f, 0.3f);
        w.boxes.push_back(b);
      } else if (what == 2) {
        sim::Cylinder c;
        c.name = "pillar";
        c.radius = g.uni(0.15, 0.22);
        c.centre = v2(x + s * (0.3 + c.radius), g.uni(free0, free1));
        c.height = height;
        c.material = colour(0.75f, 0.74f, 0.72f);
        w.cylinders.push_back(c);
      }
    }
  }
  for (const auto& d : w.doors) l.frameContrast.push_back(hasContrast(d, w.walls));
  l.xMin = -half + 0.45;
  l.xMax = half - 0.45;
  l.zMin = 0.6;
  l.zMax = length - 0.6;
  return l;
}

}  // namespace visnav::bench
