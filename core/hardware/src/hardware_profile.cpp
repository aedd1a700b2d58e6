#include "visnav/hardware/hardware_profile.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace visnav::hardware {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& origin, const std::string& field,
                       const std::string& what) {
  throw ProfileError(origin + ": " + field + ": " + what);
}

std::string optionalString(const json& j, const char* key, const std::string& origin,
                           const std::string& at) {
  if (!j.contains(key)) return {};
  if (!j[key].is_string()) fail(origin, at + key, "expected a string");
  return j[key].get<std::string>();
}

}  // namespace

bool isValidRole(const std::string& role) {
  return role == "base" || role == "pantilt" || (role.rfind("camera:", 0) == 0 && role.size() > 7);
}

HardwareProfile parseHardwareProfile(const std::string& text, const std::string& origin) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range (1e99999)
    throw ProfileError(origin + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw ProfileError(origin + ": expected a JSON object");
  for (const auto& [key, value] : j.items())
    if (key != "name" && key != "description" && key != "devices")
      fail(origin, key, "unknown field");
  HardwareProfile p;
  p.name = optionalString(j, "name", origin, "");
  p.description = optionalString(j, "description", origin, "");
  if (!j.contains("devices") || !j["devices"].is_array() || j["devices"].empty())
    fail(origin, "devices", "expected a non-empty list of {plugin, settings, provides}");
  std::set<std::string> claimed;
  std::vector<std::string> claimedBy;
  for (std::size_t i = 0; i < j["devices"].size(); ++i) {
    const auto& d = j["devices"][i];
    const std::string at = "devices[" + std::to_string(i) + "]";
    if (!d.is_object()) fail(origin, at, "expected an object");
    for (const auto& [key, value] : d.items())
      if (key != "plugin" && key != "settings" && key != "provides")
        fail(origin, at + "." + key, "unknown field");
    ProfileEntry e;
    if (!d.contains("plugin") || !d["plugin"].is_string() || d["plugin"].get<std::string>().empty())
      fail(origin, at + ".plugin", "expected the plugin's name (visnav-cli plugins lists them)");
    e.plugin = d["plugin"].get<std::string>();
    if (d.contains("settings") && !d["settings"].is_object())
      fail(origin, at + ".settings", "expected an object");
    e.settingsJson = d.contains("settings") ? d["settings"].dump() : "{}";
    if (d.contains("provides")) {
      if (!d["provides"].is_array() || d["provides"].empty())
        fail(origin, at + ".provides", "expected a non-empty list of roles");
      std::vector<std::string> roles;
      for (std::size_t k = 0; k < d["provides"].size(); ++k) {
        const auto& r = d["provides"][k];
        const std::string rat = at + ".provides[" + std::to_string(k) + "]";
        if (!r.is_string() || !isValidRole(r.get<std::string>()))
          fail(origin, rat, "unknown role " + r.dump() + " (base, pantilt, camera:<name>)");
        const auto role = r.get<std::string>();
        if (!claimed.insert(role).second)
          fail(origin, rat, role + " is already provided by another entry");
        roles.push_back(role);
      }
      e.provides = roles;
    }
    p.devices.push_back(std::move(e));
  }
  return p;
}

namespace {
void substituteProfileDir(json& j, const std::string& dir) {
  if (j.is_string()) {
    auto text = j.get<std::string>();
    const std::string key = "${profile_dir}";
    for (auto pos = text.find(key); pos != std::string::npos;
         pos = text.find(key, pos + dir.size()))
      text.replace(pos, key.size(), dir);
    j = text;
  } else if (j.is_structured()) {
    for (auto& v : j) substituteProfileDir(v, dir);
  }
}
}  // namespace

HardwareProfile loadHardwareProfile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ProfileError(file.string() + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return resolveHardwareProfile(text.str(), file);
}

HardwareProfile resolveHardwareProfile(const std::string& text, const std::filesystem::path& file) {
  auto profile = parseHardwareProfile(text, file.string());
  const auto dir = std::filesystem::absolute(file).parent_path().lexically_normal().string();
  for (auto& e : profile.devices) {
    auto settings = json::parse(e.settingsJson);
    substituteProfileDir(settings, dir);
    e.settingsJson = settings.dump();
  }
  return profile;
}

std::string toJson(const HardwareProfile& p) {
  json j;
  if (!p.name.empty()) j["name"] = p.name;
  if (!p.description.empty()) j["description"] = p.description;
  j["devices"] = json::array();
  for (const auto& e : p.devices) {
    json d;
    d["plugin"] = e.plugin;
    d["settings"] = json::parse(e.settingsJson);
    if (e.provides) d["provides"] = *e.provides;
    j["devices"].push_back(d);
  }
  return j.dump(2);
}

}  // namespace visnav::hardware
