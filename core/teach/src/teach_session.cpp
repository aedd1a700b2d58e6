#include "visnav/teach/teach_session.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>
#include <utility>

#include "visnav/store/feature_codec.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/view_repository.h"
#include "visnav/teach/edge_rules.h"

namespace visnav::teach {

namespace {

using Ms = std::chrono::duration<double, std::milli>;

/// The frame's pixels for the writer thread to encode (it never touches cv::Mat).
store::RawImage rawImage(const cv::Mat& image) {
  store::RawImage raw;
  raw.width = image.cols;
  raw.height = image.rows;
  if (image.type() == CV_8UC1)
    raw.format = store::PixelFormat::Gray8;
  else if (image.type() == CV_8UC3)
    raw.format = store::PixelFormat::Bgr8;
  else
    throw std::runtime_error("image type " + std::to_string(image.type()) +
                             " is neither 8-bit gray nor 8-bit BGR");
  const std::size_t rowBytes = static_cast<std::size_t>(image.cols) * image.elemSize();
  raw.pixels.resize(rowBytes * static_cast<std::size_t>(image.rows));
  for (int r = 0; r < image.rows; ++r)
    std::memcpy(raw.pixels.data() + rowBytes * static_cast<std::size_t>(r), image.ptr(r), rowBytes);
  return raw;
}

const cv::Mat* imageOf(const std::vector<engine::NamedFrame>& frames, const std::string& name,
                       std::uint64_t* sequence = nullptr) {
  for (const auto& f : frames)
    if (f.camera == name && !f.frame.image.empty()) {
      if (sequence) *sequence = f.frame.sequence;
      return &f.frame.image;
    }
  return nullptr;
}

vision::CriteriaImage criteriaImage(const TeachCamera& cam, const cv::Mat* image) {
  const int w = cam.intrinsics.width > 0 ? cam.intrinsics.width : (image ? image->cols : 0);
  const int h = cam.intrinsics.height > 0 ? cam.intrinsics.height : (image ? image->rows : 0);
  vision::CriteriaImage c = vision::CriteriaImage::centred(w, h);
  if (cam.intrinsics.width > 0) {
    c.u0 = cam.intrinsics.cx;
    c.v0 = cam.intrinsics.cy;
  }
  return c;
}

}  // namespace

PreviousWaypoint loadWaypoint(store::Database& db, std::int64_t nodeId) {
  store::MapRepository maps(db);
  const auto node = maps.findNode(nodeId);
  if (!node) throw store::StoreError("no node " + std::to_string(nodeId));
  PreviousWaypoint p;
  p.nodeId = node->id;
  p.type = node->type;
  p.name = node->name;
  store::ViewRepository views(db);
  for (const auto& v : views.viewsOfNode(nodeId))
    if (v.features && !p.features.count(v.camera))
      p.features.emplace(v.camera, store::toFeatureSet(*v.features));
  return p;
}

TeachSession::TeachSession(store::Database writerConnection, std::vector<TeachCamera> cameras,
                           TeachSettings settings)
    : cameras_(std::move(cameras)),
      settings_(settings),
      databasePath_(writerConnection.path()),
      writer_(std::move(writerConnection)),
      extractor_(settings.extractor),
      matcher_(settings.matcher),
      thresholds_(settings.thresholds) {
  worker_ = std::thread([this] { run(); });
}

TeachSession::~TeachSession() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  worker_.join();  // finishes the capture in hand; the writer then commits what it has
}

void TeachSession::addTask(const std::shared_ptr<TeachSession>& session, engine::Engine& engine) {
  engine.addTask("teach", hardware::Duration(0), [session, &engine](const engine::CycleContext& c) {
    session->runCycle(c);
    if (auto fault = session->takeStorageFault())
      engine.post(engine::SafeStop{*fault});  // applied at the next cycle's start
  });
}

std::optional<std::string> TeachSession::takeStorageFault() {
  std::lock_guard lock(mutex_);
  return std::exchange(storageFault_, std::nullopt);
}

