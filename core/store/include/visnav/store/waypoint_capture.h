#pragma once
// One taught waypoint as the engine hands it to the CaptureWriter: the node, its views (images
// either already encoded or as raw pixels, which the writer thread encodes to PNG) with their
// features, and optionally the edge from the previous node. Committed as one transaction: the
// waypoint exists completely or not at all.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "visnav/store/map_records.h"
#include "visnav/store/view_records.h"

namespace visnav::store {

/// Layout of a raw image's pixels: 8 bits per channel, rows tightly packed, top row first.
enum class PixelFormat { Gray8, Bgr8, Rgb8 };

/// Pixels the writer thread encodes to PNG (lossless), so the engine never spends the
/// 10-20 ms of encoding. pixels.size() must be width * height * channels.
struct RawImage {
  int width = 0;
  int height = 0;
  PixelFormat format = PixelFormat::Bgr8;
  std::vector<std::byte> pixels;
};

/// Bytes already encoded (PNG or JPEG), stored as they are after a signature check.
struct EncodedImage {
  ImageFormat format = ImageFormat::Png;
  std::vector<std::byte> bytes;
};

/// A view's image as captured: none, encoded bytes, or raw pixels for the writer to encode.
using ViewImage = std::variant<std::monostate, EncodedImage, RawImage>;

struct CapturedView {
  CameraKind camera = CameraKind::Omni;
  double pan = 0.0;
  double tilt = 0.0;
  ViewIntrinsics intrinsics;
  ViewImage image;
  std::optional<FeatureBlob> features;
};

struct EdgeFromPrevious {
  /// fromNode value meaning "the node of the last capture this writer committed" (a refused
  /// capture leaves none, so the edge starts at the last saved waypoint): the engine may
  /// capture again before the previous capture's future has resolved.
  static constexpr std::int64_t kPreviousCapture = -1;

  std::int64_t fromNode = kPreviousCapture;
  EdgeType type = EdgeType::Corridor;
  std::vector<std::string> behaviours;
  FailurePolicy failurePolicy;
  double cost = 1.0;
};

struct WaypointCapture {
  std::int64_t mapId = 0;
  NodeType type = NodeType::Corridor;
  std::string name;
  OdometryPose pose;
  std::vector<CapturedView> views;
  std::optional<EdgeFromPrevious> edgeFromPrevious;
};

enum class CaptureStatus {
  Committed,       ///< the whole waypoint is in the database
  QueueFull,       ///< refused at once: the writer is behind (see CaptureWriter)
  WriterStopped,   ///< refused at once: the writer was stopped
  InvalidCapture,  ///< nothing written: a field is wrong (error says which)
  DiskFull,        ///< nothing written: no space left for the database
  ReadOnly,        ///< nothing written: the database cannot be written
  DatabaseError,   ///< nothing written: another SQLite or I/O failure (error has details)
};

struct CaptureResult {
  CaptureStatus status = CaptureStatus::DatabaseError;
  std::int64_t nodeId = 0;
  std::vector<std::int64_t> viewIds;  ///< in the order of WaypointCapture::views
  std::int64_t edgeId = 0;            ///< 0 without edgeFromPrevious
  std::string error;                  ///< empty when committed
  double queuedMs = 0.0;              ///< submit -> the writer took it
  double encodeMs = 0.0;              ///< PNG encoding of raw images
  double commitMs = 0.0;              ///< BEGIN IMMEDIATE ... COMMIT (fsync included)
  bool ok() const { return status == CaptureStatus::Committed; }
};

/// "committed", "queue full", ... for messages.
std::string_view captureStatusName(CaptureStatus status);

}  // namespace visnav::store
