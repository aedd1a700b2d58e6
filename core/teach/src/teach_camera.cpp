#include "visnav/teach/teach_camera.h"

namespace visnav::teach {

TeachCamera describeCamera(const hardware::Camera& camera) {
  TeachCamera c;
  c.name = camera.name();
  if (camera.kind() == hardware::CameraKind::Omnidirectional) {
    const auto m = camera.omniModel();
    c.kind = store::CameraKind::Omni;
    c.intrinsics = {m.h,
                    m.h,
                    m.centre(),
                    m.centre(),
                    m.size,
                    m.size,
                    {m.h, m.minElevationDeg, m.maxElevationDeg}};
    c.onPanTilt = false;
  } else {
    const auto k = camera.intrinsics();
    c.kind = store::CameraKind::Mono;
    c.intrinsics = {k.fx,
                    k.fy,
                    k.cx,
                    k.cy,
                    k.width,
                    k.height,
                    std::vector<double>(k.distortion.begin(), k.distortion.end())};
    c.onPanTilt = true;
  }
  return c;
}

}  // namespace visnav::teach
