#include "localization_task.h"

#include "background_job.h"

namespace visnav::app {

LocalizationTask::LocalizationTask(navigation::Localizer localizer,
                                   vision::FeatureExtractorSettings extractor, std::string camera)
    : localizer_(std::move(localizer)), extractor_(extractor), camera_(std::move(camera)) {}

void LocalizationTask::requestRelocalizeHere() {
  std::lock_guard lock(mutex_);
  request_ = Request{true, 0};
}

void LocalizationTask::requestRelocalizeAt(std::int64_t nodeId) {
  std::lock_guard lock(mutex_);
  request_ = Request{false, nodeId};
}

std::string LocalizationTask::lastError() const {
  std::lock_guard lock(mutex_);
  return lastError_;
}

bool LocalizationTask::collect(const engine::CycleContext& c) {
  if (!job_.valid() || (!lockStep_ && !finished(job_))) return false;
  auto status = job_.get();  // lock-step: waits; rethrows what the job threw
  ++steps_;
  c.products.put<navigation::LocalizationStatus>(
      kProductKey, std::make_shared<const navigation::LocalizationStatus>(std::move(status)));
  return true;
}

void LocalizationTask::operator()(const engine::CycleContext& c) {
  collect(c);
  if (job_.valid()) return;  // still running (wall clock): the localizer is the job's
  std::optional<Request> request;
  {
    std::lock_guard lock(mutex_);
    request.swap(request_);
  }
  if (request) {
    try {
      if (request->here)
        localizer_.relocalizeHere();
      else
        localizer_.relocalizeAt(request->node);
      std::lock_guard lock(mutex_);
      lastError_.clear();
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      lastError_ = e.what();
    }
  }
  for (const auto& f : c.frames) {
    if (f.camera != camera_ || f.frame.image.empty()) continue;
    if (haveFrame_ && f.frame.sequence == lastSequence_ && !request) return;  // nothing new
    haveFrame_ = true;
    lastSequence_ = f.frame.sequence;
    // The image is shared, never written again (frames are immutable once grabbed).
    job_ = startBackground(
        [this, image = f.frame.image] { return localizer_.localize(extractor_.extract(image)); });
    return;
  }
}

}  // namespace visnav::app