void TeachSession::runCycle(const engine::CycleContext& c) {
  std::shared_ptr<const TeachStatus> publish;
  bool wake = false;
  {
    std::lock_guard lock(mutex_);
    const auto snapshot = [&] {
      Snapshot s;
      s.time = c.now;
      s.pose = {c.odometry.pose.x, c.odometry.pose.z, c.odometry.pose.theta};
      s.pan = c.panTilt.pan;
      s.tilt = c.panTilt.tilt;
      s.frames = c.frames;  // cv::Mat headers: the images are shared, never copied here
      return s;
    };
    while (!requests_.empty()) {
      auto [id, request] = std::move(requests_.front());
      requests_.pop_front();
      jobs_.push_back({id, std::move(request), snapshot()});
      wake = true;
    }
    if (status_.teaching && !qualityJob_ &&
        (!lastQualityTime_ || c.now - *lastQualityTime_ >= settings_.qualityPeriod)) {
      qualityJob_ = snapshot();
      lastQualityTime_ = c.now;
      wake = true;
    }
    if (status_.revision != publishedRevision_) {
      publish = std::make_shared<const TeachStatus>(status_);
      publishedRevision_ = status_.revision;
    }
  }
  if (wake) wake_.notify_all();
  if (publish) c.products.put<TeachStatus>(kTeachProductKey, std::move(publish));
}

void TeachSession::startTeaching(TeachStart start) {
  std::lock_guard lock(mutex_);
  ++epoch_;
  previous_ = std::move(start.previous);
  status_.teaching = true;
  status_.mapId = start.mapId;
  status_.mapName = std::move(start.mapName);
  status_.lastNodeId = previous_ ? previous_->nodeId : 0;
  status_.lastNodeName = previous_ ? previous_->name : std::string();
  status_.lastNodeType = previous_ ? std::optional(previous_->type) : std::nullopt;
  status_.live.reset();
  status_.warnings.clear();
  status_.captured.clear();
  status_.lastCapture.reset();
  qualityJob_.reset();
  lastQualityTime_.reset();
  touch();
}

void TeachSession::stopTeaching() {
  std::lock_guard lock(mutex_);
  ++epoch_;
  status_.teaching = false;
  status_.live.reset();
  status_.warnings.clear();
  qualityJob_.reset();
  touch();
}

std::uint64_t TeachSession::requestCapture(CaptureRequest request) {
  std::lock_guard lock(mutex_);
  const std::uint64_t id = nextRequestId_++;
  requests_.emplace_back(id, std::move(request));
  status_.capturesPending = requests_.size() + jobs_.size() + inWorker_;
  touch();
  return id;
}

void TeachSession::setThresholds(const QualityThresholds& thresholds) {
  std::lock_guard lock(mutex_);
  thresholds_ = thresholds;
  lastQualityTime_.reset();  // re-assess at the next cycle
}

TeachStatus TeachSession::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

void TeachSession::run() {
  // Background work: feature extraction must not starve the engine or the render service of
  // the CPU (on Linux a thread's nice value is its own). Failing to lower it is harmless.
  [[maybe_unused]] const int niced =
      setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !jobs_.empty() || qualityJob_; });
    if (stopping_) return;
    if (!jobs_.empty()) {
      CaptureJob job = std::move(jobs_.front());
      jobs_.pop_front();
      ++inWorker_;
      lock.unlock();
      processCapture(std::move(job));
      lock.lock();
      --inWorker_;
      status_.capturesPending = requests_.size() + jobs_.size() + inWorker_;
      touch();
    } else {
      Snapshot snapshot = std::move(*qualityJob_);
      qualityJob_.reset();
      lock.unlock();
      processQuality(snapshot);
      lock.lock();
    }
  }
}

