#include "world_scene.h"

#include <osg/LightModel>

#include <iostream>
#include <stdexcept>

#include "frames.h"
#include "material_library.h"
#include "scene_objects.h"

namespace visnav::simosg {

namespace {

/// Fixed-function point light at a W position, diffuse = colour x intensity, no attenuation
/// (the ambient term comes from World::ambient through the light model).
void configure(osg::Light& gl, const sim::Light& light) {
  const Eigen::Vector3f c = light.colour * light.intensity;
  gl.setPosition(osg::Vec4(float(light.position.x()), float(light.position.y()),
                           float(light.position.z()), 1.0f));
  gl.setAmbient(osg::Vec4(0, 0, 0, 1));
  gl.setDiffuse(osg::Vec4(c.x(), c.y(), c.z(), 1));
  gl.setSpecular(osg::Vec4(0, 0, 0, 1));
  gl.setConstantAttenuation(1.0f);
  gl.setLinearAttenuation(0.0f);
  gl.setQuadraticAttenuation(0.0f);
}

}  // namespace

WorldScene::WorldScene(const sim::World& world) : root_(new osg::MatrixTransform) {
  root_->setMatrix(toOsgMatrix(osgFromWorld()));
  MaterialLibrary materials(world.textureDir);
  addWorldObjects(world, materials, *root_);

  osg::StateSet* state = root_->getOrCreateStateSet();
  osg::ref_ptr<osg::LightModel> model = new osg::LightModel;
  model->setAmbientIntensity(osg::Vec4(world.ambient.x(), world.ambient.y(), world.ambient.z(), 1));
  model->setTwoSided(false);
  model->setLocalViewer(false);
  state->setAttributeAndModes(model.get(), osg::StateAttribute::ON);
  state->setMode(GL_LIGHTING, osg::StateAttribute::ON);
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);

  worldLightCount_ = world.lights.size();
  if (worldLightCount_ > kMaxLights)
    std::cerr << "visnav render: world has " << worldLightCount_ << " lights, using the first "
              << kMaxLights << "\n";
  for (std::size_t i = 0; i < std::min(worldLightCount_, kMaxLights); ++i) {
    osg::ref_ptr<osg::Light> gl = new osg::Light(int(i));
    configure(*gl, world.lights[i]);
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    source->setLight(gl.get());
    source->setReferenceFrame(osg::LightSource::RELATIVE_RF);  // positioned in W by root_
    source->setStateSetModes(*state, osg::StateAttribute::ON);
    root_->addChild(source.get());
    lights_.push_back(source);
  }

  robotBody_ = new osg::MatrixTransform;
  robotBody_->addChild(makeRobotBody(world.robot, materials).get());
  robotBody_->setNodeMask(kOperatorOnlyMask);
  root_->addChild(robotBody_.get());
  setRobotPose(world.robot.start);
}

void WorldScene::setLight(std::size_t index, const sim::Light& light) {
  if (index >= worldLightCount_)
    throw std::out_of_range("visnav render: no light " + std::to_string(index) + " (world has " +
                            std::to_string(worldLightCount_) + ")");
  if (index < lights_.size()) configure(*lights_[index]->getLight(), light);
}

void WorldScene::setRobotPose(const geometry::RobotPose& wMr) {
  robotBody_->setMatrix(toOsgMatrix(geometry::toIsometry(wMr)));
}

}  // namespace visnav::simosg
