#include "material_library.h"

#include <osg/Image>
#include <osg/Material>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace visnav::simosg {

namespace {

constexpr int kMaxTextureSide = 2048;

osg::Vec4 rgba(const Eigen::Vector3f& c) {
  return osg::Vec4(c.x(), c.y(), c.z(), 1.0f);
}

std::string key(const sim::Material& m) {
  char colour[64];
  std::snprintf(colour, sizeof colour, "|%.6f,%.6f,%.6f", m.colour.x(), m.colour.y(), m.colour.z());
  return m.texture.empty() ? std::string("colour") + colour : "texture|" + m.texture;
}

/// An OpenCV BGR image as an RGB osg::Image whose first row is the bottom of the picture
/// (GL's texture origin), so the picture shows upright.
osg::ref_ptr<osg::Image> toOsgImage(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  cv::flip(rgb, rgb, 0);
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(rgb.cols, rgb.rows, 1, GL_RGB, GL_UNSIGNED_BYTE, 1);
  image->setInternalTextureFormat(GL_RGB8);
  for (int row = 0; row < rgb.rows; ++row)
    std::memcpy(image->data(0, row), rgb.ptr(row), size_t(rgb.cols) * 3);
  return image;
}

}  // namespace

MaterialLibrary::MaterialLibrary(std::filesystem::path textureDir)
    : textureDir_(std::move(textureDir)) {}

osg::ref_ptr<osg::Texture2D> MaterialLibrary::texture(const std::string& file) {
  if (auto found = textures_.find(file); found != textures_.end()) return found->second;
  const std::filesystem::path path = textureDir_ / file;
  cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (bgr.empty())
    throw std::runtime_error("visnav render: cannot read texture '" + file + "' (" + path.string() +
                             ")");
  const int side = std::max(bgr.cols, bgr.rows);
  if (side > kMaxTextureSide) {
    const double scale = double(kMaxTextureSide) / side;
    cv::resize(bgr, bgr, cv::Size(), scale, scale, cv::INTER_AREA);
  }
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(toOsgImage(bgr).get());
  texture->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
  texture->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  texture->setResizeNonPowerOfTwoHint(false);  // GL 2 takes any size; no CPU rescale
  texture->setUnRefImageDataAfterApply(true);
  textures_.emplace(file, texture);
  return texture;
}

osg::ref_ptr<osg::StateSet> MaterialLibrary::stateSet(const sim::Material& material) {
  const std::string k = key(material);
  if (auto found = stateSets_.find(k); found != stateSets_.end()) return found->second;
  osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
  // A textured surface shows the picture's own colours (modulated by the light only).
  const Eigen::Vector3f colour =
      material.texture.empty() ? material.colour : Eigen::Vector3f(1.0f, 1.0f, 1.0f);
  osg::ref_ptr<osg::Material> gl = new osg::Material;
  gl->setAmbient(osg::Material::FRONT_AND_BACK, rgba(colour));
  gl->setDiffuse(osg::Material::FRONT_AND_BACK, rgba(colour));
  gl->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
  gl->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
  state->setAttributeAndModes(gl.get(), osg::StateAttribute::ON);
  if (!material.texture.empty())
    state->setTextureAttributeAndModes(0, texture(material.texture).get(), osg::StateAttribute::ON);
  stateSets_.emplace(k, state);
  return state;
}

osg::ref_ptr<osg::StateSet> MaterialLibrary::unlitColour(const Eigen::Vector3f& colour) {
  osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
  osg::ref_ptr<osg::Material> gl = new osg::Material;
  gl->setEmission(osg::Material::FRONT_AND_BACK, rgba(colour));
  gl->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
  gl->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
  gl->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
  state->setAttributeAndModes(gl.get(), osg::StateAttribute::ON);
  return state;
}

}  // namespace visnav::simosg
