#include "faults_bench_mission.h"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "bench_statistics.h"
#include "mission_host.h"
#include "visnav/engine/engine.h"
#include "visnav/faults/fault_devices.h"
#include "visnav/faults/wall_wait.h"
#include "visnav/navigation/behaviour.h"
#include "visnav/store/map_repository.h"

namespace visnav::bench {

namespace {

using namespace std::chrono_literals;
using faults::Steady;
using faults::waitFor;
using mission::isDriving;
using mission::MissionState;
using MsD = std::chrono::duration<double, std::milli>;

const char* const kFrozen = "camera freezes mid-mission";
const char* const kJump = "odometry jumps 1 m mid-mission";
const char* const kStale = "odometry stale mid-mission";

/// A layer that drives forward at 0.2 m/s and never finishes: the mission stays on its edge.
class Forward final : public navigation::Behaviour {
 public:
  std::string name() const override { return "forward"; }
  navigation::BehaviourOutput step(const navigation::BehaviourInput&) override {
    navigation::BehaviourOutput o;
    o.active = true;
    o.twist = {0.2, 0.0};
    o.reason = "bench: forward";
    return o;
  }
  void reset() override {}
};

class ForwardFactory final : public mission::EdgeBehaviourFactory {
 public:
  mission::EdgeStack edgeStack(const navigation::RouteLeg&, store::NodeType) override {
    return make();
  }
  mission::EdgeStack finalHomingStack(const store::NodeRecord&) override { return make(); }

 private:
  static mission::EdgeStack make() {
    return {std::make_shared<navigation::SubsumptionArbiter>(
                std::vector<std::shared_ptr<navigation::Behaviour>>{std::make_shared<Forward>()}),
            {}};
  }
};

/// Wall-clock engine (the bench configuration of docs/safety.md) with the fault devices and a
/// mission on nodes a -> b -> c of a map in a scratch database (runs stored).
struct MissionRig {
  std::filesystem::path dir;
  std::vector<std::int64_t> nodes;
  std::shared_ptr<faults::FaultBase> base = std::make_shared<faults::FaultBase>();
  std::shared_ptr<faults::FaultCamera> camera =
      std::make_shared<faults::FaultCamera>("camera-front");
  std::unique_ptr<engine::Engine> engine;
  std::shared_ptr<app::MissionHost> host;
  std::atomic<std::int64_t> seenNode{0};

