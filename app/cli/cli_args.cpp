#include "cli_args.h"

#include <algorithm>

namespace visnav::cli {

CliArgs::CliArgs(const std::vector<std::string>& args, const std::vector<std::string>& valueOptions,
                 const std::vector<std::string>& flags) {
  auto has = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) {
      positional_.push_back(a);
      continue;
    }
    const std::string name = a.substr(2);
    if (has(valueOptions, name)) {
      if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
      values_[name] = args[++i];
    } else if (has(flags, name)) {
      flags_.push_back(name);
    } else {
      throw UsageError("unknown option " + a);
    }
  }
}

std::optional<std::string> CliArgs::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

bool CliArgs::flag(const std::string& name) const {
  return std::find(flags_.begin(), flags_.end(), name) != flags_.end();
}

std::uint64_t CliArgs::unsignedValue(const std::string& name, std::uint64_t fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const auto n = std::stoull(*v, &used);
    if (used != v->size()) throw std::invalid_argument(*v);
    return n;
  } catch (const std::exception&) {
    throw UsageError("option --" + name + ": expected a non-negative integer, got '" + *v + "'");
  }
}

}  // namespace visnav::cli
