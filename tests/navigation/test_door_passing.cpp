// Door passing (thesis sec. 3.2 c, issue 7 item 5 and acceptance "Closed door") closed-loop in
// the rendered default world (sim-osg, lock-step, seeded; bench/reactive_scenario.h): the
// behaviour sees odometry, the omni image and the perception frame only; the crossing of the
// door plane, collisions and the final pose come from the SimulatorOracle.

#include <QtTest>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "reactive_scenario.h"
#include "visnav/navigation/door_passing.h"
#include "visnav/navigation/subsumption_arbiter.h"
#include "visnav/sim/world_loader.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace visnav::bench;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::filesystem::path resources() {
  return std::filesystem::path(visnav::build_paths::sourceDir()) / "resources";
}

/// A door of the default world: its plane x = planeX (the corridor wall), centre z.
struct DoorPlace {
  double planeX = 1.2, z = 0.0;
};

struct PassRun {
  ReactiveRun run;
  navigation::DoorPassingPhase phase = navigation::DoorPassingPhase::Search;
  std::string reason;
  double endTime = -1.0;        ///< s, when Done / Failed was first reported
  double crossingOffset = 1e9;  ///< m, true lateral offset from the door centre at the plane
  bool crossed = false;
};

struct PassCase {
  std::string name;
  double x = 0, z = 0, headingDeg = 0;  ///< true start
  DoorPlace door;
  navigation::DoorPassingSettings settings;
  double seconds = 60.0;
  std::uint64_t seed = 1;
};

PassRun runPass(const PassCase& c) {
  const auto world = sim::loadWorld(resources() / "worlds" / "default.json");
  auto behaviour = std::make_shared<navigation::DoorPassing>(world.robot.omni,
                                                             world.robot.omniHeight, c.settings);
  ReactiveScenario sc;
  sc.name = "door-pass-" + c.name;
  sc.worldFile = resources() / "worlds" / "default.json";
  sc.textureDir = resources() / "textures";
  sc.workDir = std::filesystem::temp_directory_path() / "visnav-test-door-passing";
  sc.editWorld = [&](nlohmann::json& w) { setRobotStart(w, c.x, c.z, c.headingDeg); };
  sc.seed = c.seed;
  sc.seconds = c.seconds;
  sc.stack = std::make_shared<navigation::SubsumptionArbiter>(
      std::vector<std::shared_ptr<navigation::Behaviour>>{behaviour});
  PassRun out;
  double lastX = c.x, lastZ = c.z;
  int after = 0;  // observer cycles since Done / Failed: the robot must stay stopped
  sc.done = [&](double x, double z, double) {
    const double side0 = lastX - c.door.planeX, side1 = x - c.door.planeX;
    if (!out.crossed && side0 * side1 <= 0.0 && side0 != side1) {
      const double a = side0 / (side0 - side1);  // interpolate to the plane
      out.crossed = true;
      out.crossingOffset = lastZ + a * (z - lastZ) - c.door.z;
    }
    lastX = x;
    lastZ = z;
    const auto ph = behaviour->phase();
    if (ph == navigation::DoorPassingPhase::Done || ph == navigation::DoorPassingPhase::Failed)
      ++after;
    return after > 10;
  };
  out.run = runReactive(sc);
  out.phase = behaviour->phase();
  out.reason = behaviour->lastReason();
  for (const auto& s : out.run.trace) {
    if (out.endTime < 0 &&
        (s.reason.rfind("through the door", 0) == 0 || s.reason.rfind("door closed", 0) == 0 ||
         s.reason.rfind("no door", 0) == 0 || s.reason.rfind("door not passed", 0) == 0))
      out.endTime = s.time;
  }
  return out;
}

void report(const char* what, const PassRun& r) {
  qInfo(
      "%s: phase %s after %.1f s, crossed %d offset %.3f m, collisions %llu, min clearance "
      "%.3f m, final (%.2f, %.2f, %.0f deg): %s",
      what, navigation::doorPassingPhaseName(r.phase), r.run.seconds, int(r.crossed),
      r.crossingOffset, static_cast<unsigned long long>(r.run.collisions), r.run.minClearance,
      r.run.x, r.run.z, r.run.theta / kDeg, r.reason.c_str());
  for (std::size_t i = 0; i < r.run.trace.size(); i += 5)
    qInfo("  t %.1f (%.2f %.2f %.0f) %s", r.run.trace[i].time, r.run.trace[i].x, r.run.trace[i].z,
          r.run.trace[i].theta / kDeg, r.run.trace[i].reason.c_str());
}

}  // namespace

class TestDoorPassing : public QObject {
  Q_OBJECT
 private slots:
  void failsWithinFailAfterWithoutImages() {
    // No omni image ever (a dead camera, or no door in sight while the base does not move): the
    // behaviour must end Failed at failAfter of clock time, naming it, with finite outputs and a
    // stopped base from then on; never retried.
    navigation::DoorPassingSettings st;
    st.expectedBearing = 1.2;
    st.failAfter = 60.0;
    geometry::ParabolicOmniModel omni;
    navigation::DoorPassing d(omni, 1.4, st);
    double failedAt = -1;
    navigation::BehaviourOutput last;
    for (int i = 0; i <= 700; ++i) {
      navigation::BehaviourInput in;
      in.time = 5.0 + 0.1 * i;  // the clock does not start at 0
      last = d.step(in);
      QVERIFY(std::isfinite(last.twist.v) && std::isfinite(last.twist.omega));
      QVERIFY(last.active);
      if (failedAt < 0 && last.progress == navigation::BehaviourProgress::Failed)
        failedAt = in.time - 5.0;
    }
    qInfo("failed after %.1f s: %s", failedAt, last.reason.c_str());
    QVERIFY(failedAt > 59.9 && failedAt < 60.2);
    QVERIFY2(last.reason.find("60 s") != std::string::npos, last.reason.c_str());
    QCOMPARE(last.twist.v, 0.0);
    QCOMPARE(last.twist.omega, 0.0);
    QCOMPARE(d.phase(), navigation::DoorPassingPhase::Failed);
    d.reset();
    QCOMPARE(d.phase(), navigation::DoorPassingPhase::Search);
  }

