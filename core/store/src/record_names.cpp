// The spellings the schema stores for the records' enums (CHECK constraints in migrations.cpp).

#include <array>
#include <string>
#include <utility>

#include "visnav/store/map_records.h"
#include "visnav/store/mission_records.h"
#include "visnav/store/store_error.h"
#include "visnav/store/view_records.h"
#include "visnav/store/waypoint_capture.h"

namespace visnav::store {
namespace {

template <typename Enum, std::size_t N>
std::string_view nameOf(const std::array<std::pair<Enum, std::string_view>, N>& table, Enum value) {
  for (const auto& [e, name] : table)
    if (e == value) return name;
  return table[0].second;
}

template <typename Enum, std::size_t N>
Enum valueOf(const std::array<std::pair<Enum, std::string_view>, N>& table, std::string_view text,
             std::string_view what) {
  std::string accepted;
  for (const auto& [e, name] : table) {
    if (name == text) return e;
    accepted += (accepted.empty() ? "" : ", ") + std::string(name);
  }
  throw StoreError("VisNav store: unknown " + std::string(what) + " \"" + std::string(text) +
                   "\" (expected one of " + accepted + ")");
}

constexpr std::array<std::pair<NodeType, std::string_view>, 3> kNodeTypes{
    {{NodeType::Room, "room"}, {NodeType::Door, "door"}, {NodeType::Corridor, "corridor"}}};
constexpr std::array<std::pair<EdgeType, std::string_view>, 3> kEdgeTypes{{
    {EdgeType::Corridor, "corridor"},
    {EdgeType::Door, "door"},
    {EdgeType::OpenSpace, "open_space"},
}};
constexpr std::array<std::pair<CameraKind, std::string_view>, 2> kCameras{
    {{CameraKind::Omni, "omni"}, {CameraKind::Mono, "mono"}}};
constexpr std::array<std::pair<ImageFormat, std::string_view>, 3> kFormats{
    {{ImageFormat::None, "none"}, {ImageFormat::Png, "png"}, {ImageFormat::Jpeg, "jpeg"}}};
constexpr std::array<std::pair<MissionOutcome, std::string_view>, 3> kOutcomes{{
    {MissionOutcome::Succeeded, "succeeded"},
    {MissionOutcome::Failed, "failed"},
    {MissionOutcome::Aborted, "aborted"},
}};
constexpr std::array<std::pair<CaptureStatus, std::string_view>, 7> kStatuses{{
    {CaptureStatus::Committed, "committed"},
    {CaptureStatus::QueueFull, "queue full"},
    {CaptureStatus::WriterStopped, "writer stopped"},
    {CaptureStatus::InvalidCapture, "invalid capture"},
    {CaptureStatus::DiskFull, "disk full"},
    {CaptureStatus::ReadOnly, "read-only database"},
    {CaptureStatus::DatabaseError, "database error"},
}};

}  // namespace

std::string_view nodeTypeName(NodeType type) {
  return nameOf(kNodeTypes, type);
}
NodeType nodeTypeFromName(std::string_view text) {
  return valueOf(kNodeTypes, text, "node type");
}
std::string_view edgeTypeName(EdgeType type) {
  return nameOf(kEdgeTypes, type);
}
EdgeType edgeTypeFromName(std::string_view text) {
  return valueOf(kEdgeTypes, text, "edge type");
}
std::string_view cameraKindName(CameraKind kind) {
  return nameOf(kCameras, kind);
}
CameraKind cameraKindFromName(std::string_view text) {
  return valueOf(kCameras, text, "camera kind");
}
std::string_view imageFormatName(ImageFormat format) {
  return nameOf(kFormats, format);
}
ImageFormat imageFormatFromName(std::string_view text) {
  return valueOf(kFormats, text, "image format");
}
std::string_view missionOutcomeName(MissionOutcome outcome) {
  return nameOf(kOutcomes, outcome);
}
MissionOutcome missionOutcomeFromName(std::string_view text) {
  return valueOf(kOutcomes, text, "mission outcome");
}
std::string_view captureStatusName(CaptureStatus status) {
  return nameOf(kStatuses, status);
}

}  // namespace visnav::store
