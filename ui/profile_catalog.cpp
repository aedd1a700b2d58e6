#include "profile_catalog.h"

#include <QStandardPaths>
#include <algorithm>

#include "visnav/hardware/hardware_profile.h"

namespace visnav::ui {

namespace fs = std::filesystem;

std::vector<ProfileFile> listProfiles(const std::vector<fs::path>& folders) {
  std::vector<ProfileFile> out;
  for (const auto& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder, ec))
      if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      ProfileFile p;
      p.file = f;
      p.name = QString::fromStdString(f.stem().string());
      try {
        const auto profile = hardware::loadHardwareProfile(f);
        if (!profile.name.empty()) p.name = QString::fromStdString(profile.name);
        p.description = QString::fromStdString(profile.description);
      } catch (const std::exception& e) {
        p.error = QString::fromUtf8(e.what());
      }
      out.push_back(std::move(p));
    }
  }
  return out;
}

fs::path userProfileFolder() {
  return fs::path(
             QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation).toStdString()) /
         "profiles";
}

}  // namespace visnav::ui
