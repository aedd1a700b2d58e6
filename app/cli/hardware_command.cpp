// visnav-cli hardware check PROFILE: open every device a hardware profile names, run the engine
// with all actuators at zero for a few seconds, and report each device's state, call rate and
// latency (docs/hardware.md). Exit 0 when every device stayed healthy, 5 when one faulted.

#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "commands.h"
#include "profile_session.h"

namespace visnav::cli {

int hardwareCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted) {
  const CliArgs a(args, {"seconds", "json"}, {});
  if (a.positional().size() != 2 || a.positional()[0] != "check")
    throw UsageError("usage: visnav-cli hardware check PROFILE [--seconds S] [--json OUT]");
  const double seconds = a.value("seconds") ? std::stod(*a.value("seconds")) : 3.0;
  if (!(seconds > 0 && seconds <= 3600))
    throw UsageError("--seconds: expected a number in (0, 3600]");
  engine::EngineConfig config;
  auto session = app::openProfileSession(a.positional()[1], config);
  auto& eng = *session.engine;
  eng.start();
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until && !interrupted.load() && eng.running())
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (interrupted.load()) eng.emergencyStop();
  const auto t = eng.telemetry();
  eng.stop();
  nlohmann::json out;
  out["profile"] = session.profile.name;
  out["roles"] = session.roles;
  out["cycle_rate_hz"] = t->rateHz;
  bool healthy = !t->safeStop;
  std::cout << "profile "
            << (session.profile.name.empty() ? a.positional()[1] : session.profile.name)
            << ": engine at " << t->rateHz << " Hz\n";
  for (const auto& d : t->devices) {
    const double rate = d.calls / seconds;
    const bool ok = d.state == engine::DeviceState::Ok;
    healthy = healthy && ok;
    std::cout << "  " << d.name << ": " << (ok ? "ok" : "FAULT") << ", " << rate
              << " calls/s, last call " << d.lastCallMs << " ms" << (ok ? "" : " — " + d.message)
              << "\n";
    out["devices"].push_back({{"name", d.name},
                              {"ok", ok},
                              {"message", d.message},
                              {"calls_per_s", rate},
                              {"last_call_ms", d.lastCallMs}});
  }
  for (const auto& f : t->frames)
    out["frames"].push_back({{"camera", f.camera},
                             {"sequence", f.frame.sequence},
                             {"width", f.frame.image.cols},
                             {"height", f.frame.image.rows}});
  if (t->safeStop) std::cout << "  safe stop: " << t->stopReason << "\n";
  out["healthy"] = healthy;
  if (const auto json = a.value("json")) writeJson(*json, out);
  return healthy ? 0 : 5;
}

}  // namespace visnav::cli
