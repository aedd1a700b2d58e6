#pragma once
// The fuzz input as a file, for parsers that take a path: one scratch file per process in
// $TMPDIR, rewritten for every input (the parsers read it whole and close it).

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace fuzz {

/// $TMPDIR/visnav-fuzz-<pid><suffix>. The fixed-seed gate (dev.sh fuzz-gate) gives each fuzzer
/// a private $TMPDIR of its own and sets VISNAV_FUZZ_GATE=1: the name is then the same in
/// every run, so nothing the parsers see (an error message's length, SQLite's journal name)
/// differs between two runs with the same seed.
inline bool inGate() {
  const char* gate = std::getenv("VISNAV_FUZZ_GATE");
  return gate && *gate;
}

inline std::filesystem::path scratchPath(const std::string& suffix) {
  const char* dir = std::getenv("TMPDIR");
  const std::string stem = inGate() ? "gate" : std::to_string(::getpid());
  return std::filesystem::path(dir && *dir ? dir : "/tmp") / ("visnav-fuzz-" + stem + suffix);
}

class ScratchFile {
 public:
  explicit ScratchFile(const std::string& suffix) : path_(scratchPath(suffix)) {}
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) std::abort();
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path_;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace fuzz
