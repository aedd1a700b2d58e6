#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "visnav/hardware/device_provider.h"

namespace visnav::hardware {

struct PluginInfo {
  std::string name;
  std::string version;
  int abiVersion = 0;
  std::vector<std::string> devices;
  std::string settingsSchema;
  std::filesystem::path file;
};

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A loaded provider; keeps its library loaded for as long as the provider lives.
using ProviderHandle = std::shared_ptr<DeviceProvider>;

/// Finds plugins (libvisnav-plugin-*.so) in the search directories: VISNAV_PLUGIN_PATH
/// (colon-separated), then the directories given to the constructor (the install / build dir).
class PluginRegistry {
 public:
  explicit PluginRegistry(std::vector<std::filesystem::path> directories);
  /// The default search path: $VISNAV_PLUGIN_PATH, then <exe dir>/../lib/visnav/plugins.
  static PluginRegistry withDefaultPath();

  /// Every plugin found, with its manifest; files that are not valid plugins are reported in
  /// problems() and skipped.
  std::vector<PluginInfo> discover();
  const std::vector<std::string>& problems() const { return problems_; }

  /// Load the plugin named `name` and create its provider. Throws PluginError with a message
  /// naming the plugin file and what is wrong (missing, ABI mismatch, factory threw/failed).
  ProviderHandle create(const std::string& name, const std::string& settingsJson);
  /// Load a plugin from an explicit file.
  static ProviderHandle createFromFile(const std::filesystem::path& file,
                                       const std::string& settingsJson);

  const std::vector<std::filesystem::path>& directories() const { return directories_; }

 private:
  std::vector<std::filesystem::path> directories_;
  std::vector<std::string> problems_;
};

}  // namespace visnav::hardware
