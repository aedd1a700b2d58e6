#pragma once
// The image circle of an omnidirectional camera: where the mirror's disc is in the camera
// image (centre, radius), estimated from the bright/dark boundary of the disc in one or more
// images (docs/calibration.md). The outer rim of the disc is the mirror's highest elevation, so
// the radius gives the mirror parameter h (eq. 2.8).

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <stdexcept>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::calibration {

/// An image that holds no usable mirror disc, or bad input; the message says which and why.
class ImageCircleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ImageCircleSettings {
  double inlierThresholdPx = 1.5;  ///< RANSAC: distance of an edge point from the circle
  int ransacIterations = 400;
  std::uint32_t seed = 1;
  /// Refusal: fewer inliers than this fraction of the disc's boundary points (a blob that
  /// is not a disc), fewer 10-degree sectors of the circle (inside the image) holding inliers
  /// (a short arc), a smaller brightness step across the rim (no dark surround) or a radius
  /// below this fraction of the shorter image side.
  double minInlierFraction = 0.5;
  double minSectorCoverage = 0.7;
  double minRimContrast = 25.0;  ///< grey levels, mean inside minus mean outside the rim
  double minRadiusFraction = 0.15;
};

struct ImageCircle {
  double cx = 0, cy = 0, radius = 0;  ///< pixels, OpenCV convention (pixel centres integer)
  int edgePoints = 0;                 ///< boundary points of the disc (off the image border)
  int inliers = 0;
  double rmsPx = 0;           ///< RMS distance of the inliers from the circle
  double sectorCoverage = 0;  ///< fraction of the in-image 10-degree sectors holding inliers
  double rimContrast = 0;     ///< grey levels
  int width = 0, height = 0;  ///< image size
};

/// The circle from images of one camera (BGR8 or 8-bit grey, all the same size), combined by
/// their per-pixel maximum, so a scene that is dark near the rim in one image is filled by
/// another. Edge points: the outer contour of the largest region brighter than the surround (the
/// level of the image corners, plus 20 grey levels or 4 sigma of their noise);
/// points on the image border are dropped (a disc clipped by the frame). Circle: RANSAC over
/// three-point circles, then an algebraic fit (Kasa) and a geometric least-squares refinement
/// on the inliers. Throws ImageCircleError when the images hold no disc.
ImageCircle estimateImageCircle(const std::vector<cv::Mat>& images,
                                const ImageCircleSettings& settings = {});

/// The omni camera's `mirror` settings for this circle (docs/hardware.md): h from the rim
/// radius at maxElevationDeg, r = h tan((90 deg + e) / 2) (eq. 2.8); size = the image side.
/// The elevations are kept from `nominal`. Throws ImageCircleError when the image is not
/// square or the circle is more than maxCentreOffsetPx from the image centre, which the model
/// (centre fixed at (size - 1) / 2) cannot represent; the message gives the offset.
geometry::ParabolicOmniModel mirrorModel(const ImageCircle& circle,
                                         const geometry::ParabolicOmniModel& nominal,
                                         double maxCentreOffsetPx = 1.0);

}  // namespace visnav::calibration
