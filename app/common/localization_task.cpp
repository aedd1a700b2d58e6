#include "localization_task.h"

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

void LocalizationTask::operator()(const engine::CycleContext& c) {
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
    auto status = localizer_.localize(extractor_.extract(f.frame.image));
    ++steps_;
    c.products.put<navigation::LocalizationStatus>(
        kProductKey, std::make_shared<const navigation::LocalizationStatus>(std::move(status)));
    return;
  }
}

}  // namespace visnav::app
