#include "fbo_camera.h"

#include <stdexcept>

namespace visnav::simosg {

FboCamera::FboCamera(osg::Node* scene, osg::Node::NodeMask cullMask)
    : scene_(scene), cullMask_(cullMask), slot_(new osg::Group) {
  slot_->setNodeMask(0);  // off until the viewer renders it
}

void FboCamera::setSize(int width, int height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("visnav render: image size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  if (camera_ && width == width_ && height == height_) return;
  width_ = width;
  height_ = height;

  image_ = new osg::Image;
  image_->allocateImage(width, height, 1, GL_BGR, GL_UNSIGNED_BYTE, 1);
  image_->setInternalTextureFormat(GL_RGB8);

  osg::ref_ptr<osg::Camera> camera = new osg::Camera;
  camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  camera->setRenderOrder(osg::Camera::PRE_RENDER);
  camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera->setViewport(0, 0, width, height);
  camera->setClearColor(clearColour_);
  camera->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // Each setter below also stops inheriting that setting from the parent camera.
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setCullingMode(osg::CullSettings::VIEW_FRUSTUM_CULLING);  // no small-feature culling
  camera->setCullMask(cullMask_);
  camera->attach(osg::Camera::COLOR_BUFFER, image_.get());
  camera->attach(osg::Camera::DEPTH_BUFFER, GL_DEPTH_COMPONENT24);
  camera->addChild(scene_.get());
  if (camera_) {
    camera->setViewMatrix(camera_->getViewMatrix());
    camera->setProjectionMatrix(camera_->getProjectionMatrix());
  }
  slot_->removeChildren(0, slot_->getNumChildren());
  slot_->addChild(camera.get());
  camera_ = camera;
}

void FboCamera::setCullMask(osg::Node::NodeMask cullMask) {
  cullMask_ = cullMask;
  if (camera_) camera_->setCullMask(cullMask);
}

void FboCamera::setClearColor(const osg::Vec4& colour) {
  clearColour_ = colour;
  if (camera_) camera_->setClearColor(colour);
}

void FboCamera::setView(const osg::Matrixd& view, const osg::Matrixd& projection) {
  camera_->setViewMatrix(view);
  camera_->setProjectionMatrix(projection);
}

cv::Mat FboCamera::bottomUpImage() const {
  return cv::Mat(image_->t(), image_->s(), CV_8UC3, image_->data(), image_->getRowStepInBytes());
}

}  // namespace visnav::simosg
