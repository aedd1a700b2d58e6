#pragma once
// What scheduled tasks produce for each other and for telemetry readers: a small blackboard of
// immutable, typed values keyed by name ("perception", "teach", "localization", ...). A value
// stays until its task replaces it, so a reader of a 30 Hz cycle sees the latest output of a
// 5 Hz task. Values are shared_ptr<const T>, so copying the board into telemetry is cheap and
// no reader can change what another sees.

#include <any>
#include <map>
#include <memory>
#include <string>
#include <string_view>

namespace visnav::engine {

class TaskProducts {
 public:
  template <class T>
  void put(std::string key, std::shared_ptr<const T> value) {
    items_[std::move(key)] = std::move(value);
  }

  /// The value under key, or null when there is none or it holds another type.
  template <class T>
  std::shared_ptr<const T> get(std::string_view key) const {
    const auto it = items_.find(key);
    if (it == items_.end()) return nullptr;
    const auto* p = std::any_cast<std::shared_ptr<const T>>(&it->second);
    return p ? *p : nullptr;
  }

  void erase(std::string_view key) {
    if (auto it = items_.find(key); it != items_.end()) items_.erase(it);
  }
  bool contains(std::string_view key) const { return items_.find(key) != items_.end(); }
  std::size_t size() const { return items_.size(); }

 private:
  std::map<std::string, std::any, std::less<>> items_;
};

}  // namespace visnav::engine