  MissionRig() {
    dir = std::filesystem::temp_directory_path() /
          ("visnav-bench-faults-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto db = dir / "missions.visnav";
    std::filesystem::remove(db);
    std::int64_t mapId = 0;
    app::MissionSetup setup;
    {
      auto d = store::Database::open(db);
      store::MapRepository maps(d);
      mapId = maps.createMap("bench");
      for (int i = 0; i < 3; ++i) {
        store::NodeRecord n;
        n.mapId = mapId;
        n.type = store::NodeType::Corridor;
        n.name = std::string(1, char('a' + i));
        n.pose = {0.0, 1.5 * i, 0.0};
        nodes.push_back(maps.addNode(n));
      }
      for (int i = 0; i < 2; ++i) {
        store::EdgeRecord e;
        e.mapId = mapId;
        e.fromNode = nodes[std::size_t(i)];
        e.toNode = nodes[std::size_t(i + 1)];
        e.type = store::EdgeType::Corridor;
        maps.addEdge(e);
      }
      setup.map = maps.graph(mapId);
    }
    seenNode = nodes[0];
    engine::EngineConfig cfg;
    cfg.deviceDeadline = 50ms;
    cfg.cameraDeadline = 50ms;
    cfg.cameraSilence = 60ms;
    cfg.odometrySilence = 60ms;
    cfg.overrunFactor = 2.0;
    engine::DeviceSet d;
    d.base = base;
    d.cameras.push_back(camera);
    engine = std::make_unique<engine::Engine>(cfg, std::make_shared<hardware::WallClock>(),
                                              std::move(d));
    host = std::make_shared<app::MissionHost>(*engine);
    app::MissionHost::addTask(host, *engine);
    engine->addTask("localization", 200ms,
                    [this, seq = std::uint64_t(0)](const engine::CycleContext& c) mutable {
                      auto l = std::make_shared<navigation::LocalizationStatus>();
                      l->state = navigation::LocalizationState::AtNode;
                      l->node = seenNode.load();
                      l->sequence = ++seq;
                      c.products.put<navigation::LocalizationStatus>("localization", std::move(l));
                    });
    setup.factory = std::make_shared<ForwardFactory>();
    setup.database = db;
    setup.settings.arriveOnLocalization = false;
    setup.settings.edgeTimeout = 1e6;
    setup.settings.odometryStaleSeconds = 0.2;
    host->install(std::move(setup));
  }
  ~MissionRig() {
    camera->thaw();
    engine->stop();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::shared_ptr<const mission::MissionStatus> status() const {
    return engine->telemetry()->products.get<mission::MissionStatus>(app::kMissionProduct);
  }
  MissionState state() const {
    const auto s = status();
    return s ? s->state : MissionState::Idle;
  }
  int logged(const std::string& what) const {
    int n = 0;
    if (const auto s = status())
      for (const auto& e : s->events) n += e.text.find(what) != std::string::npos ? 1 : 0;
    return n;
  }
  bool driving() const { return state() == MissionState::Traversing && faults::moving(*base); }
  int motionSince(Steady::time_point since) {
    int n = 0;
    for (const auto& e : base->log()) n += e.wall >= since && e.cmd.v != 0.0 ? 1 : 0;
    return n;
  }
};

/// One injection of `name`; empty when the outcome was right, else what was wrong. Sets the
/// stop (injection -> first zero at the base) and pause (injection -> mission paused) times.
std::string injectOnce(MissionRig& rig, const std::string& name, double& stopMs, double& pauseMs,
                       int& spurious) {
  // A spurious fault since the last injection (see below) paused it: the operator confirms.
  for (int attempt = 0; attempt < 10 && !waitFor([&] { return rig.driving(); }, 1000ms);
       ++attempt) {
    ++spurious;
    rig.host->mission()->resume();
  }
  if (!rig.driving()) return "the mission did not drive";
  Steady::time_point at;
  if (name == kFrozen) {
    rig.camera->freezeNextGrab();
    at = rig.camera->waitFrozen();
  } else if (name == kJump) {
    at = Steady::now();
    rig.base->jump(1.0);
  } else {
    at = Steady::now();
    rig.base->setStale(true);
  }
  if (!waitFor([&] { return rig.base->firstZeroAfter(at).has_value(); }, 1000ms))
    return "no zero command reached the base";
  stopMs = MsD(rig.base->firstZeroAfter(at)->wall - at).count();
  const int relocalized = rig.logged("relocalized");
  if (name != kFrozen && !waitFor([&] { return rig.logged("relocalized") > relocalized; }))
    return "did not relocalize";
  if (!waitFor([&] { return rig.state() == MissionState::Paused; }, 2000ms, 1ms))
    return "the mission did not pause";
  pauseMs = MsD(Steady::now() - at).count();
  const auto zero = rig.base->firstZeroAfter(at)->wall;
  // The operator confirms while the fault persists: refused (a jump is over at once).
  if (name != kJump) {
    const int refused = rig.logged("resume refused");
    rig.host->mission()->resume();
    if (!waitFor([&] { return rig.logged("resume refused") > refused; }))
      return "a confirmation during the fault was not refused";
  }
  // The fault is undone; nothing resumes by itself.
  if (name == kFrozen) rig.camera->thaw();
  if (name == kStale) rig.base->setStale(false);
  std::this_thread::sleep_for(300ms);
  // (Lost is no resumption: a spurious base deadline miss meanwhile left the odometry stale, and
  // the mission relocalizes; the confirmations below bring it back.)
  if (isDriving(rig.state())) return "resumed without the operator";
  if (rig.motionSince(zero + 1ms) != 0) return "the base moved while the mission was paused";
  // The operator confirms until it drives: on a loaded machine a device worker may miss its
  // 50 ms deadline right after (a new, spurious fault: the mission pauses again, correctly),
  // counted in `spurious`, as the engine rows' operator resumes again (docs/safety.md).
  for (int attempt = 0; attempt < 10; ++attempt) {
    rig.host->mission()->resume();
    if (waitFor([&] { return rig.driving(); }, 1000ms)) return {};
    ++spurious;
  }
  const auto st = rig.status();
  return "did not drive again after 10 confirmations (mission " +
         std::string(mission::stateName(rig.state())) + ": " + (st ? st->reason : "") +
         "; engine: " + rig.engine->telemetry()->stopReason + ")";
}

}  // namespace

std::vector<std::string> missionFaultNames() {
  return {kFrozen, kJump, kStale};
}

nlohmann::json measureMissionFault(const std::string& name, int injections) {
  MissionRig rig;
  rig.engine->start();
  rig.host->mission()->launch({rig.nodes[2]});
  std::vector<double> stops, pauses;
  std::string wrong;
  int done = 0, spurious = 0;
  for (; done < injections && wrong.empty(); ++done) {
    double stop = -1, pause = -1;
    wrong = injectOnce(rig, name, stop, pause, spurious);
    if (wrong.empty()) {
      stops.push_back(stop);
      pauses.push_back(pause);
    }
  }
  nlohmann::json row;
  row["fault"] = name;
  row["injections"] = stops.size();
  row["stop_ms"] = percentile(stops, 0.99);
  row["stop_ms_p50"] = percentile(stops, 0.5);
  row["stop_ms_p99"] = percentile(stops, 0.99);
  row["stop_ms_max"] = stops.empty() ? 0.0 : *std::max_element(stops.begin(), stops.end());
  row["paused_ms_p99"] = percentile(pauses, 0.99);
  row["paused_ms_max"] = pauses.empty() ? 0.0 : *std::max_element(pauses.begin(), pauses.end());
  row["spurious_faults"] = spurious;  ///< confirmations repeated after a new fault
  row["min_rate_hz"] = faults::cyclesPerSecond(*rig.engine, 300ms);
  if (!wrong.empty())
    row["outcome"] = "WRONG after " + std::to_string(done) + " injections: " + wrong;
  else if (name == kFrozen)
    row["outcome"] =
        "stopped, mission paused ('safe stop: camera-front: grab missed its deadline'), "
        "resumed only after the camera was back and the operator confirmed";
  else
    row["outcome"] = std::string("stopped, relocalized ('") +
                     (name == kJump ? "odometry jumped" : "odometry stale") +
                     "'), paused until the operator confirmed";
  row["ok"] = wrong.empty() && static_cast<int>(stops.size()) == injections;
  rig.engine->stop();
  return row;
}

}  // namespace visnav::bench
