#include "perception_control.h"

#include "visnav/vision/vision_error.h"

namespace visnav::app {

PerceptionControl::PerceptionControl(vision::PerceptionSettings settings) {
  setSettings(settings);
}

void PerceptionControl::require(const std::string& who, bool needed) {
  std::lock_guard lock(mutex_);
  const bool has = requesters_.count(who) > 0;
  if (needed && !has) requesters_.insert(who);
  if (!needed && has) requesters_.erase(who);
}

bool PerceptionControl::needed() const {
  std::lock_guard lock(mutex_);
  return !requesters_.empty();
}

std::vector<std::string> PerceptionControl::requesters() const {
  std::lock_guard lock(mutex_);
  return {requesters_.begin(), requesters_.end()};
}

void PerceptionControl::setSettings(const vision::PerceptionSettings& settings) {
  if (const auto e = settings.validate(); !e.empty()) throw vision::VisionError(e);
  std::lock_guard lock(mutex_);
  settings_ = settings;
  ++settingsVersion_;
}

vision::PerceptionSettings PerceptionControl::settings() const {
  std::lock_guard lock(mutex_);
  return settings_;
}

std::uint64_t PerceptionControl::settingsVersion() const {
  std::lock_guard lock(mutex_);
  return settingsVersion_;
}

void PerceptionControl::setReference(std::shared_ptr<const vision::FeatureSet> reference) {
  std::lock_guard lock(mutex_);
  reference_ = {reference_.version + 1, false, std::move(reference)};
}

void PerceptionControl::useNextFeaturesAsReference() {
  std::lock_guard lock(mutex_);
  reference_ = {reference_.version + 1, true, nullptr};
}

PerceptionControl::ReferenceRequest PerceptionControl::referenceRequest() const {
  std::lock_guard lock(mutex_);
  return reference_;
}

}  // namespace visnav::app
