// visnav-cli record / replay (issue 9, docs/recording.md, docs/cli.md): record a seeded
// corridor-centering run of the rendered simulator, and replay a recording as hardware with the
// controller recomputing on the recorded inputs, comparing its commands with the recorded ones.

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app_paths.h"
#include "commands.h"
#include "recorded_corridor.h"

namespace visnav::cli {

namespace fs = std::filesystem;

namespace {

std::optional<double> number(const CliArgs& a, const std::string& name) {
  const auto v = a.value(name);
  if (!v) return std::nullopt;
  try {
    std::size_t used = 0;
    const double d = std::stod(*v, &used);
    if (used == v->size()) return d;
  } catch (const std::exception&) {
  }
  throw UsageError("--" + name + " " + *v + ": expected a number");
}

std::string folderArgument(const CliArgs& a, const char* command) {
  if (a.positional().size() != 1) throw UsageError(std::string(command) + ": expected one FOLDER");
  return a.positional()[0];
}

}  // namespace

int recordCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted) {
  const CliArgs a(args, {"seconds", "seed", "offset", "json"}, {});
  bench::CorridorRecordOptions o;
  o.folder = folderArgument(a, "record");
  o.seconds = number(a, "seconds").value_or(10.0);
  o.offset = number(a, "offset").value_or(0.4);
  o.seed = a.unsignedValue("seed", 1);
  if (!(o.seconds > 0 && o.seconds <= 600)) throw UsageError("record: --seconds must be 0-600");
  if (!(o.offset >= -0.8 && o.offset <= 0.8))
    throw UsageError("record: --offset must be within +-0.8 m of the corridor's centre line");
  const auto work = fs::temp_directory_path() / ("visnav-record-" + std::to_string(getpid()));
  o.paths = {app::defaultWorldFile(), app::resourceDir() / "textures", work};
  nlohmann::json result;
  o.interrupt = &interrupted;  // Ctrl-C: stop, close the recording, print the summary
  try {
    result = bench::recordCorridorRun(o);
  } catch (...) {
    fs::remove_all(work);
    throw;
  }
  fs::remove_all(work);
  std::printf(
      "VisNav record: corridor centering, %.1f s simulated (seed %llu, start %.2f m off the centre "
      "line)\n  folder           %s\n  size             %.1f MB, %llu frames, %llu dropped, %llu "
      "index lines\n  final offset     %.3f m (ground truth, simulator only)\n",
      result["simulated_s"].get<double>(), static_cast<unsigned long long>(o.seed), o.offset,
      o.folder.string().c_str(), result["bytes"].get<double>() / 1e6,
      result["frames_written"].get<unsigned long long>(),
      result["frames_dropped"].get<unsigned long long>(),
      result["index_lines"].get<unsigned long long>(), result["final_offset_m"].get<double>());
  if (result["interrupted"].get<bool>())
    std::printf("  interrupted      at %.2f s simulated; the recording is closed and complete\n",
                result["simulated_s"].get<double>());
  if (auto out = a.value("json")) writeJson(*out, result);
  return 0;
}

int replayCommand(const std::vector<std::string>& args) {
  const CliArgs a(args, {"speed", "seek", "lateral-gain", "heading-gain", "json"}, {"check"});
  bench::CorridorReplayOptions o;
  o.folder = folderArgument(a, "replay");
  o.speed = number(a, "speed");
  o.seekSeconds = number(a, "seek");
  o.lateralGain = number(a, "lateral-gain");
  o.headingGain = number(a, "heading-gain");
  if (o.speed && !(*o.speed >= 0.25 && *o.speed <= 8.0))
    throw UsageError("replay: --speed must be 0.25-8");
  const auto r = bench::replayCorridorRun(o);
  const auto j = bench::toJson(r);
  constexpr double kTolerance = 1e-9;
  const bool reproduced = r.commands.maxAbs() <= kTolerance && r.layerMismatches == 0;
  const auto& c = r.commands;
  char pace[32] = "lock-step";
  if (o.speed) std::snprintf(pace, sizeof pace, "%gx the recorded pace", *o.speed);
  std::printf(
      "VisNav replay: %s (%s, k_y %.3g, k_psi %.3g), from %.3f s\n  cycles           %llu, %llu "
      "frames in %.2f s wall (%.1f frames/s)\n  commands         %zu twists, %zu pan-tilt rates "
      "compared with the recording\n  max |difference| v %.3g m/s, omega %.3g rad/s, pan %.3g, "
      "tilt %.3g rad/s\n  recorded max     v %.3g m/s, omega %.3g rad/s\n  controller steps "
      "%zu compared, %zu with another winning layer\n  reproduced       %s (tolerance %.0e)\n",
      o.folder.string().c_str(), pace, r.lateralGain, r.headingGain, r.startSeconds,
      static_cast<unsigned long long>(r.cycles), static_cast<unsigned long long>(r.framesReplayed),
      r.wallSeconds, r.framesPerSecond, c.twists, c.rates, c.maxAbsV, c.maxAbsOmega,
      c.maxAbsPanRate, c.maxAbsTiltRate, c.recordedMaxV, c.recordedMaxOmega, r.steps,
      r.layerMismatches, reproduced ? "yes" : "no", kTolerance);
  if (!r.stopReason.empty()) std::printf("  stopped          %s\n", r.stopReason.c_str());
  if (auto out = a.value("json")) {
    auto k = j;
    k["reproduced"] = reproduced;
    k["tolerance"] = kTolerance;
    writeJson(*out, k);
  }
  if (!r.stopReason.empty()) return 5;
  return a.flag("check") && !reproduced ? 3 : 0;
}

}  // namespace visnav::cli