std::optional<vision::FeatureSet> TeachSession::featuresOf(const TeachCamera& cam,
                                                           const Snapshot& snapshot) {
  std::uint64_t sequence = 0;
  const cv::Mat* image = imageOf(snapshot.frames, cam.name, &sequence);
  if (!image) return std::nullopt;
  auto it = cache_.find(cam.name);
  if (it != cache_.end() && it->second.sequence == sequence) return it->second.features;
  Extracted e;
  e.sequence = sequence;
  e.features = extractor_.extract(*image);
  cache_[cam.name] = e;
  return e.features;
}

WaypointQuality TeachSession::assess(
    const std::map<std::string, vision::FeatureSet>& features,
    const std::map<store::CameraKind, vision::FeatureSet>* previous,
    const QualityThresholds& thresholds) const {
  WaypointQuality q;
  for (const auto& cam : cameras_) {
    const auto f = features.find(cam.name);
    if (f == features.end()) continue;
    const vision::FeatureSet* prev = nullptr;
    if (previous)
      if (auto p = previous->find(cam.kind); p != previous->end()) prev = &p->second;
    q.views.push_back(
        assessView(cam.name, f->second, criteriaImage(cam, nullptr), prev, matcher_, thresholds));
  }
  return q;
}

void TeachSession::processQuality(const Snapshot& snapshot) {
  std::optional<PreviousWaypoint> previous;
  QualityThresholds thresholds;
  std::uint64_t epoch = 0;
  {
    std::lock_guard lock(mutex_);
    previous = previous_;
    thresholds = thresholds_;
    epoch = epoch_;
  }
  std::map<std::string, vision::FeatureSet> features;
  try {
    for (const auto& cam : cameras_)
      if (auto f = featuresOf(cam, snapshot)) features.emplace(cam.name, std::move(*f));
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    status_.warnings = {std::string("live quality: ") + e.what()};
    touch();
    return;
  }
  WaypointQuality q = assess(features, previous ? &previous->features : nullptr, thresholds);
  std::lock_guard lock(mutex_);
  if (epoch != epoch_ || !status_.teaching) return;  // a newer start / stop came meanwhile
  status_.warnings = q.warnings();
  if (features.size() < cameras_.size())
    status_.warnings.push_back("no image yet from " +
                               std::to_string(cameras_.size() - features.size()) + " camera(s)");
  status_.live = std::move(q);
  status_.liveTime = snapshot.time;
  touch();
}

void TeachSession::finish(CaptureOutcome outcome) {
  status_.lastCapture = std::move(outcome);
  touch();
  finished_.notify_all();
}

std::optional<CaptureOutcome> TeachSession::awaitCapture(std::uint64_t requestId,
                                                         std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  const auto waitsForCycle = [&] {
    return std::any_of(requests_.begin(), requests_.end(),
                       [&](const auto& r) { return r.first == requestId; });
  };
  if (waitsForCycle()) return std::nullopt;
  // Captures finish in request order (one worker): a later id done means this one is too.
  const auto done = [&] {
    return stopping_ || (status_.lastCapture && status_.lastCapture->requestId >= requestId);
  };
  if (!finished_.wait_for(lock, timeout, done)) return std::nullopt;
  if (status_.lastCapture && status_.lastCapture->requestId == requestId)
    return status_.lastCapture;
  return std::nullopt;
}

