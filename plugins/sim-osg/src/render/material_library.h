#pragma once
// OSG state sets for sim::Material: a texture read from the world's texture directory (cached,
// shared by every surface using it) or a plain colour, lit by the fixed-function GL lights.
// Private to src/render.

#include <osg/StateSet>
#include <osg/Texture2D>
#include <osg/ref_ptr>

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>

#include "visnav/sim/world.h"

namespace visnav::simosg {

class MaterialLibrary {
 public:
  explicit MaterialLibrary(std::filesystem::path textureDir);

  /// The state set of a material. Throws std::runtime_error naming the file when its texture
  /// cannot be read.
  osg::ref_ptr<osg::StateSet> stateSet(const sim::Material& material);
  /// An unlit plain colour (markers: they stay dark whatever the lighting).
  osg::ref_ptr<osg::StateSet> unlitColour(const Eigen::Vector3f& colour);

 private:
  osg::ref_ptr<osg::Texture2D> texture(const std::string& file);

  std::filesystem::path textureDir_;
  std::map<std::string, osg::ref_ptr<osg::Texture2D>> textures_;
  std::map<std::string, osg::ref_ptr<osg::StateSet>> stateSets_;
};

}  // namespace visnav::simosg
