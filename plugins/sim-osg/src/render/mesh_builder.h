#pragma once
// Builds triangle meshes with normals and texture coordinates in the world frame W (y up).
// Texture coordinates are in tiles: with tile_m > 0 a face of width w gets s in [0, w / tile_m]
// (the texture repeats every tile_m metres); with tile_m == 0 the texture is stretched once.
// Private to src/render.

#include <osg/Array>
#include <osg/Geometry>
#include <osg/ref_ptr>

#include <Eigen/Geometry>

namespace visnav::simosg {

class MeshBuilder {
 public:
  MeshBuilder();

  /// A rectangle centred at `centre` spanned by the unit vectors s (texture s, to the right as
  /// seen from the front) and t (texture t, up); its front (normal) is s x t.
  /// `window` (s0, t0, s1, t1), when given, maps the rectangle onto that part of the texture
  /// instead (a cell of an atlas; tile_m is then ignored).
  void addRectangle(const Eigen::Vector3d& centre, const Eigen::Vector3d& s,
                    const Eigen::Vector3d& t, double halfS, double halfT, double tile_m,
                    const Eigen::Vector4d* window = nullptr);

  /// A closed box: centre, orientation (columns = box axes in W) and half extents along them.
  /// The texture is upright and not mirrored on every side face as seen from outside.
  /// With `faceAtlas` the texture is a 3 x 2 atlas, one cell a face, stretched once: the top row
  /// +x, -x, +z, the bottom row -z, top, bottom (the box's own axes).
  void addBox(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
              const Eigen::Vector3d& halfExtents, double tile_m, bool faceAtlas = false);

  /// An upright cylinder standing on `base` (side and top cap).
  void addCylinder(const Eigen::Vector3d& base, double radius, double height, double tile_m,
                   int segments = 32);

  /// A sphere with an equirectangular texture (sim::Sphere): t from the south pole (0) to the
  /// north pole (1) along +y, s from longitude -180° (0) eastwards, longitude 0 along +x and
  /// 90° E along -z.
  void addSphere(const Eigen::Vector3d& centre, double radius, int stacks = 64, int slices = 128);

  /// The inside of an upright cylinder's arc (sim::Panorama) around the axis through `base`
  /// (at height 0), from azimuth `from` to `to` (rad, 0 along +x, pi/2 along -z), heights
  /// `bottom` to `top`; normals towards the axis, the texture stretched once, unmirrored from
  /// inside (s = 0 at `to`).
  void addPanorama(const Eigen::Vector3d& base, double radius, double bottom, double top,
                   double from, double to);

  /// A flat disc facing `normal`.
  void addDisc(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius,
               int segments = 24);

  bool empty() const { return vertices_->empty(); }
  /// The finished geometry (the builder must not be used afterwards).
  osg::ref_ptr<osg::Geometry> build();

 private:
  void addVertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double s, double t);

  osg::ref_ptr<osg::Vec3Array> vertices_;
  osg::ref_ptr<osg::Vec3Array> normals_;
  osg::ref_ptr<osg::Vec2Array> texCoords_;
};

}  // namespace visnav::simosg
