#include "reactive_scenario.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "navigation_schedule.h"
#include "session.h"
#include "visnav/sim/collision_map.h"
#include "visnav/sim/simulation.h"
#include "visnav/vision/perception_pipeline.h"

#include <cstdio>

namespace visnav::bench {

using namespace std::chrono_literals;

double ReactiveRun::firstWin(const std::string& layer) const {
  for (const auto& s : trace)
    if (s.layer == layer) return s.time;
  return -1.0;
}

recording::TelemetryLine telemetryLine(const engine::CycleContext& c,
                                       const app::NavigationDecision& d) {
  recording::TelemetryLine line;
  line.t = c.now;
  line.cycle = c.cycle;
  const auto& dec = d.decision;
  line.source = dec.winner >= 0 ? dec.layers[std::size_t(dec.winner)].name : "none";
  line.twist = dec.output.twist;
  if (dec.output.gaze) {
    line.drivesPanTilt = true;
    line.pan = dec.output.gaze->pan;
    line.tilt = dec.output.gaze->tilt;
  }
  return line;
}

void setRobotStart(nlohmann::json& world, double x, double z, double headingDeg) {
  world["robot"]["start"] = {{"x", x}, {"z", z}, {"heading_deg", headingDeg}};
}

app::SimSessionOptions reactiveSessionOptions(const ReactiveScenario& sc) {
  app::SimSessionOptions o;
  o.engine.stopAfter = hardware::fromSeconds(sc.seconds);
  o.engine.deviceDeadline = 10s;  // lock-step: a loaded machine is no fault
  o.engine.cameraPeriod = 100ms;  // render at the perception rate only
  o.engine.cameraSilence = 0ns;
  o.perception.products.features = false;  // no homing in these runs
  o.perception.products.matches = false;
  o.perception.products.panTiltFlow = false;
  o.perception.flowBaselineFrames = sc.flowBaselineFrames;
  app::NavigationSchedule{}.applyTo(o);
  return o;
}

ReactiveRun runReactive(const ReactiveScenario& sc) {
  nlohmann::json world;
  {
    std::ifstream in(sc.worldFile);
    if (!in) throw std::runtime_error("reactive scenario: cannot read " + sc.worldFile.string());
    in >> world;
  }
  world["texture_dir"] = std::filesystem::absolute(sc.textureDir).string();
  if (sc.editWorld) sc.editWorld(world);
  std::filesystem::create_directories(sc.workDir);
  const auto file = sc.workDir / (sc.name + ".json");
  std::ofstream(file) << world.dump(1);

  app::SimSessionOptions o = reactiveSessionOptions(sc);
  o.world = file;
  o.seed = sc.seed;
  o.recordTo = sc.recordTo;
  o.recordRun = sc.recordRun;
  o.recorder = sc.recorder;
  const app::NavigationSchedule schedule;
  auto session = app::openSimSession(o);
  auto& eng = *session.engine;
  const auto* sim = session.simulation;
  const sim::CollisionMap map(sim->world());
  const double radius = sim->world().robot.radius;

  app::NavigationTaskSet set;
  set.perception = session.perception;
  set.addPerceptionTasks = false;
  set.arbiter = sc.stack ? sc.stack
                         : navigation::makeLayerStack(store::NodeType::Corridor, nullptr, nullptr,
                                                      sc.reactive);
  auto task = app::addNavigationTasks(eng, schedule, set);

  ReactiveRun r;
  double lastDecision = -1.0;
  eng.addTask("observer", 0ns, [&](const engine::CycleContext& c) {
    const auto gt = sim->oracle().groundTruth();
    const double clearance = map.clearance({gt.pose.x, gt.pose.z}) - radius;
    r.minClearance = std::min(r.minClearance, clearance);
    r.collisions = gt.collisions;
    r.collided = r.collided || gt.inCollision || gt.collisions > 0;
    r.odometryCollision = r.odometryCollision || c.odometry.collision;
    r.x = gt.pose.x, r.z = gt.pose.z, r.theta = gt.pose.theta;
    r.seconds = hardware::toSeconds(c.now);
    const auto d = c.products.get<app::NavigationDecision>(app::kNavigationProduct);
    if (d && d->time != lastDecision) {
      lastDecision = d->time;
      if (session.recorder) session.recorder->telemetry(telemetryLine(c, *d));
      ReactiveSample s{d->time, gt.pose.x, gt.pose.z, gt.pose.theta, clearance, "", ""};
      if (d->decision.winner >= 0) {
        const auto& l = d->decision.layers[std::size_t(d->decision.winner)];
        s.layer = l.name;
        s.reason = l.reason;
        ++r.wins[l.name];
      } else {
        s.reason = d->decision.describe();
      }
      if (const auto f = c.products.get<vision::PerceptionFrame>(app::kPerceptionProduct);
          f && f->motion && f->motion->omni) {
        const auto& t = f->motion->ttc;
        char buf[32];
        for (int k = 0; k < t.cols; ++k) {
          std::snprintf(buf, sizeof buf, "%.1f*%.2f%s ", t.columnTtc[std::size_t(k)],
                        t.columnConfidence[std::size_t(k)], t.excluded[std::size_t(k)] ? "x" : "");
          s.columns += buf;
        }
        s.leftVectors = int(f->motion->leftFlow.vectors.size());
        s.rightVectors = int(f->motion->rightFlow.vectors.size());
        s.frontalVectors = int(f->motion->frontalFlow.vectors.size());
      }
      r.trace.push_back(std::move(s));
    }
    if ((sc.done && sc.done(gt.pose.x, gt.pose.z, gt.pose.theta)) ||
        (sc.stopOnCollision && r.collided))
      eng.post(engine::Shutdown{});
  });
  eng.start();
  eng.waitUntilStopped();
  r.safeStop = eng.telemetry()->safeStop;
  r.stopReason = eng.telemetry()->stopReason;
  if (session.recorder) {
    session.recorder->close();
    r.recording = session.recorder->status();
  }
  return r;
}

}  // namespace visnav::bench
