#include "scene_view_renderer.h"

#include <osg/BlendColor>
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Light>
#include <osg/LightSource>
#include <osg/LineStipple>
#include <osg/LineWidth>

#include <opencv2/core.hpp>

#include "frames.h"
#include "frustum_geometry.h"
#include "node_masks.h"
#include "pinhole_projection.h"
#include "world_scene.h"

namespace visnav::simosg {

namespace {

const osg::Vec4 kSkyColour(0.36f, 0.45f, 0.58f, 1.0f);     // slate blue, unlike any wall
const osg::Vec4 kPanTiltColour(1.0f, 0.78f, 0.05f, 1.0f);  // amber
const osg::Vec4 kOmniColour(0.1f, 0.95f, 0.95f, 1.0f);     // cyan
constexpr float kHiddenAlpha = 0.35f;                      // lines behind walls: faint
constexpr float kHeadLightIntensity = 0.25f;
/// The omni field is drawn on a sphere of this fraction of SceneViewOptions::frustumDepth.
constexpr double kOmniRadiusPerDepth = 0.5;

/// A GL_LINES geometry of n vertices (updated in place), one colour, no display list.
osg::ref_ptr<osg::Geometry> makeLines(int n, const osg::Vec4& colour) {
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setDataVariance(osg::Object::DYNAMIC);
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  g->setVertexArray(new osg::Vec3Array(n));
  osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array(1);
  (*colours)[0] = colour;
  g->setColorArray(colours.get(), osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 0));  // count set once there are poses
  return g;
}

void setLines(osg::Geometry& g, const LineVertices& lines) {
  auto* vertices = static_cast<osg::Vec3Array*>(g.getVertexArray());
  for (std::size_t i = 0; i < lines.size() && i < vertices->size(); ++i)
    (*vertices)[i] = vec(lines[i]);
  vertices->dirty();
  static_cast<osg::DrawArrays*>(g.getPrimitiveSet(0))
      ->setCount(int(std::min(lines.size(), vertices->size())));
  g.dirtyBound();
}

/// Unlit lines drawn after the opaque world, without writing depth. Visible pass: depth-tested,
/// opaque. Hidden pass: not depth-tested, dashed, blended at kHiddenAlpha, so what a wall hides
/// still shows, faintly.
osg::ref_ptr<osg::Geode> linePass(bool hidden, osg::Geometry* a, osg::Geometry* b) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(a);
  geode->addDrawable(b);
  osg::StateSet* s = geode->getOrCreateStateSet();
  const auto on = osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE;
  const auto off = osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE;
  s->setMode(GL_LIGHTING, off);
  s->setTextureMode(0, GL_TEXTURE_2D, off);
  s->setAttributeAndModes(new osg::LineWidth(hidden ? 1.5f : 3.0f), on);
  s->setAttributeAndModes(new osg::Depth(osg::Depth::LEQUAL, 0.0, 1.0, false), on);
  s->setRenderBinDetails(hidden ? 11 : 10, "RenderBin");
  if (hidden) {
    s->setMode(GL_DEPTH_TEST, off);
    s->setAttributeAndModes(new osg::LineStipple(2, 0x3333), on);
    s->setAttributeAndModes(new osg::BlendColor(osg::Vec4(1, 1, 1, kHiddenAlpha)), on);
    s->setAttributeAndModes(new osg::BlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA), on);
  }
  return geode;
}

}  // namespace

SceneViewRenderer::SceneViewRenderer(SceneViewer& viewer, osg::Node* worldRoot,
                                     const sim::World& world)
    : viewer_(viewer),
      ceilingHeight_(world.ceilingHeight),
      omniHeight_(world.robot.omniHeight),
      omniModel_(world.robot.omni),
      robot_(world.robot.start),
      scene_(new osg::Group),
      overlay_(new osg::MatrixTransform),
      panTilt_(makeLines(kPanTiltFrustumVertices, kPanTiltColour)),
      omni_(makeLines(kOmniFieldVertices, kOmniColour)),
      camera_(scene_.get(), kSceneViewWorldMask) {
  scene_->addChild(worldRoot);
  overlay_->setMatrix(toOsgMatrix(osgFromWorld()));
  overlay_->setNodeMask(kFrustaMask);
  overlay_->addChild(linePass(false, panTilt_.get(), omni_.get()).get());
  overlay_->addChild(linePass(true, panTilt_.get(), omni_.get()).get());
  scene_->addChild(overlay_.get());

  // Head light: at the eye (ABSOLUTE_RF: eye coordinates), in a GL light the world leaves free.
  const std::size_t used = std::min(world.lights.size(), kMaxLights);
  if (used < kMaxLights) {
    osg::ref_ptr<osg::Light> light = new osg::Light(int(used));
    light->setPosition(osg::Vec4(0, 0, 0, 1));
    light->setAmbient(osg::Vec4(0, 0, 0, 1));
    light->setDiffuse(osg::Vec4(kHeadLightIntensity, kHeadLightIntensity, kHeadLightIntensity, 1));
    light->setSpecular(osg::Vec4(0, 0, 0, 1));
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    source->setLight(light.get());
    source->setReferenceFrame(osg::LightSource::ABSOLUTE_RF);
    source->setStateSetModes(*scene_->getOrCreateStateSet(), osg::StateAttribute::ON);
    scene_->addChild(source.get());
  }

  camera_.setClearColor(kSkyColour);
  viewer_.add(camera_);
}

void SceneViewRenderer::setPanTiltCamera(const Eigen::Isometry3d& wMc,
                                         const geometry::CameraIntrinsics& k) {
  wMc_ = wMc;
  k_ = k;
  linesDirty_ = true;
}

void SceneViewRenderer::setRobotPose(const geometry::RobotPose& wMr) {
  robot_ = wMr;
  linesDirty_ = true;
}

void SceneViewRenderer::updateLines(double depth) {
  if (!linesDirty_ && depth == linesDepth_) return;
  if (wMc_)
    setLines(*panTilt_, panTiltFrustumLines(*wMc_, k_, depth));
  else
    setLines(*panTilt_, {});
  Eigen::Isometry3d wMo = geometry::toIsometry(robot_);
  wMo.translate(Eigen::Vector3d(0, omniHeight_, 0));
  setLines(*omni_, omniFieldLines(wMo, omniModel_, kOmniRadiusPerDepth * depth));
  linesDirty_ = false;
  linesDepth_ = depth;
}

cv::Mat SceneViewRenderer::render(const Eigen::Isometry3d& wMv,
                                  const geometry::CameraIntrinsics& view,
                                  const sim::SceneViewOptions& options) {
  if (!(view.fx > 0 && view.fy > 0))
    throw std::invalid_argument("visnav render: 3D view needs positive focal lengths");
  if (options.showFrusta) updateLines(std::max(options.frustumDepth, 0.01));
  osg::Node::NodeMask mask = kSceneViewWorldMask;
  if (options.showRobot) mask |= kRobotBodyMask;
  if (options.showFrusta) mask |= kFrustaMask;
  if (wMv.translation().y() <= ceilingHeight_) mask |= kCeilingMask;  // above it: floor plan
  camera_.setSize(view.width, view.height);
  camera_.setCullMask(mask);
  camera_.setView(viewMatrix(wMv), pinholeProjection(view, kSceneViewNear_m, kSceneViewFar_m));
  viewer_.render({&camera_});
  cv::Mat image;
  cv::flip(camera_.bottomUpImage(), image, 0);  // GL's rows are bottom-up
  return image;
}

}  // namespace visnav::simosg
