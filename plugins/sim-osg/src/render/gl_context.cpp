#include "gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <osgViewer/GraphicsWindow>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace visnav::simosg {

namespace {

std::string glRendererName() {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return renderer ? renderer : "unknown renderer";
}

std::string eglErrorText(const std::string& what) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04x", unsigned(eglGetError()));
  return what + " failed (EGL error " + hex + ")";
}

/// An EGL context without any surface, made current on the calling thread; OSG sees it as an
/// embedded window whose makeCurrent does nothing.
class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, const std::string& platformName) : display_(display) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor))
      throw std::runtime_error(eglErrorText("eglInitialize"));
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(eglErrorText("eglBindAPI(OpenGL)"));
    const char* queried = eglQueryString(display_, EGL_EXTENSIONS);
    const std::string extensions = queried ? queried : "";
    if (extensions.find("EGL_KHR_surfaceless_context") == std::string::npos)
      throw std::runtime_error("EGL_KHR_surfaceless_context missing");
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (extensions.find("EGL_KHR_no_config_context") == std::string::npos &&
        extensions.find("EGL_MESA_configless_context") == std::string::npos) {
      const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (!eglChooseConfig(display_, wanted, &config, 1, &count) || count < 1)
        throw std::runtime_error(eglErrorText("eglChooseConfig(OpenGL)"));
    }
    // OSG 3.6 is a classic GL 2 build: it needs a compatibility profile.
    const EGLint compatibility[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    3,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    2,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                    EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, compatibility);
    if (context_ == EGL_NO_CONTEXT)  // a driver without 3.2 compatibility: its default context
      context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) throw std::runtime_error(eglErrorText("eglCreateContext"));
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      const std::string error = eglErrorText("eglMakeCurrent(surfaceless)");
      eglDestroyContext(display_, context_);
      throw std::runtime_error(error);
    }
    window_ = new osgViewer::GraphicsWindowEmbedded(0, 0, 1, 1);
    description_ = platformName + " (" + glRendererName() + ")";
  }

  ~EglContext() override {
    window_ = nullptr;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    // No eglTerminate: EGL hands every caller of a platform the same display, so terminating
    // it would break the context of another render service still alive in this process.
    eglReleaseThread();
  }

  osg::GraphicsContext* graphicsContext() override { return window_.get(); }

 private:
  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
  osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window_;
};

// The destructor of EglContext does not run when its constructor throws: release here.
std::unique_ptr<GlContext> makeEglContext(EGLDisplay display, const std::string& name) {
  try {
    return std::make_unique<EglContext>(display, name);
  } catch (...) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    throw;  // the display stays initialised (shared, see ~EglContext)
  }
}

PFNEGLGETPLATFORMDISPLAYEXTPROC platformDisplayFunction() {
  auto f = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!f) throw std::runtime_error("eglGetPlatformDisplayEXT not available");
  return f;
}

std::unique_ptr<GlContext> createSurfacelessContext() {
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!clientExtensions ||
      std::string(clientExtensions).find("EGL_MESA_platform_surfaceless") == std::string::npos)
    throw std::runtime_error("EGL_MESA_platform_surfaceless missing");
  EGLDisplay display =
      platformDisplayFunction()(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) throw std::runtime_error(eglErrorText("surfaceless display"));
  return makeEglContext(display, "EGL surfaceless");
}

std::unique_ptr<GlContext> createDeviceContext() {
  auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (!queryDevices) throw std::runtime_error("eglQueryDevicesEXT not available");
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (!queryDevices(16, devices, &count) || count < 1)
    throw std::runtime_error("no EGL device found");
  std::string errors;
  for (EGLint i = 0; i < count; ++i) {
    EGLDisplay display = platformDisplayFunction()(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (display == EGL_NO_DISPLAY) continue;
    try {
      return makeEglContext(display, "EGL device " + std::to_string(i));
    } catch (const std::exception& e) {
      errors += std::string(errors.empty() ? "" : "; ") + e.what();
    }
  }
  throw std::runtime_error("no usable EGL device: " + errors);
}

/// OSG's own GLX pbuffer (needs an X server).
class GlxPbufferContext final : public GlContext {
 public:
  GlxPbufferContext() {
    if (!std::getenv("DISPLAY")) throw std::runtime_error("DISPLAY not set");
    osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
    traits->readDISPLAY();  // otherwise OSG ignores $DISPLAY and opens :0.0
    traits->x = 0;
    traits->y = 0;
    traits->width = 1;
    traits->height = 1;
    traits->pbuffer = true;
    traits->doubleBuffer = false;
    traits->depth = 24;
    context_ = osg::GraphicsContext::createGraphicsContext(traits.get());
    if (!context_ || !context_->realize() || !context_->makeCurrent())
      throw std::runtime_error("cannot create a GLX pbuffer on " + traits->displayName());
    description_ = "GLX pbuffer (" + glRendererName() + ")";
  }
  ~GlxPbufferContext() override {
    if (context_) {
      context_->releaseContext();
      context_->close();
    }
  }
  osg::GraphicsContext* graphicsContext() override { return context_.get(); }

 private:
  osg::ref_ptr<osg::GraphicsContext> context_;
};

}  // namespace

std::unique_ptr<GlContext> createGlContext() {
  using Factory = std::function<std::unique_ptr<GlContext>()>;
  const std::vector<std::pair<std::string, Factory>> platforms = {
      {"surfaceless", createSurfacelessContext},
      {"device", createDeviceContext},
      {"glx", [] { return std::make_unique<GlxPbufferContext>(); }}};
  const char* forced = std::getenv("VISNAV_GL_PLATFORM");
  std::string errors;
  for (const auto& [name, create] : platforms) {
    if (forced && *forced && name != forced) continue;
    try {
      std::unique_ptr<GlContext> context = create();
      std::cerr << "visnav render: using " << context->description() << "\n";
      return context;
    } catch (const std::exception& e) {
      errors += "\n  " + name + ": " + e.what();
    }
  }
  throw std::runtime_error("visnav render: no offscreen OpenGL platform works" +
                           (errors.empty() ? " (VISNAV_GL_PLATFORM names none)" : ":" + errors));
}

}  // namespace visnav::simosg
