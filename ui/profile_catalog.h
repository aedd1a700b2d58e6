#pragma once
// The hardware profiles the connection dialog offers (docs/hardware.md): every *.json file of
// the given folders (the user's own profiles first, then the shipped resources/profiles), with
// its name and description, or the reason it cannot be read.

#include <QString>
#include <filesystem>
#include <vector>

namespace visnav::ui {

struct ProfileFile {
  std::filesystem::path file;
  QString name;         ///< the profile's "name", else the file name
  QString description;  ///< empty when none
  QString error;        ///< non-empty: the file cannot be read or parsed (listed all the same)
};

/// Profiles of `folders` in that order, each folder's files sorted by name; missing folders are
/// skipped.
std::vector<ProfileFile> listProfiles(const std::vector<std::filesystem::path>& folders);

/// The folder for the user's own profiles: <config dir>/profiles (QStandardPaths).
std::filesystem::path userProfileFolder();

}  // namespace visnav::ui
