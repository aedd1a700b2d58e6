#include "visnav/engine/device_set.h"

#include <algorithm>
#include <map>

#include "visnav/hardware/hardware_profile.h"

namespace visnav::engine {

DeviceSet DeviceSet::fromProvider(hardware::ProviderHandle provider) {
  if (!provider) return {};
  std::vector<Part> parts;
  parts.push_back({"provider", std::move(provider), std::nullopt});
  return fromParts(std::move(parts));
}

DeviceSet DeviceSet::fromParts(std::vector<Part> parts) {
  DeviceSet set;
  std::map<std::string, std::string> owner;  // role -> label
  auto claim = [&](const std::string& role, const std::string& label) {
    const auto [it, fresh] = owner.emplace(role, label);
    if (!fresh)
      throw hardware::ProfileError(label + ": " + role + " is also offered by " + it->second +
                                   "; name the roles each entry provides");
  };
  for (auto& part : parts) {
    if (!part.provider) continue;
    auto& p = *part.provider;
    const auto wanted = [&](const std::string& role) {
      return !part.roles ||
             std::find(part.roles->begin(), part.roles->end(), role) != part.roles->end();
    };
    std::vector<std::string> offered;
    if (auto base = p.mobileBase()) {
      offered.push_back("base");
      if (wanted("base")) {
        claim("base", part.label);
        set.base = base;
      }
    }
    if (auto pt = p.panTilt()) {
      offered.push_back("pantilt");
      if (wanted("pantilt")) {
        claim("pantilt", part.label);
        set.panTilt = pt;
      }
    }
    for (auto& cam : p.cameras()) {
      const auto role = "camera:" + cam->name();
      offered.push_back(role);
      if (wanted(role)) {
        claim(role, part.label);
        set.cameras.push_back(cam);
      }
    }
    if (part.roles)
      for (const auto& role : *part.roles)
        if (std::find(offered.begin(), offered.end(), role) == offered.end()) {
          std::string list;
          for (const auto& o : offered) list += (list.empty() ? "" : ", ") + o;
          throw hardware::ProfileError(part.label + ": does not offer " + role + " (it offers " +
                                       (list.empty() ? "nothing" : list) + ")");
        }
    // Ground truth only when the simulator also drives the base (one world for everything).
    if (p.simulation() && wanted("base")) set.simulation = p.simulation();
    set.providers.push_back(std::move(part.provider));
  }
  return set;
}

}  // namespace visnav::engine
