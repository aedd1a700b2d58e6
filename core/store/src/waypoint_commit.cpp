// commitWaypoint: one capture as one transaction (node + views + features + edge, or nothing).

#include <chrono>

#include "image_codec.h"
#include "sqlite_util.h"
#include "visnav/store/capture_writer.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/view_repository.h"

namespace visnav::store {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

CaptureResult refused(CaptureStatus status, std::string error) {
  CaptureResult r;
  r.status = status;
  r.error = std::move(error);
  return r;
}

/// Turns the view's image into encoded bytes (PNG for raw pixels); an error text or nullopt.
std::optional<std::string> encodeView(CapturedView& in, ViewRecord& out) {
  if (auto* raw = std::get_if<RawImage>(&in.image)) {
    if (auto problem = detail::rawImageProblem(*raw)) return problem;
    out.imageFormat = ImageFormat::Png;
    out.image = detail::encodePng(*raw);
  } else if (auto* encoded = std::get_if<EncodedImage>(&in.image)) {
    if (auto problem = detail::imageProblem(encoded->format, encoded->bytes)) return problem;
    out.imageFormat = encoded->format;
    out.image = std::move(encoded->bytes);
  }
  return std::nullopt;
}

CaptureStatus classify(const StoreError& e) {
  switch (e.sqliteCode() & 0xff) {
    case SQLITE_FULL:
      return CaptureStatus::DiskFull;
    case SQLITE_READONLY:
    case SQLITE_PERM:
    case SQLITE_CANTOPEN:
      return CaptureStatus::ReadOnly;
    case SQLITE_CONSTRAINT:
    case SQLITE_MISMATCH:
      return CaptureStatus::InvalidCapture;
    case 0:
      return CaptureStatus::InvalidCapture;  // our own checks (unknown map, bad field, ...)
    default:
      return CaptureStatus::DatabaseError;
  }
}

std::string advice(CaptureStatus status, const std::string& file) {
  switch (status) {
    case CaptureStatus::DiskFull:
      return "the disk holding " + file +
             " is full: the waypoint was not saved (nothing of it "
             "was written); free some space and capture it again";
    case CaptureStatus::ReadOnly:
      return "the database " + file +
             " cannot be written (read-only file, folder or file "
             "system): the waypoint was not saved; fix the permissions or choose another "
             "database";
    default:
      return "the waypoint was not saved (nothing of it was written)";
  }
}

}  // namespace

CaptureResult commitWaypoint(Database& db, WaypointCapture capture, std::int64_t previousNode) {
  const std::string file = db.path().string();
  const std::string node = "waypoint \"" + capture.name + "\"";
  if (capture.mapId <= 0) return refused(CaptureStatus::InvalidCapture, node + ": no map given");
  if (capture.views.empty())
    return refused(CaptureStatus::InvalidCapture, node + ": a waypoint needs at least one view");

  CaptureResult result;
  std::vector<ViewRecord> views(capture.views.size());
  try {
    const auto encodeStart = Clock::now();
    for (std::size_t i = 0; i < views.size(); ++i) {
      CapturedView& in = capture.views[i];
      ViewRecord& v = views[i];
      const std::string where = node + ", view " + std::to_string(i + 1) + ": ";
      if (auto problem = encodeView(in, v))
        return refused(CaptureStatus::InvalidCapture, where + *problem);
      if (in.features) {
        if (auto problem = in.features->lengthProblem())
          return refused(CaptureStatus::InvalidCapture, where + "features: " + *problem);
      }
      v.camera = in.camera;
      v.pan = in.pan;
      v.tilt = in.tilt;
      v.intrinsics = std::move(in.intrinsics);
      v.features = std::move(in.features);
    }
    result.encodeMs = msSince(encodeStart);
  } catch (const std::exception& e) {
    return refused(CaptureStatus::InvalidCapture, node + ": " + e.what());
  }

  std::optional<EdgeRecord> edge;
  if (capture.edgeFromPrevious) {
    auto& e = *capture.edgeFromPrevious;
    const auto from = e.fromNode == EdgeFromPrevious::kPreviousCapture ? previousNode : e.fromNode;
    if (from <= 0) {
      return refused(CaptureStatus::InvalidCapture,
                     node +
                         ": the edge from the previous waypoint cannot be made: the previous "
                         "capture was not saved (or there was none)");
    }
    edge = EdgeRecord{
        0, capture.mapId, from, 0, e.type, std::move(e.behaviours), e.failurePolicy, e.cost, {}};
  }

  const auto commitStart = Clock::now();
  try {
    MapRepository maps(db);
    ViewRepository viewRepo(db);
    auto tx = db.beginTransaction();
    result.nodeId =
        maps.addNode({0, capture.mapId, capture.type, capture.name, capture.pose, {}, false, {}});
    for (auto& v : views) {
      v.nodeId = result.nodeId;
      result.viewIds.push_back(viewRepo.addView(v));
    }
    if (edge) {
      edge->toNode = result.nodeId;
      result.edgeId = maps.addEdge(*edge);
    }
    tx.commit();
  } catch (const StoreError& e) {
    const auto status = classify(e);
    auto r = refused(status, advice(status, file) + ". " + e.what());
    r.encodeMs = result.encodeMs;
    return r;
  } catch (const std::exception& e) {
    auto r = refused(CaptureStatus::DatabaseError,
                     advice(CaptureStatus::DatabaseError, file) + ". " + e.what());
    r.encodeMs = result.encodeMs;
    return r;
  }
  result.commitMs = msSince(commitStart);
  result.status = CaptureStatus::Committed;
  return result;
}

}  // namespace visnav::store
