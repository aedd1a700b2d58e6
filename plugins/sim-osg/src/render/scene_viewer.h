#pragma once
// The single-threaded osgViewer that draws the FBO cameras of the render service with the
// render thread's GL context. Its own main camera draws nothing: each frame renders only the
// FBO cameras asked for. Private to src/render; used on the render thread only.

#include <osg/GraphicsContext>
#include <osg/Group>
#include <osg/ref_ptr>
#include <osgViewer/Viewer>

#include <initializer_list>

#include "fbo_camera.h"

namespace visnav::simosg {

class SceneViewer {
 public:
  explicit SceneViewer(osg::GraphicsContext* context);
  ~SceneViewer();

  /// Make `camera` renderable by this viewer (keep it alive as long as the viewer).
  void add(FboCamera& camera);
  /// Draw one frame with exactly these cameras; their images are read back on return.
  void render(std::initializer_list<FboCamera*> cameras);
  template <class Range>
  void renderRange(const Range& cameras);

 private:
  void frame();

  osg::ref_ptr<osgViewer::Viewer> viewer_;
  osg::ref_ptr<osg::Group> root_;
};

template <class Range>
void SceneViewer::renderRange(const Range& cameras) {
  for (auto& c : cameras) c->slot()->setNodeMask(~0u);
  frame();
  for (auto& c : cameras) c->slot()->setNodeMask(0);
}

}  // namespace visnav::simosg
