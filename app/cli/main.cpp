// visnav-cli: the headless front end (demo, bench, plugins). Thin: parse, wire, run.

#include <sqlite3.h>
#include <Eigen/Core>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <opencv2/core/version.hpp>
#include <thread>

#include "commands.h"
#include "visnav/hardware/plugin_abi.h"

namespace {

constexpr const char* kUsage = R"(usage: visnav-cli <command> [options]

commands:
  --version, version        print versions and exit
  demo [options]            drive the simulated robot through a drive script, print a summary
      --drive-script FILE   timed twist commands (docs/drive-script.md; default: resources/scripts/default_drive.json)
      --world FILE          world file (docs/world-format.md; default: resources/worlds/default.json)
      --seed N              seed of every random number (default 1)
      --json OUT            write the result as JSON (docs/cli.md)
      --database FILE       operator database (default: $XDG_DATA_HOME/VisNav/visnav/visnav.db)
      --snapshot DIR        save the last image of each camera as DIR/<camera>.png
      --realtime            pace the engine by the wall clock instead of lock-step
      --no-render           kinematics only, no cameras
  mission --world office --demo docking [--seed S] [--json OUT] [--database FILE] [--time-limit S]
          [--from NODE] [--to NODE] [--without B1,B2] [--homing moments|polar] [--no-behaviours]
          [--trace] [--engage-matches N] [--engage-percent P]
          [--align "cereal box"|"tea box" [--on-table OBJECT|none]]
                            teach the docking route by a scripted drive, then run the mission with
                            the executor from the seed's start offset (docs/cli.md, docs/missions.md);
                            --align: then align the arm's gripper with the object on the table
                            (docs/mobile-manipulation.md); exits 3 when the robot does not arrive
                            or the gripper is not aligned
  bench engine [--json OUT] [--check] [--cycles N]
                            render and engine-cycle benchmark; --check exits 4 below target
  bench servo [--json OUT] [--check]
                            servo scenarios and the 100-start robustness sets (docs/benchmarks.md)
  servo --scenario FILE [--controller moments|ibvs|virtual-plane] [--ibvs-depth desired|current|mean]
        [--json OUT] [--no-trace]
                            one closed-loop servo run on the projected-feature camera
                            (docs/servo-scenarios.md); exits 3 when it does not converge
  tune --scenario FILE [--json OUT] [--resume STATE] [--budget N] [--seed S] [--plain] [--sigma X]
                            gain tuning of the moments controller by model-assisted CMA-ES, cost of
                            eq. 5.24 over the scenario's tuning starts; progress on stderr, state
                            written after every generation (docs/cli.md)
  bench navigation [--parts LIST] [--seed S] [--starts N] [--json OUT] [--check]
                            visual navigation and missions: docking, homing, obstacles, doors, cycle
  bench viewgraph [--parts scenes,pose,manipulation] [--seed S] [--runs N] [--seeds N]
          [--starts N] [--json OUT] [--check]
                            global servoing: cost model, ORVS / FCRVS / DBRVS per scene,
                            limit cycles with and without hysteresis, look-then-move pose,
                            dock + align missions (--starts, default 10) (docs/benchmarks.md)
  bench tune [--json OUT] [--check] [--budget N]
                            hand-tuned vs tuned gains, plain vs model-assisted CMA-ES
  bench faults [--json OUT] [--check] [--injections N] [--only WORDS]
                            fault injection on the wall clock: stop time per fault (docs/safety.md);
                            --check exits 4 if a p99 stop exceeds 100 ms or an outcome is wrong
  record FOLDER [--run corridor|docking] [--seconds S] [--seed N] [--offset M] [--json OUT]
         [--lateral M] [--heading DEG]
                            record a run of the rendered simulator to FOLDER (docs/recording.md):
                            corridor centering (start M m off the centre line, default 0.4; 10 s)
                            or the docking leg (1 m behind the dock, --lateral 0.1 m, --heading
                            5 deg; until docked, at most S = 40 s)
  replay FOLDER [--speed X] [--seek S] [--lateral-gain K] [--heading-gain K]
         [--set NAME=V[,NAME=V]] [--json OUT] [--check]
                            replay a recording as hardware: its controller recomputes on the
                            recorded inputs (lock-step, or X = 0.25-8 x the recorded pace), its
                            commands compared with the recorded ones; --check exits 3 if they
                            differ by more than 1e-9; --set replaces docking controller settings
  plugins                   list the hardware plugins found
  hardware check PROFILE [--seconds S] [--json OUT]
                            open the devices of a hardware profile (docs/hardware.md), run the
                            engine with actuators at zero, report each device; exits 5 on a fault
  map list [--database DB]   the maps of the operator database (default as for demo)
  map export MAP --out FILE [--database DB]
                            one map (id or name) with its views, features and runs as one file
  map import FILE [--name NAME] [--database DB]
                            a map file checked whole, then added under a new id (docs/cli.md);
                            a broken file is refused and the database is left unchanged
  calibrate mirror IMAGE... [--max-elevation DEG] [--min-elevation DEG] [--json OUT]
                            the omni mirror's image circle and its "mirror" settings
                            (docs/calibration.md); exits 3 when the images hold no disc
  calibrate hand-eye PAIRS.json [--method park|tsai|horaud|andreff|daniilidis] [--out FILE]
        [--parent-frame tool0] [--child-frame camera_link]
                            camera-to-tool extrinsics from pose pairs (docs/calibration.md);
                            exits 3 on degenerate motions
  viewgraph train [--scene globe|cylinder|cuboid] [--runs N] [--seed S] [--held-out F] [--out MODEL] [--json OUT] [--database DB]
                            record servo runs over the scene's reference views, train the cost
                            model with and without the control criteria, print tables 6.1 and
                            6.2 (docs/viewgraph.md); progress on stderr

Ctrl-C (SIGINT) or SIGTERM: emergency stop, then a clean shutdown.
)";