void TeachSession::processCapture(CaptureJob job) {
  CaptureOutcome out;
  out.requestId = job.id;
  out.name = job.request.name;
  out.nodeType = job.request.nodeType;

  std::optional<PreviousWaypoint> previous;
  QualityThresholds thresholds;
  std::uint64_t epoch = 0;
  std::int64_t mapId = 0;
  bool teaching = false;
  {
    std::lock_guard lock(mutex_);
    previous = previous_;
    thresholds = thresholds_;
    epoch = epoch_;
    mapId = status_.mapId;
    teaching = status_.teaching;
  }
  const auto refuse = [&](std::string error) {
    out.error = std::move(error);
    std::lock_guard lock(mutex_);
    finish(std::move(out));
  };
  if (!teaching || mapId <= 0) return refuse("not teaching: start teaching on a map first");
  if (job.request.name.empty()) return refuse("the waypoint needs a name");

  // Features of every camera's newest frame of the request's cycle.
  const auto t0 = std::chrono::steady_clock::now();
  std::map<std::string, vision::FeatureSet> features;
  store::WaypointCapture capture;
  capture.mapId = mapId;
  capture.type = job.request.nodeType;
  capture.name = job.request.name;
  capture.pose = job.snapshot.pose;
  try {
    for (const auto& cam : cameras_) {
      const cv::Mat* image = imageOf(job.snapshot.frames, cam.name);
      if (!image) return refuse("no image from the " + cam.name + " camera yet");
      auto f = featuresOf(cam, job.snapshot);
      store::CapturedView view;
      view.camera = cam.kind;
      view.pan = cam.onPanTilt ? job.snapshot.pan : 0.0;
      view.tilt = cam.onPanTilt ? job.snapshot.tilt : 0.0;
      view.intrinsics = cam.intrinsics;
      if (settings_.storeImages) view.image = rawImage(*image);
      view.features = store::toFeatureBlob(*f);
      capture.views.push_back(std::move(view));
      features.emplace(cam.name, std::move(*f));
    }
  } catch (const std::exception& e) {
    return refuse(std::string("feature extraction failed: ") + e.what());
  }
  if (cameras_.empty()) return refuse("no camera to capture from");
  out.extractMs = Ms(std::chrono::steady_clock::now() - t0).count();
  out.quality = assess(features, previous ? &previous->features : nullptr, thresholds);

  if (previous && previous->nodeId > 0) {
    store::EdgeFromPrevious edge;
    edge.fromNode = previous->nodeId;
    edge.type = job.request.edgeType.value_or(defaultEdgeType(previous->type, capture.type));
    edge.behaviours = defaultBehaviours(edge.type);
    edge.failurePolicy = {};  // replan
    out.edgeType = edge.type;
    capture.edgeFromPrevious = std::move(edge);
  }
  const store::OdometryPose pose = capture.pose;

  // The writer commits on its own thread; waiting here keeps the next edge's start known.
  store::CaptureResult result = writer_.submit(std::move(capture)).get();
  out.status = result.status;
  out.commitMs = result.commitMs;
  if (!result.ok()) {
    out.error = std::string(store::captureStatusName(result.status)) +
                (result.error.empty() ? std::string() : ": " + result.error);
    const bool storage = result.status == store::CaptureStatus::DiskFull ||
                         result.status == store::CaptureStatus::ReadOnly ||
                         result.status == store::CaptureStatus::DatabaseError;
    std::lock_guard lock(mutex_);
    if (storage) {
      std::string fault = "waypoint not stored: " + out.error;
      if (fault.find(databasePath_.string()) == std::string::npos)
        fault += " (database " + databasePath_.string() + ")";
      storageFault_ = std::move(fault);
    }
    finish(std::move(out));
    return;
  }
  out.ok = true;
  out.nodeId = result.nodeId;
  out.edgeId = result.edgeId;

  std::lock_guard lock(mutex_);
  if (epoch == epoch_) {  // still teaching the same map: the new node is the next edge's start
    PreviousWaypoint p;
    p.nodeId = result.nodeId;
    p.type = job.request.nodeType;
    p.name = job.request.name;
    for (const auto& cam : cameras_)
      if (auto f = features.find(cam.name); f != features.end() && !p.features.count(cam.kind))
        p.features.emplace(cam.kind, f->second);
    previous_ = std::move(p);
    status_.lastNodeId = result.nodeId;
    status_.lastNodeName = job.request.name;
    status_.lastNodeType = job.request.nodeType;
    status_.captured.push_back({result.nodeId, job.request.name, job.request.nodeType, pose,
                                result.edgeId, out.edgeType, out.quality.warnings()});
    lastQualityTime_.reset();  // "shared with the previous" changed: re-assess now
  }
  finish(std::move(out));
}

}  // namespace visnav::teach
