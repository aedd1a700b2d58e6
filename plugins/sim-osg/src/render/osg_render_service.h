#pragma once
// Factory of the OpenSceneGraph render service (implements core/sim RenderBackend).
// Only this header is public to the plugin; OSG and EGL headers stay inside src/render.

#include <memory>

#include "visnav/sim/render_backend.h"
#include "visnav/sim/world.h"

namespace visnav::simosg {

/// Build the scene of `world` on a new render thread with an offscreen GL context (EGL
/// surfaceless, then EGL device, then GLX pbuffer when DISPLAY is set). Throws
/// std::runtime_error naming what failed (no GL platform, a texture that cannot be read).
std::unique_ptr<sim::RenderBackend> createOsgRenderService(const sim::World& world);

}  // namespace visnav::simosg
