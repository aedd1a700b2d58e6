// visnav-cli record / replay (issue 9, docs/recording.md, docs/cli.md): record a seeded
// corridor-centering or docking run of the rendered simulator, and replay a recording as
// hardware with its controller recomputing on the recorded inputs, comparing its commands with
// the recorded ones.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app_paths.h"
#include "commands.h"
#include "recorded_corridor.h"
#include "recorded_docking.h"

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

namespace {

/// `record --run docking`: the final docking leg (sec. 4.4.1), summary printed like the corridor's.
int recordDocking(const CliArgs& a, const std::atomic<bool>& interrupted) {
  bench::DockingRecordOptions o;
  o.folder = folderArgument(a, "record");
  o.seconds = number(a, "seconds").value_or(40.0);
  o.seed = a.unsignedValue("seed", 1);
  o.lateral = number(a, "lateral").value_or(0.1);
  o.headingDeg = number(a, "heading").value_or(5.0);
  if (!(o.seconds > 0 && o.seconds <= 600)) throw UsageError("record: --seconds must be 0-600");
  if (!(std::abs(o.lateral) <= 0.3))
    throw UsageError("record: --lateral must be within +-0.3 m of the docking line");
  if (!(std::abs(o.headingDeg) <= 20))
    throw UsageError("record: --heading must be within +-20 deg of the docking heading");
  if (a.value("offset"))
    throw UsageError("record: --offset is corridor centering's; see --lateral");
  o.worldFile = app::defaultWorldFile();
  o.workDir = fs::temp_directory_path() / ("visnav-record-" + std::to_string(getpid()));
  o.interrupt = &interrupted;
  nlohmann::json result;
  try {
    result = bench::recordDockingRun(o);
  } catch (...) {
    fs::remove_all(o.workDir);
    throw;
  }
  fs::remove_all(o.workDir);
  std::printf(
      "VisNav record: docking (controller (a) on the station's markers), %s after %.1f s "
      "simulated (seed %llu, start %.2f m lateral, %.1f deg)\n  folder           %s\n  size      "
      "       %.1f MB, %llu frames, %llu dropped, %llu index lines\n  final error      lateral "
      "%.3f m, heading %.2f deg (ground truth, simulator only)\n",
      result["outcome"].get<std::string>().c_str(), result["simulated_s"].get<double>(),
      static_cast<unsigned long long>(o.seed), o.lateral, o.headingDeg, o.folder.string().c_str(),
      result["bytes"].get<double>() / 1e6, result["frames_written"].get<unsigned long long>(),
      result["frames_dropped"].get<unsigned long long>(),
      result["index_lines"].get<unsigned long long>(), result["lateral_error_m"].get<double>(),
      result["heading_error_deg"].get<double>());
  if (result["interrupted"].get<bool>())
    std::printf("  interrupted      the recording is closed and complete\n");
  if (auto out = a.value("json")) writeJson(*out, result);
  return 0;
}

/// "name=value[,name=value...]" of `replay --set`.
std::map<std::string, double> settingsArgument(const std::string& text) {
  std::map<std::string, double> out;
  std::size_t from = 0;
  while (from <= text.size()) {
    const auto comma = std::min(text.find(',', from), text.size());
    const auto item = text.substr(from, comma - from);
    const auto eq = item.find('=');
    std::size_t used = 0;
    double v = 0;
    try {
      if (eq != std::string::npos && eq > 0) v = std::stod(item.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (eq == std::string::npos || eq == 0 || used == 0 || used != item.size() - eq - 1)
      throw UsageError("--set " + text + ": expected name=number[,name=number...]");
    out[item.substr(0, eq)] = v;
    from = comma + 1;
  }
  return out;
}

int replayDocking(const CliArgs& a, const std::string& folder) {
  if (a.value("lateral-gain") || a.value("heading-gain"))
    throw UsageError("replay: " + folder +
                     " is a docking run; --lateral-gain / --heading-gain are corridor "
                     "centering's (use --set, e.g. --set k1=0.45)");
  bench::DockingReplayOptions o;
  o.folder = folder;
  o.speed = number(a, "speed");
  o.seekSeconds = number(a, "seek");
  if (auto s = a.value("set")) o.set = settingsArgument(*s);
  const auto r = bench::replayDockingRun(o);
  constexpr double kTolerance = 1e-9;
  const bool reproduced = r.reproduced(kTolerance);
  const auto& c = r.commands;
  std::printf(
      "VisNav replay: %s (%s, docking controller (a), k1 %.3g, k_bearing %.3g), from %.3f s\n  "
      "cycles           %llu, %llu frames in %.2f s wall (%.1f frames/s)\n  commands         %zu "
      "twists, %zu pan-tilt rates compared with the recording\n  max |difference| v %.3g m/s, "
      "omega %.3g rad/s, pan %.3g, tilt %.3g rad/s\n  recorded max     v %.3g m/s, omega %.3g "
      "rad/s, pan %.3g, tilt %.3g rad/s\n  controller steps %zu compared, %zu with another "
      "winning layer; gaze max |difference| pan %.3g, tilt %.3g rad\n  reproduced       %s "
      "(tolerance %.0e)\n",
      o.folder.string().c_str(), o.speed ? "paced" : "lock-step", r.controller.k1,
      r.controller.kBearing, r.startSeconds, static_cast<unsigned long long>(r.cycles),
      static_cast<unsigned long long>(r.framesReplayed), r.wallSeconds, r.framesPerSecond, c.twists,
      c.rates, c.maxAbsV, c.maxAbsOmega, c.maxAbsPanRate, c.maxAbsTiltRate, c.recordedMaxV,
      c.recordedMaxOmega, c.recordedMaxPanRate, c.recordedMaxTiltRate, r.steps, r.layerMismatches,
      r.maxAbsOutputPan, r.maxAbsOutputTilt, reproduced ? "yes" : "no", kTolerance);
  if (!r.stopReason.empty()) std::printf("  stopped          %s\n", r.stopReason.c_str());
  if (auto out = a.value("json")) {
    auto k = bench::toJson(r);
    k["reproduced"] = reproduced;
    k["tolerance"] = kTolerance;
    writeJson(*out, k);
  }
  if (!r.stopReason.empty()) return 5;
  return a.flag("check") && !reproduced ? 3 : 0;
}

}  // namespace

int recordCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted) {
  const CliArgs a(args, {"run", "seconds", "seed", "offset", "lateral", "heading", "json"}, {});
  const auto run = a.value("run").value_or("corridor");
  if (run == "docking") return recordDocking(a, interrupted);
  if (run != "corridor")
    throw UsageError("record: --run " + run + ": expected corridor or docking");
  if (a.value("lateral") || a.value("heading"))
    throw UsageError("record: --lateral / --heading are the docking run's (--run docking)");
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
  const CliArgs a(args, {"speed", "seek", "lateral-gain", "heading-gain", "set", "json"},
                  {"check"});
  const auto folder = folderArgument(a, "replay");
  if (a.value("speed")) {
    const auto speed = number(a, "speed");
    if (!(*speed >= 0.25 && *speed <= 8.0)) throw UsageError("replay: --speed must be 0.25-8");
  }
  if (bench::isDockingRecording(folder)) return replayDocking(a, folder);
  if (a.value("set"))
    throw UsageError(
        "replay: --set is the docking run's; corridor centering takes "
        "--lateral-gain / --heading-gain");
  bench::CorridorReplayOptions o;
  o.folder = folder;
  o.speed = number(a, "speed");
  o.seekSeconds = number(a, "seek");
  o.lateralGain = number(a, "lateral-gain");
  o.headingGain = number(a, "heading-gain");
  const auto r = bench::replayCorridorRun(o);
  const auto j = bench::toJson(r);
  constexpr double kTolerance = 1e-9;
  const bool reproduced = r.reproduced(kTolerance);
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
