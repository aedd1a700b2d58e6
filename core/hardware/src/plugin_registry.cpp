#include "visnav/hardware/plugin_registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <sstream>

#include "visnav/hardware/plugin_abi.h"
#include "visnav/hardware/process_paths.h"

namespace visnav::hardware {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPrefix = "libvisnav-plugin-";

/// dlopen handle closed when the last provider made from it is gone.
struct Library {
  void* handle = nullptr;
  ~Library() {
    if (handle) dlclose(handle);
  }
};

std::shared_ptr<Library> openLibrary(const fs::path& file) {
  auto lib = std::make_shared<Library>();
  lib->handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib->handle) {
    const char* err = dlerror();
    throw PluginError("plugin " + file.string() + ": cannot be loaded: " + (err ? err : "?"));
  }
  return lib;
}

template <typename Fn>
Fn symbol(const Library& lib, const fs::path& file, const char* name) {
  dlerror();
  void* sym = dlsym(lib.handle, name);
  if (!sym) {
    throw PluginError("plugin " + file.string() + ": not a VisNav plugin (no symbol " + name + ")");
  }
  return reinterpret_cast<Fn>(sym);
}

std::vector<std::string> splitList(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep)) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

PluginInfo readManifest(const Library& lib, const fs::path& file) {
  auto manifestFn = symbol<VisNavManifestFn>(lib, file, "visnav_plugin_manifest");
  const VisNavPluginManifest* m = nullptr;
  try {
    m = manifestFn();
  } catch (const std::exception& e) {
    throw PluginError("plugin " + file.string() + ": manifest threw: " + e.what());
  } catch (...) {
    throw PluginError("plugin " + file.string() + ": manifest threw an unknown exception");
  }
  if (!m) throw PluginError("plugin " + file.string() + ": manifest is null");
  PluginInfo info;
  info.abiVersion = m->abiVersion;
  info.file = file;
  if (m->abiVersion != VISNAV_PLUGIN_ABI_VERSION) {
    throw PluginError("plugin " + file.string() + ": ABI version " + std::to_string(m->abiVersion) +
                      " does not match this VisNav's ABI version " +
                      std::to_string(VISNAV_PLUGIN_ABI_VERSION) +
                      "; rebuild the plugin against this VisNav");
  }
  info.name = m->name ? m->name : "";
  info.version = m->version ? m->version : "";
  info.devices = splitList(m->devices ? m->devices : "", ',');
  info.settingsSchema = m->settingsSchema ? m->settingsSchema : "{}";
  if (info.name.empty()) throw PluginError("plugin " + file.string() + ": manifest has no name");
  return info;
}

}  // namespace

PluginRegistry::PluginRegistry(std::vector<fs::path> directories) {
  if (const char* env = std::getenv("VISNAV_PLUGIN_PATH")) {
    for (const auto& d : splitList(env, ':')) directories_.emplace_back(d);
  }
  for (auto& d : directories) directories_.push_back(std::move(d));
}

PluginRegistry PluginRegistry::withDefaultPath() {
  return PluginRegistry({executableDir() / ".." / "lib" / "visnav" / "plugins"});
}

std::vector<PluginInfo> PluginRegistry::discover() {
  problems_.clear();
  std::vector<PluginInfo> found;
  for (const auto& dir : directories_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string fname = entry.path().filename().string();
      if (fname.rfind(kPrefix, 0) == 0 && entry.path().extension() == ".so") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      try {
        auto lib = openLibrary(file);
        found.push_back(readManifest(*lib, file));
      } catch (const PluginError& e) {
        problems_.emplace_back(e.what());
      }
    }
  }
  return found;
}

ProviderHandle PluginRegistry::create(const std::string& name, const std::string& settingsJson) {
  const auto plugins = discover();
  for (const auto& p : plugins) {
    if (p.name == name) return createFromFile(p.file, settingsJson);
  }
  std::string msg = "plugin '" + name + "' not found in";
  for (const auto& d : directories_) msg += " " + d.string();
  if (directories_.empty()) msg += " (no search directory)";
  for (const auto& p : problems_) msg += "\n  skipped: " + p;
  throw PluginError(msg + "\n  (set VISNAV_PLUGIN_PATH to add a directory)");
}

ProviderHandle PluginRegistry::createFromFile(const fs::path& file, const std::string& settingsJson) {
  auto lib = openLibrary(file);
  const PluginInfo info = readManifest(*lib, file);
  auto createFn = symbol<VisNavCreateFn>(*lib, file, "visnav_plugin_create");
  auto destroyFn = symbol<VisNavDestroyFn>(*lib, file, "visnav_plugin_destroy");
  std::array<char, 2048> error{};
  DeviceProvider* raw = nullptr;
  try {
    raw = createFn(settingsJson.c_str(), error.data(), error.size());
  } catch (const std::exception& e) {
    throw PluginError("plugin " + info.name + " (" + file.string() + "): factory threw: " + e.what());
  } catch (...) {
    throw PluginError("plugin " + info.name + " (" + file.string() +
                      "): factory threw an unknown exception");
  }
  if (!raw) {
    error.back() = '\0';
    throw PluginError("plugin " + info.name + " (" + file.string() + "): " +
                      (error[0] ? error.data() : "factory failed without a message"));
  }
  // The deleter keeps the library loaded until the provider is destroyed.
  return ProviderHandle(raw, [lib, destroyFn](DeviceProvider* p) { destroyFn(p); });
}

}  // namespace visnav::hardware
