#include "mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace visnav::simosg {

namespace {
constexpr double kMaxCell_m = 0.5;  // largest side of a lit grid cell
double tiles(double length, double tile_m) {
  return tile_m > 0.0 ? length / tile_m : 1.0;
}
}  // namespace

MeshBuilder::MeshBuilder()
    : vertices_(new osg::Vec3Array), normals_(new osg::Vec3Array), texCoords_(new osg::Vec2Array) {}

void MeshBuilder::addVertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double s,
                            double t) {
  vertices_->push_back(osg::Vec3(float(p.x()), float(p.y()), float(p.z())));
  normals_->push_back(osg::Vec3(float(n.x()), float(n.y()), float(n.z())));
  texCoords_->push_back(osg::Vec2(float(s), float(t)));
}

void MeshBuilder::addRectangle(const Eigen::Vector3d& centre, const Eigen::Vector3d& s,
                               const Eigen::Vector3d& t, double halfS, double halfT, double tile_m,
                               const Eigen::Vector4d* window) {
  // GL's fixed-function lighting is per vertex: a grid of small cells lets a point light
  // shade a large wall, floor or ceiling.
  const Eigen::Vector3d n = s.cross(t).normalized();
  const double ts = tiles(2 * halfS, tile_m), tt = tiles(2 * halfT, tile_m);
  const int cellsS = std::max(1, int(std::ceil(2 * halfS / kMaxCell_m)));
  const int cellsT = std::max(1, int(std::ceil(2 * halfT / kMaxCell_m)));
  const Eigen::Vector3d origin = centre - halfS * s - halfT * t;
  auto corner = [&](int i, int j) {
    const double fs = double(i) / cellsS, ft = double(j) / cellsT;
    const Eigen::Vector3d p = origin + 2 * halfS * fs * s + 2 * halfT * ft * t;
    if (window)
      addVertex(p, n, (*window)[0] + fs * ((*window)[2] - (*window)[0]),
                (*window)[1] + ft * ((*window)[3] - (*window)[1]));
    else
      addVertex(p, n, ts * fs, tt * ft);
  };
  for (int j = 0; j < cellsT; ++j) {
    for (int i = 0; i < cellsS; ++i) {
      corner(i, j);
      corner(i + 1, j);
      corner(i + 1, j + 1);
      corner(i, j);
      corner(i + 1, j + 1);
      corner(i, j + 1);
    }
  }
}

void MeshBuilder::addBox(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
                         const Eigen::Vector3d& halfExtents, double tile_m, bool faceAtlas) {
  int face = 0;
  Eigen::Vector4d cell;
  const auto window = [&]() -> const Eigen::Vector4d* {  // the next face's atlas cell
    const int column = face % 3, row = face / 3;         // row 0 is the image's top: t from 1
    cell = {column / 3.0, 1.0 - (row + 1) / 2.0, (column + 1) / 3.0, 1.0 - row / 2.0};
    ++face;
    return faceAtlas ? &cell : nullptr;
  };
  const Eigen::Vector3d up = axes.col(1);
  // Side faces: outward normal n; seen from outside, right = up x n.
  for (int axis : {0, 2}) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d n = sign * axes.col(axis);
      const double halfWidth = halfExtents[2 - axis];
      addRectangle(centre + halfExtents[axis] * n, up.cross(n), up, halfWidth, halfExtents.y(),
                   tile_m, window());
    }
  }
  const Eigen::Vector3d x = axes.col(0), z = axes.col(2);
  addRectangle(centre + halfExtents.y() * up, x, -z, halfExtents.x(), halfExtents.z(), tile_m,
               window());
  addRectangle(centre - halfExtents.y() * up, x, z, halfExtents.x(), halfExtents.z(), tile_m,
               window());
}