  void corridorIntoRoom() {
    // The corridor, door 4 (left, z 16, open: the docking room) ahead-left: the robot drives
    // parallel to the corridor, turns 90 deg towards the door, verifies and passes.
    PassCase c{"corridor-room", 0.0, 13.2, 0.0, {1.2, 16.0}, {}, 60.0, 1};
    c.settings.expectedBearing = std::atan2(1.2, 2.8);
    c.settings.expectedDistance = std::hypot(1.2, 2.8);
    const auto r = runPass(c);
    report("corridor -> room", r);
    QCOMPARE(r.phase, navigation::DoorPassingPhase::Done);
    QVERIFY(r.crossed);
    QVERIFY(std::abs(r.crossingOffset) <= 0.10);
    QCOMPARE(r.run.collisions, std::uint64_t(0));
  }

  void roomToCorridor() {
    // The mission route's door 0: from inside room 0, 1.8 m before the door, facing it (-x),
    // out into the corridor.
    PassCase c{"room-corridor", 3.0, 2.0, -90.0, {1.2, 2.0}, {}, 60.0, 2};
    c.settings.expectedBearing = 0.0;
    c.settings.expectedDistance = 1.8;
    const auto r = runPass(c);
    report("room -> corridor", r);
    QCOMPARE(r.phase, navigation::DoorPassingPhase::Done);
    QVERIFY(r.crossed);
    QVERIFY(std::abs(r.crossingOffset) <= 0.10);
    QCOMPARE(r.run.collisions, std::uint64_t(0));
  }

  void corridorFacingDoor() {
    // The mission route's door 4: the robot in the corridor at z 16 already turned to face the
    // door, 1.2 m from its plane (too close for the omni to see the lintel).
    PassCase c{"corridor-facing", 0.0, 16.0, 90.0, {1.2, 16.0}, {}, 60.0, 3};
    c.settings.expectedBearing = 0.0;
    c.settings.expectedDistance = 1.2;
    const auto r = runPass(c);
    report("corridor facing door 4", r);
    QCOMPARE(r.phase, navigation::DoorPassingPhase::Done);
    QVERIFY(r.crossed);
    QVERIFY(std::abs(r.crossingOffset) <= 0.10);
    QCOMPARE(r.run.collisions, std::uint64_t(0));
  }

  void closedDoorFails() {
    // Door 2 (left, z 9, closed, wood): Failed naming the closed door well within 60 s, the robot
    // stopped in front of it, no collision.
    PassCase c{"closed", 0.0, 6.2, 0.0, {1.2, 9.0}, {}, 70.0, 4};
    c.settings.expectedBearing = std::atan2(1.2, 2.8);
    c.settings.expectedDistance = std::hypot(1.2, 2.8);
    const auto r = runPass(c);
    report("closed door 2", r);
    QCOMPARE(r.phase, navigation::DoorPassingPhase::Failed);
    QVERIFY2(r.reason.find("closed") != std::string::npos, r.reason.c_str());
    QVERIFY(r.endTime > 0 && r.endTime < 60.0);
    QVERIFY(!r.crossed);
    QVERIFY(r.run.x < 1.2 - 0.25);
    QCOMPARE(r.run.collisions, std::uint64_t(0));
    // Stopped: the true pose does not move after the failure was reported.
    for (const auto& s : r.run.trace)
      if (s.time > r.endTime + 0.15) QVERIFY(std::hypot(s.x - r.run.x, s.z - r.run.z) < 0.02);
  }

  void wrongSideDoesNotPassTheDoor() {
    // Negative control of the matching: the corridor -> room start of corridorIntoRoom, but the
    // door expected on the right (mirrored bearing). Door 4 on the left must not be taken; the
    // right wall has no door there, the behaviour ends Failed (no door found, or the next right
    // door, 5 at z 19.5, closed) within 60 s without passing any door or colliding.
    PassCase c{"wrong-side", 0.0, 13.2, 0.0, {1.2, 16.0}, {}, 70.0, 1};
    c.settings.expectedBearing = -std::atan2(1.2, 2.8);
    c.settings.expectedDistance = std::hypot(1.2, 2.8);
    const auto r = runPass(c);
    report("wrong side", r);
    QCOMPARE(r.phase, navigation::DoorPassingPhase::Failed);
    QVERIFY(!r.crossed);
    QVERIFY(std::abs(r.run.x) < 1.2 - 0.2);  // still in the corridor
    QVERIFY(r.endTime > 0 && r.endTime < 60.0);
    QCOMPARE(r.run.collisions, std::uint64_t(0));
  }
};

QTEST_GUILESS_MAIN(TestDoorPassing)
#include "test_door_passing.moc"
