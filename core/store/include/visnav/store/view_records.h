#pragma once
// Plain records of views and their features (schema 2). The store does not interpret images or
// descriptors: images are encoded bytes (PNG/JPEG) and features are packed blobs, checked only
// for their length and CRC-32 (see feature_blob.h).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "visnav/store/feature_blob.h"

namespace visnav::store {

enum class CameraKind { Omni, Mono };
enum class ImageFormat { None, Png, Jpeg };

/// "omni", "mono" (views.camera).
std::string_view cameraKindName(CameraKind kind);
CameraKind cameraKindFromName(std::string_view text);
/// "none", "png", "jpeg" (views.image_format).
std::string_view imageFormatName(ImageFormat format);
ImageFormat imageFormatFromName(std::string_view text);

/// The camera's calibration when the view was taken, in pixels. `distortion` holds the model's
/// further coefficients (e.g. k1 k2 p1 p2 k3 for a pinhole, the mirror parameter for the
/// parabolic omni model), stored as a JSON array.
struct ViewIntrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  int width = 0;
  int height = 0;
  std::vector<double> distortion;
  bool operator==(const ViewIntrinsics&) const = default;
};

/// One reference view: of a node (nodeId) or of an object reference-view set (objectSetId),
/// exactly one of the two set.
struct ViewRecord {
  std::int64_t id = 0;
  std::int64_t nodeId = 0;
  std::int64_t objectSetId = 0;
  CameraKind camera = CameraKind::Omni;
  double pan = 0.0;   ///< pan-tilt unit at capture, radians
  double tilt = 0.0;  ///< radians
  ViewIntrinsics intrinsics;
  ImageFormat imageFormat = ImageFormat::None;
  std::vector<std::byte> image;  ///< encoded bytes; empty for ImageFormat::None or not loaded
  std::string createdAt;
  std::optional<FeatureBlob> features;
};

/// A set of reference views of an object, for Local and Global servoing. mapId 0: not tied to
/// a map.
struct ObjectSetRecord {
  std::int64_t id = 0;
  std::int64_t mapId = 0;
  std::string name;
  std::string createdAt;
};

/// The features of one view of a map, as loaded for localization.
struct ViewFeatures {
  std::int64_t viewId = 0;
  std::int64_t nodeId = 0;
  CameraKind camera = CameraKind::Omni;
  double pan = 0.0;
  double tilt = 0.0;
  FeatureBlob features;
};

}  // namespace visnav::store
