#include <iostream>

#include "commands.h"
#include "visnav/hardware/plugin_registry.h"

namespace visnav::cli {

int pluginsCommand(const std::vector<std::string>& args) {
  const CliArgs a(args, {}, {});
  auto registry = hardware::PluginRegistry::withDefaultPath();
  const auto plugins = registry.discover();
  for (const auto& p : plugins) {
    std::cout << p.name << " " << p.version << " (ABI " << p.abiVersion << ") " << p.file.string() << "\n  devices:";
    for (const auto& d : p.devices) std::cout << " " << d;
    std::cout << "\n";
  }
  for (const auto& p : registry.problems()) std::cerr << "skipped: " << p << "\n";
  if (plugins.empty()) {
    std::cerr << "no plugins found in:";
    for (const auto& d : registry.directories()) std::cerr << " " << d.string();
    std::cerr << "\n";
    return 1;
  }
  return 0;
}

}  // namespace visnav::cli
