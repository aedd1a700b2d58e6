#pragma once
// A hardware profile (docs/hardware.md): which plugin provides each device of the robot, with
// the plugin's settings. Example:
//   {"name": "lab-pioneer", "description": "Pioneer base over rosbridge, USB camera",
//    "devices": [
//      {"plugin": "opencv-camera", "settings": {"source": "0", "calibration": "cam.yaml"},
//       "provides": ["camera:pantilt"]},
//      {"plugin": "sim-osg", "settings": {"world": "default.json"}, "provides": ["base"]}]}
// "provides" lists roles: "base", "pantilt", "camera:<name>"; omitted = every device the
// plugin instance offers. A role provided twice is an error naming both entries.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace visnav::hardware {

class ProfileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ProfileEntry {
  std::string plugin;
  std::string settingsJson;  ///< the "settings" object as JSON text, handed to the plugin
  std::optional<std::vector<std::string>> provides;
};

struct HardwareProfile {
  std::string name;
  std::string description;
  std::vector<ProfileEntry> devices;
};

/// Parse profile JSON text; `origin` (a file name) prefixes every error:
/// "lab.json: devices[1].provides[0]: unknown role \"arm\" (base, pantilt, camera:<name>)".
HardwareProfile parseHardwareProfile(const std::string& text, const std::string& origin);
/// Read and parse a profile file. In every settings string "${profile_dir}" becomes the
/// profile file's folder, so a profile can name files beside it; other relative paths are
/// resolved by the plugins against the working directory (docs/hardware.md).
HardwareProfile loadHardwareProfile(const std::filesystem::path& file);
/// Parse `text` as if it were the content of `file` (errors prefixed with the file name,
/// "${profile_dir}" resolved to its folder): the connection dialog's edited, unsaved profile.
HardwareProfile resolveHardwareProfile(const std::string& text, const std::filesystem::path& file);
/// The profile as JSON text (the connection dialog's editor writes it back).
std::string toJson(const HardwareProfile& profile);

/// True for "base", "pantilt" and "camera:<non-empty name>".
bool isValidRole(const std::string& role);

}  // namespace visnav::hardware
