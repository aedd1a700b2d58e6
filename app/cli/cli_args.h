#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace visnav::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "--name value" options and "--flag" switches after a subcommand; unknown ones are errors.
class CliArgs {
 public:
  /// valueOptions take a value, flags do not.
  CliArgs(const std::vector<std::string>& args, const std::vector<std::string>& valueOptions,
          const std::vector<std::string>& flags);
  std::optional<std::string> value(const std::string& name) const;
  bool flag(const std::string& name) const;
  std::uint64_t unsignedValue(const std::string& name, std::uint64_t fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> flags_;
  std::vector<std::string> positional_;
};

}  // namespace visnav::cli