void printVersion() {
  std::cout << "visnav-cli " << VISNAV_VERSION << "\n"
            << "  OpenCV " << CV_VERSION << ", Eigen " << EIGEN_WORLD_VERSION << "."
            << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION << ", SQLite "
            << sqlite3_libversion() << ", plugin ABI " << VISNAV_PLUGIN_ABI_VERSION << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  // SIGINT/SIGTERM are taken by a watcher thread (sigwait), not an async handler: every
  // thread started after this inherits the blocked mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::atomic<bool> interrupted{false}, done{false};
  const std::string cmd = args[0];
  // The commands that drive an engine stop it on a signal (emergency stop, then a clean exit).
  // The others (bench, servo, tune, replay, map, calibrate: simulated or in-process devices
  // only) have nothing to stop: the signal ends them at once, before any result is written
  // (results are written whole or not at all). A second signal ends any command at once.
  const bool stopsOnSignal =
      cmd == "demo" || cmd == "mission" || cmd == "record" || cmd == "hardware";
  std::thread watcher([&] {
    const timespec timeout{0, 100'000'000};
    while (!done.load()) {
      const int sig = sigtimedwait(&signals, nullptr, &timeout);
      if (sig <= 0) continue;
      if (!stopsOnSignal || interrupted.load()) {
        std::cerr << "visnav-cli: signal received: " << cmd << " interrupted, nothing written\n";
        std::_Exit(128 + sig);
      }
      std::cerr << "visnav-cli: signal received: emergency stop\n";
      interrupted = true;
    }
  });
  int rc = 0;
  try {
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (cmd == "--version" || cmd == "version") {
      printVersion();
    } else if (cmd == "demo") {
      rc = visnav::cli::demoCommand(rest, interrupted);
    } else if (cmd == "mission") {
      rc = visnav::cli::missionCommand(rest, interrupted);
    } else if (cmd == "bench") {
      rc = visnav::cli::benchCommand(rest);
    } else if (cmd == "servo") {
      rc = visnav::cli::servoCommand(rest);
    } else if (cmd == "tune") {
      rc = visnav::cli::tuneCommand(rest);
    } else if (cmd == "record") {
      rc = visnav::cli::recordCommand(rest, interrupted);
    } else if (cmd == "replay") {
      rc = visnav::cli::replayCommand(rest);
    } else if (cmd == "plugins") {
      rc = visnav::cli::pluginsCommand(rest);
    } else if (cmd == "hardware") {
      rc = visnav::cli::hardwareCommand(rest, interrupted);
    } else if (cmd == "map") {
      rc = visnav::cli::mapCommand(rest);
    } else if (cmd == "calibrate") {
      rc = visnav::cli::calibrateCommand(rest);
    } else if (cmd == "viewgraph") {
      rc = visnav::cli::viewgraphCommand(rest);
    } else {
      throw visnav::cli::UsageError("unknown command '" + cmd + "'");
    }
  } catch (const visnav::cli::UsageError& e) {
    std::cerr << "visnav-cli: " << e.what() << "\n" << kUsage;
    rc = 2;
  } catch (const std::exception& e) {
    std::cerr << "visnav-cli: " << e.what() << "\n";
    rc = 1;
  }
  done = true;
  watcher.join();
  return rc;
}
