#pragma once
// The offscreen OpenGL context of the render thread, chosen at run time:
// EGL surfaceless (Mesa), then EGL device, then a GLX pbuffer when DISPLAY is set.
// Create, use and destroy it on one thread only. Private to src/render.

#include <osg/GraphicsContext>
#include <osg/ref_ptr>

#include <memory>
#include <string>

namespace visnav::simosg {

class GlContext {
 public:
  virtual ~GlContext() = default;
  /// The context OSG renders with (an embedded window for EGL, a pbuffer for GLX).
  virtual osg::GraphicsContext* graphicsContext() = 0;
  /// e.g. "EGL surfaceless (Mesa llvmpipe (LLVM 15.0.6, 256 bits))".
  const std::string& description() const { return description_; }

 protected:
  std::string description_;
};

/// Try the platforms in order (or only the one named by $VISNAV_GL_PLATFORM: "surfaceless",
/// "device" or "glx"), make the context current on the calling thread and log the choice to
/// stderr. Throws std::runtime_error listing why each platform failed.
std::unique_ptr<GlContext> createGlContext();

}  // namespace visnav::simosg
