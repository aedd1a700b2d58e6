#pragma once
// One offscreen camera: an OSG pre-render camera drawing the scene into a frame buffer object
// whose colour buffer is read back into an osg::Image (BGR8, GL's bottom-up row order) with a
// 24-bit depth buffer. It sits in a `slot` group the SceneViewer switches on per frame.
// Private to src/render; used on the render thread only.

#include <osg/Camera>
#include <osg/Group>
#include <osg/Image>
#include <osg/ref_ptr>

#include <opencv2/core/mat.hpp>

namespace visnav::simosg {

class FboCamera {
 public:
  /// A camera over `scene` that draws only nodes matching `cullMask`.
  FboCamera(osg::Node* scene, osg::Node::NodeMask cullMask);
  FboCamera(const FboCamera&) = delete;
  FboCamera& operator=(const FboCamera&) = delete;

  /// The group to put under the viewer's root (holds the current camera).
  osg::Group* slot() const { return slot_.get(); }
  /// Set the image size; the OSG camera and its FBO are re-created only when it changes.
  void setSize(int width, int height);
  /// Change which nodes are drawn (node_masks.h); kept across resizes.
  void setCullMask(osg::Node::NodeMask cullMask);
  /// Background colour (RGBA, 0..1; black by default); kept across resizes.
  void setClearColor(const osg::Vec4& colour);
  /// GL view and projection matrices (OSG row-vector convention).
  void setView(const osg::Matrixd& view, const osg::Matrixd& projection);
  /// The last rendered image, bottom row first, BGR8; a view of the camera's buffer valid until
  /// the next render or resize.
  cv::Mat bottomUpImage() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  osg::ref_ptr<osg::Node> scene_;
  osg::Node::NodeMask cullMask_;
  osg::Vec4 clearColour_{0, 0, 0, 1};
  osg::ref_ptr<osg::Group> slot_;
  osg::ref_ptr<osg::Camera> camera_;
  osg::ref_ptr<osg::Image> image_;
  int width_ = 0, height_ = 0;
};

}  // namespace visnav::simosg
