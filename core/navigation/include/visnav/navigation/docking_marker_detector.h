#pragma once
// Finds the docking station's four round markers (docking_template.h) in the pan-tilt camera
// image and puts them in template order, for the Jacobian homing controller (a) of sec. 4.4.1.
//
//  1. candidates: dark, filled, elliptical blobs whose surrounding ring is bright (the markers
//     are black discs on the station's light front face); centres are grey-weighted (sub-pixel);
//  2. ordering: every 4-subset of the best candidates is moved onto the vertical virtual camera
//     plane (eq. 4.3-4.6, using the pan-tilt joints), split into the upper and the lower pair
//     and sorted left to right;
//  3. verification: the ordered subset must fit the metric template under a rigid pose
//     (planar PnP: 8 measurements, 6 unknowns, so the fit can fail), stand upright, face the
//     camera and have marker sizes that agree with the pose. The best fitting subset wins.
// A miss is not an exception: the result says why nothing was found.

#include <array>
#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/navigation/docking_template.h"

namespace cv {
class Mat;
}

namespace visnav::navigation {

struct DockingMarkerSettings {
  int maxMarkerGrey = 90;     ///< a marker pixel is darker than this (0..255)
  double minContrast = 50.0;  ///< ring mean minus blob mean, grey levels
  double minRadiusPx = 2.5;   ///< equivalent-area radius of a blob
  double maxRadiusPx = 90.0;
  double minFill = 0.80;           ///< blob area / area of its fitted ellipse
  double maxElongation = 4.0;      ///< major / minor axis of the ellipse
  int maxCandidates = 10;          ///< best blobs tried in 4-subsets (C(10,4) = 210 fits)
  double maxReprojectionPx = 2.0;  ///< RMS of the template fit
  double maxTiltDeg = 25.0;        ///< template's up axis away from the vertical
  double maxSizeRatio = 1.8;       ///< measured vs expected marker radius, either way
  std::string validate() const;
};

/// One dark round blob.
struct MarkerBlob {
  double u = 0.0, v = 0.0;  ///< sub-pixel centre
  double radiusPx = 0.0;    ///< equivalent-area radius
  double contrast = 0.0;    ///< grey levels
};

struct DockingMarkerDetection {
  bool found = false;
  /// Pixels of the markers in template order (valid when found).
  std::array<PlanePoint, 4> pixels{};
  /// The same on the vertical virtual camera plane (normalised).
  std::array<PlanePoint, 4> virtualPoints{};
  double reprojectionPx = 0.0;  ///< RMS of the template fit
  double distance = 0.0;        ///< m, camera to the template centre (from the fit)
  std::vector<MarkerBlob> candidates;
  std::string reason;  ///< why nothing was found, or what was found
};

class DockingMarkerDetector {
 public:
  /// Throws std::invalid_argument for an invalid template or settings.
  DockingMarkerDetector(DockingTemplate tmpl, geometry::CameraIntrinsics camera,
                        DockingMarkerSettings settings = {});

  /// `image` BGR8 or grey, the camera's size; pan, tilt: the joints when it was taken (rad).
  DockingMarkerDetection detect(const cv::Mat& image, double pan, double tilt) const;

  const DockingTemplate& dockingTemplate() const { return template_; }
  const geometry::CameraIntrinsics& camera() const { return camera_; }
  const DockingMarkerSettings& settings() const { return settings_; }

 private:
  DockingTemplate template_;
  geometry::CameraIntrinsics camera_;
  DockingMarkerSettings settings_;
};

}  // namespace visnav::navigation