void MeshBuilder::addCylinder(const Eigen::Vector3d& base, double radius, double height,
                              double tile_m, int segments) {
  const Eigen::Vector3d top = base + Eigen::Vector3d(0, height, 0);
  const double circumference = 2 * std::numbers::pi * radius;
  const double tt = tiles(height, tile_m);
  auto radial = [&](int i) {
    // Decreasing angle walks along up x n, i.e. to the right as seen from outside.
    const double a = -2 * std::numbers::pi * i / segments;
    return Eigen::Vector3d(std::cos(a), 0, std::sin(a));
  };
  auto sAt = [&](int i) { return tiles(circumference, tile_m) * i / segments; };
  const int rows = std::max(1, int(std::ceil(height / kMaxCell_m)));
  for (int j = 0; j < rows; ++j) {
    const double f0 = double(j) / rows, f1 = double(j + 1) / rows;
    const Eigen::Vector3d y0 = base + Eigen::Vector3d(0, f0 * height, 0),
                          y1 = base + Eigen::Vector3d(0, f1 * height, 0);
    for (int i = 0; i < segments; ++i) {
      const Eigen::Vector3d n0 = radial(i), n1 = radial(i + 1);
      addVertex(y0 + radius * n0, n0, sAt(i), tt * f0);
      addVertex(y0 + radius * n1, n1, sAt(i + 1), tt * f0);
      addVertex(y1 + radius * n1, n1, sAt(i + 1), tt * f1);
      addVertex(y0 + radius * n0, n0, sAt(i), tt * f0);
      addVertex(y1 + radius * n1, n1, sAt(i + 1), tt * f1);
      addVertex(y1 + radius * n0, n0, sAt(i), tt * f1);
    }
  }
  const Eigen::Vector3d up(0, 1, 0);
  for (int i = 0; i < segments; ++i) {
    const Eigen::Vector3d n0 = radial(i), n1 = radial(i + 1);
    addVertex(top, up, 0.5, 0.5);
    addVertex(top + radius * n0, up, 0.5 + 0.5 * n0.x(), 0.5 - 0.5 * n0.z());
    addVertex(top + radius * n1, up, 0.5 + 0.5 * n1.x(), 0.5 - 0.5 * n1.z());
  }
}

void MeshBuilder::addSphere(const Eigen::Vector3d& centre, double radius, int stacks, int slices) {
  const auto direction = [](double lat, double lon) {
    return Eigen::Vector3d(std::cos(lat) * std::cos(lon), std::sin(lat),
                           -std::cos(lat) * std::sin(lon));
  };
  const auto vertex = [&](int i, int j) {  // i: stack (south to north), j: slice (west to east)
    const double t = double(i) / stacks, s = double(j) / slices;
    const double lat = (t - 0.5) * std::numbers::pi, lon = (s - 0.5) * 2.0 * std::numbers::pi;
    const Eigen::Vector3d n = direction(lat, lon);
    addVertex(centre + radius * n, n, s, t);
  };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      // Counter-clockwise seen from outside: east is to the right when north is up.
      vertex(i, j), vertex(i, j + 1), vertex(i + 1, j + 1);
      vertex(i, j), vertex(i + 1, j + 1), vertex(i + 1, j);
    }
}

void MeshBuilder::addPanorama(const Eigen::Vector3d& base, double radius, double bottom, double top,
                              double from, double to) {
  // Facets of at most 1 deg (0.9 mm of sagitta at 0.5 m), rows of at most kMaxCell_m.
  const int columns = std::max(1, int(std::ceil((to - from) * 180.0 / std::numbers::pi)));
  const int rows = std::max(1, int(std::ceil((top - bottom) / kMaxCell_m)));
  const auto vertex = [&](int i, int j) {  // i: column from `to` (left) to `from`, j: row up
    const double s = double(i) / columns, t = double(j) / rows;
    const double a = to - s * (to - from);
    const Eigen::Vector3d out(std::cos(a), 0.0, -std::sin(a));
    addVertex(base + radius * out + Eigen::Vector3d(0, bottom + t * (top - bottom), 0), -out, s, t);
  };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1);
      vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1);
    }
}

void MeshBuilder::addDisc(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                          double radius, int segments) {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * std::numbers::pi * i / segments,
                 a1 = 2 * std::numbers::pi * (i + 1) / segments;
    addVertex(centre, n, 0.5, 0.5);
    addVertex(centre + radius * (std::cos(a0) * e1 + std::sin(a0) * e2), n, 0, 0);
    addVertex(centre + radius * (std::cos(a1) * e1 + std::sin(a1) * e2), n, 0, 0);
  }
}

osg::ref_ptr<osg::Geometry> MeshBuilder::build() {
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(vertices_.get());
  geometry->setNormalArray(normals_.get(), osg::Array::BIND_PER_VERTEX);
  geometry->setTexCoordArray(0, texCoords_.get(), osg::Array::BIND_PER_VERTEX);
  geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, GLsizei(vertices_->size())));
  geometry->setUseVertexBufferObjects(true);
  return geometry;
}

}  // namespace visnav::simosg
