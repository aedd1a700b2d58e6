#include "visnav/vision/omni_perspective_view.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "visnav/geometry/omni_projection.h"
#include "visnav/vision/image_check.h"
#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

PerspectiveViewSpec frontalViewSpec() {
  return {"frontal", 0.0, 0.0, 75.0, {200, 90}};
}
PerspectiveViewSpec leftPeripheralViewSpec() {
  return {"left", 75.0, 0.0, 75.0, {200, 90}};
}
PerspectiveViewSpec rightPeripheralViewSpec() {
  return {"right", -75.0, 0.0, 75.0, {200, 90}};
}

OmniPerspectiveView::OmniPerspectiveView(const geometry::ParabolicOmniModel& model,
                                         PerspectiveViewSpec spec)
    : spec_(std::move(spec)), model_(model) {
  if (spec_.size.width < 2 || spec_.size.height < 2 || !(spec_.horizontalOpeningDeg > 0) ||
      !(spec_.horizontalOpeningDeg < 170))
    throw VisionError("OmniPerspectiveView '" + spec_.name +
                      "': size must be >= 2x2 and the opening in (0, 170) deg");
  k_.width = spec_.size.width;
  k_.height = spec_.size.height;
  k_.fx = k_.fy = 0.5 * spec_.size.width / std::tan(0.5 * spec_.horizontalOpeningDeg * kDeg);
  k_.cx = 0.5 * (spec_.size.width - 1);
  k_.cy = 0.5 * (spec_.size.height - 1);
  // V's axes in O: forward = the viewing direction, right = forward x up... (x right, y down).
  const double a = spec_.azimuthDeg * kDeg, e = spec_.elevationDeg * kDeg;
  const Eigen::Vector3d z = geometry::omniRay({a, e});
  const Eigen::Vector3d x = Eigen::Vector3d(-std::cos(a), 0.0, std::sin(a));  // right
  const Eigen::Vector3d y = z.cross(x);                                       // down
  oRv_.col(0) = x;
  oRv_.col(1) = y;
  oRv_.col(2) = z;

  cv::Mat mx(spec_.size, CV_32F), my(spec_.size, CV_32F);
  for (int v = 0; v < spec_.size.height; ++v) {
    for (int u = 0; u < spec_.size.width; ++u) {
      const Eigen::Vector3d ray_v((u - k_.cx) / k_.fx, (v - k_.cy) / k_.fy, 1.0);
      const auto p = geometry::projectOmni(model_, oRv_ * ray_v);
      mx.at<float>(v, u) = p ? float(p->x()) : -1.f;
      my.at<float>(v, u) = p ? float(p->y()) : -1.f;
    }
  }
  cv::convertMaps(mx, my, mapA_, mapB_, CV_16SC2);
}

cv::Mat OmniPerspectiveView::reconstruct(const cv::Mat& omni) const {
  requireImage("OmniPerspectiveView::reconstruct", omni, {model_.size, model_.size});
  cv::Mat out;
  cv::remap(omni, out, mapA_, mapB_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

OmniPerspectiveViews::OmniPerspectiveViews(const geometry::ParabolicOmniModel& model)
    : OmniPerspectiveViews(model, frontalViewSpec(), leftPeripheralViewSpec(),
                           rightPeripheralViewSpec()) {}

OmniPerspectiveViews::OmniPerspectiveViews(const geometry::ParabolicOmniModel& model,
                                           PerspectiveViewSpec frontal, PerspectiveViewSpec left,
                                           PerspectiveViewSpec right)
    : frontal_(model, std::move(frontal)),
      left_(model, std::move(left)),
      right_(model, std::move(right)) {}

OmniPerspectiveViews::Images OmniPerspectiveViews::reconstruct(const cv::Mat& omni) const {
  return {frontal_.reconstruct(omni), left_.reconstruct(omni), right_.reconstruct(omni)};
}

}  // namespace visnav::vision
