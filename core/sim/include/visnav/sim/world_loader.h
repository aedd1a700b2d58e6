#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "visnav/sim/world.h"

namespace visnav::sim {

/// A world file that cannot be used. what() names the file and the field, e.g.
/// "worlds/office.json: doors[3].a: expected an array of two numbers".
class WorldError : public std::runtime_error {
 public:
  WorldError(const std::filesystem::path& file, const std::string& field, const std::string& what);
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Parse and validate a world file; throws WorldError. Texture files must exist.
World loadWorld(const std::filesystem::path& file);
/// Parse from text (file is used for messages and to resolve texture_dir).
World parseWorld(const std::string& jsonText, const std::filesystem::path& file);

}  // namespace visnav::sim
