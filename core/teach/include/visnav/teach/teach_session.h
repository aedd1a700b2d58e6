#pragma once
// Teach mode: the operator drives, and at relevant places captures a waypoint (sec. 3.1.2). The
// session runs in two places:
//  - an engine task (addTask) that, every cycle, hands each capture request the cycle's newest
//    frames, odometry and pan-tilt angles, and at qualityPeriod (clock time) the newest frames for
//    the live quality; it publishes TeachStatus under products "teach". It never waits: no
//    feature extraction, no disk;
//  - a teach worker thread that extracts the features (SIFT takes ~70 ms per image), assesses the
//    quality, builds the WaypointCapture and submits it to the CaptureWriter (its own thread and
//    connection), then waits for the commit — so the next capture's edge starts at a node id the
//    database has. Captures are processed in request order, before any live-quality update.
//
//   auto teach = std::make_shared<TeachSession>(Database::open(path), cameras);
//   TeachSession::addTask(teach, engine);     // before engine.start()
//   teach->startTeaching({.mapId = id, .mapName = "ground floor"});
//   teach->requestCapture({.nodeType = NodeType::Door, .name = "lab door"});
//   ... telemetry->products.get<TeachStatus>("teach")->lastCapture ...

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "visnav/engine/engine.h"
#include "visnav/navigation/place_features.h"
#include "visnav/store/capture_writer.h"
#include "visnav/teach/teach_camera.h"
#include "visnav/teach/teach_status.h"
#include "visnav/vision/feature_extractor.h"

namespace visnav::teach {

struct TeachSettings {
  /// SIFT, at most 1000 features, the settings localization uses (place_features.h)
  vision::FeatureExtractorSettings extractor = navigation::placeFeatureSettings();
  vision::MatcherSettings matcher{};  ///< ratio 0.8 for "shared with the previous"
  QualityThresholds thresholds{};
  hardware::Duration qualityPeriod = std::chrono::milliseconds(500);  ///< live quality, 2 Hz
  bool storeImages = true;  ///< store each view's image (PNG, encoded by the writer thread)
};

/// The waypoint the next capture's edge starts at, with its views' features for "shared with
/// the previous waypoint". loadWaypoint() reads one from the database.
struct PreviousWaypoint {
  std::int64_t nodeId = 0;
  store::NodeType type = store::NodeType::Corridor;
  std::string name;
  std::map<store::CameraKind, vision::FeatureSet> features;
};

struct TeachStart {
  std::int64_t mapId = 0;
  std::string mapName;
  /// nullopt: the first capture has no edge (a new map, or continuing without a link).
  std::optional<PreviousWaypoint> previous;
};

struct CaptureRequest {
  store::NodeType nodeType = store::NodeType::Corridor;
  std::string name;
  /// nullopt: defaultEdgeType(previous node type, nodeType) (edge_rules.h).
  std::optional<store::EdgeType> edgeType;
};

/// The node `nodeId` with the features of its views (StoreError / FeatureBlobError on failure).
PreviousWaypoint loadWaypoint(store::Database& db, std::int64_t nodeId);

class TeachSession {
 public:
  /// `writerConnection`: a connection of its own for the CaptureWriter.
  TeachSession(store::Database writerConnection, std::vector<TeachCamera> cameras,
               TeachSettings settings = {});
  ~TeachSession();
  TeachSession(const TeachSession&) = delete;
  TeachSession& operator=(const TeachSession&) = delete;

  /// Register the engine task "teach" (before engine.start()); the task holds `session`, so it
  /// lives as long as the engine. A waypoint the database cannot take (disk full, read-only,
  /// another SQLite failure) latches a safe stop through this engine: the robot stops until the
  /// operator has seen it and resumes (docs/safety.md).
  static void addTask(const std::shared_ptr<TeachSession>& session, engine::Engine& engine);
  /// The storage fault of the last failed commit, once ("waypoint not stored: disk full: ...
  /// (database FILE)"); addTask's task turns it into a SafeStop. Thread-safe.
  std::optional<std::string> takeStorageFault();
  /// The engine task's body (engine thread; public for tests that drive it by hand).
  void runCycle(const engine::CycleContext& cycle);

  // Thread-safe, from any thread.
  void startTeaching(TeachStart start);
  void stopTeaching();
  /// Queue a capture; its outcome appears in TeachStatus::lastCapture with the returned id.
  std::uint64_t requestCapture(CaptureRequest request);
  void setThresholds(const QualityThresholds& thresholds);
  /// Blocks until capture `requestId` is done, once a cycle has taken it (its snapshot exists),
  /// at most `timeout`; nullopt at once while the request still waits for a cycle, and on
  /// timeout. For lock-step drivers: the simulated clock then waits for the worker, so what is
  /// driven after the capture does not depend on how fast the machine extracts and commits.
  /// Not from the engine thread before the cycle that takes the request (it would wait for it).
  std::optional<CaptureOutcome> awaitCapture(std::uint64_t requestId,
                                             std::chrono::milliseconds timeout) const;
  /// The current status (what the engine task publishes next).
  TeachStatus status() const;
  const std::filesystem::path& databasePath() const { return databasePath_; }
  const std::vector<TeachCamera>& cameras() const { return cameras_; }

 private:
  struct Snapshot {
    hardware::Time time{0};
    store::OdometryPose pose;
    double pan = 0.0, tilt = 0.0;
    std::vector<engine::NamedFrame> frames;
  };
  struct CaptureJob {
    std::uint64_t id = 0;
    CaptureRequest request;
    Snapshot snapshot;
  };
  struct Extracted {
    std::uint64_t sequence = 0;
    hardware::Time stamp{0};
    vision::FeatureSet features;
  };

  void run();
  void processCapture(CaptureJob job);
  void processQuality(const Snapshot& snapshot);
  /// Features of camera `cam` in `snapshot` (cached by frame sequence); nullopt without image.
  std::optional<vision::FeatureSet> featuresOf(const TeachCamera& cam, const Snapshot& snapshot);
  WaypointQuality assess(const std::map<std::string, vision::FeatureSet>& features,
                         const std::map<store::CameraKind, vision::FeatureSet>* previous,
                         const QualityThresholds& thresholds) const;
  void finish(CaptureOutcome outcome);  ///< lock held by the caller
  void touch() { ++status_.revision; }  ///< lock held by the caller

  const std::vector<TeachCamera> cameras_;
  const TeachSettings settings_;
  std::filesystem::path databasePath_;
  store::CaptureWriter writer_;
  vision::FeatureExtractor extractor_;  ///< worker thread only
  vision::Matcher matcher_;
  std::map<std::string, Extracted> cache_;  ///< worker thread only

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  mutable std::condition_variable finished_;  ///< a capture's outcome is in status_.lastCapture
  std::deque<std::pair<std::uint64_t, CaptureRequest>> requests_;  ///< waiting for a cycle
  std::deque<CaptureJob> jobs_;                                    ///< waiting for the worker
  std::optional<Snapshot> qualityJob_;
  std::optional<hardware::Time> lastQualityTime_;
  std::optional<PreviousWaypoint> previous_;
  QualityThresholds thresholds_;
  std::uint64_t nextRequestId_ = 1;
  std::uint64_t epoch_ = 0;  ///< grows with every start/stop: results of an older map are dropped
  std::size_t inWorker_ = 0;
  TeachStatus status_;
  std::optional<std::string> storageFault_;
  bool stopping_ = false;

  std::uint64_t publishedRevision_ = ~std::uint64_t(0);  ///< engine thread only
  std::thread worker_;  ///< last: started when everything else exists
};

}  // namespace visnav::teach
