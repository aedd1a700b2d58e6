// libFuzzer target: recordings (core/recording, docs/recording.md), read as `visnav-cli replay`
// does. The input is a manifest and an index separated by a line "---"; they are written into a
// scratch recording folder holding one (empty) frame file per camera name "omni" and "pantilt"
// (cameras/<name>/00000000.png). Any input must give a Recording or a RecordingError; a
// recording that loads must have every stream in time order, and the replayed devices must
// answer a call at any time with a recorded sample (or a RecordingError).
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "scratch_file.h"
#include "visnav/recording/recording.h"
#include "visnav/recording/replay_provider.h"

namespace {

/// The scratch recording folder in $TMPDIR, removed at exit.
struct ScratchFolder {
  std::filesystem::path path;
  ScratchFolder() {
    path = fuzz::scratchPath(".recording");
    for (const char* camera : {"omni", "pantilt"}) {
      std::filesystem::create_directories(path / "cameras" / camera);
      std::ofstream(path / "cameras" / camera / "00000000.png");
    }
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

template <class S>
void checkOrder(const std::vector<S>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i].t < v[i - 1].t) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace visnav;
  namespace fs = std::filesystem;
  static const ScratchFolder scratch;
  const fs::path& dir = scratch.path;
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto cut = input.find("\n---\n");
  std::ofstream(dir / recording::kManifestFile, std::ios::binary | std::ios::trunc)
      << input.substr(0, cut);
  std::ofstream(dir / recording::kIndexFile, std::ios::binary | std::ios::trunc)
      << (cut == std::string::npos ? std::string() : input.substr(cut + 5));
  std::shared_ptr<const recording::Recording> rec;
  try {
    rec = recording::Recording::open(dir);
  } catch (const recording::RecordingError&) {
    return 0;
  }
  checkOrder(rec->odometry());
  checkOrder(rec->panTilt());
  checkOrder(rec->twists());
  checkOrder(rec->rates());
  checkOrder(rec->telemetry());
  recording::ReplayProvider provider(rec);
  for (const auto t : {rec->start(), rec->end(), rec->start() - hardware::Time(1),
                       rec->end() + hardware::Time(1'000'000'000)}) {
    try {
      if (auto base = provider.mobileBase()) {
        const auto o = base->readOdometry(t);
        const auto i = recording::sampleAt(rec->odometry(), t);
        if (i && rec->odometry()[*i].odometry.stamp != o.stamp) std::abort();
      }
      if (auto pt = provider.panTilt()) pt->read(t);
    } catch (const recording::RecordingError&) {
    }
  }
  return 0;
}
