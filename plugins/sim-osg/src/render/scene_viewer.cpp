#include "scene_viewer.h"

namespace visnav::simosg {

SceneViewer::SceneViewer(osg::GraphicsContext* context)
    : viewer_(new osgViewer::Viewer), root_(new osg::Group) {
  viewer_->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
  viewer_->setReleaseContextAtEndOfFrameHint(false);
  viewer_->setLightingMode(osg::View::NO_LIGHT);  // the world's lights only, no head light
  viewer_->setKeyEventSetsDone(0);
  viewer_->setQuitEventSetsDone(false);
  osg::Camera* main = viewer_->getCamera();
  main->setGraphicsContext(context);
  main->setViewport(0, 0, 1, 1);
  main->setClearMask(0);
  main->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  viewer_->setSceneData(root_.get());
  if (!viewer_->isRealized()) viewer_->realize();  // GLX: the pbuffer is realized already
}

SceneViewer::~SceneViewer() {
  root_->removeChildren(0, root_->getNumChildren());
  viewer_ = nullptr;
}

void SceneViewer::add(FboCamera& camera) {
  root_->addChild(camera.slot());
}

void SceneViewer::render(std::initializer_list<FboCamera*> cameras) {
  renderRange(cameras);
}

void SceneViewer::frame() {
  // A fixed simulation time: nothing in the scene is animated, frames depend on state only.
  viewer_->frame(0.0);
}

}  // namespace visnav::simosg
