#pragma once
// The plugin ABI: a plugin is a shared library exporting the three C functions below.
// Bump VISNAV_PLUGIN_ABI_VERSION whenever DeviceProvider, the device interfaces or the
// manifest change shape; the registry refuses any other version.

#include <cstddef>

#define VISNAV_PLUGIN_ABI_VERSION 1

namespace visnav::hardware {
class DeviceProvider;
}

extern "C" {

struct VisNavPluginManifest {
  int abiVersion;             ///< must equal VISNAV_PLUGIN_ABI_VERSION
  const char* name;           ///< e.g. "sim-osg"
  const char* version;        ///< plugin version, e.g. "0.1.0"
  const char* devices;        ///< comma-separated devices offered, e.g. "base,pantilt,camera"
  const char* settingsSchema; ///< JSON text describing the settings object
};

/// Returns the manifest (static storage). Symbol: visnav_plugin_manifest.
typedef const VisNavPluginManifest* (*VisNavManifestFn)(void);
/// Creates the provider from settings JSON; returns nullptr and writes a message into error
/// (NUL-terminated, at most errorSize bytes) on failure. Symbol: visnav_plugin_create.
typedef visnav::hardware::DeviceProvider* (*VisNavCreateFn)(const char* settingsJson, char* error,
                                                          std::size_t errorSize);
/// Destroys a provider made by the same plugin. Symbol: visnav_plugin_destroy.
typedef void (*VisNavDestroyFn)(visnav::hardware::DeviceProvider*);
}

#define VISNAV_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))
