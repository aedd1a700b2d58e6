// TaughtCourse (taught_course.h): the lowest layer of a taught edge drives, by odometry, to where
// the taught poses put the edge's target relative to its start, and turns to the target's taught
// heading, from a session whose odometry frame differs from the teach session's. Control:
// without taught poses it is plain constant velocity and keeps its heading. The edges of one run
// share a course frame (course_frame.h): an edge ended short of its node does not shift the next
// (control: a frame per edge does), and homing's arrival places the frame again. A standoff ends
// the course short with Done; a frame oriented by the start heading keeps the route (control:
// one placed as if the robot stood on the taught pose); the zone around a node gates layers.
#include <QtTest>
#include <cmath>

#include "visnav/geometry/planar_transform.h"
#include "visnav/navigation/course_frame.h"
#include "visnav/navigation/node_zone_gate.h"
#include "visnav/navigation/taught_course.h"
#include "visnav/sim/diff_drive.h"

using namespace visnav;

namespace {

struct Run {
  geometry::RobotPose pose;
  std::string reason;
  int steps = 0;
};

Run drive(navigation::Behaviour& b, geometry::RobotPose pose, int maxSteps = 600) {
  Run r;
  for (; r.steps < maxSteps; ++r.steps) {
    navigation::BehaviourInput in;
    in.time = 0.1 * r.steps;
    in.odometry = pose;
    const auto out = b.step(in);
    r.reason = out.reason;
    if (out.twist.v == 0.0 && out.twist.omega == 0.0) break;
    pose = sim::DiffDriveModel::integrate(pose, out.twist, 0.1);
  }
  r.pose = pose;
  return r;
}

/// Stands in for homing: Done at its first step.
struct ArrivesAtOnce : navigation::Behaviour {
  std::string name() const override { return "homing"; }
  navigation::BehaviourOutput step(const navigation::BehaviourInput&) override {
    navigation::BehaviourOutput o;
    o.active = true;
    o.progress = navigation::BehaviourProgress::Done;
    return o;
  }
};

// Three taught nodes of a route: 3 m ahead, then 2 m to the left.
const geometry::RobotPose kA{0.0, 0.0, 0.0}, kB{0.0, 3.0, 0.0}, kC{2.0, 3.0, 1.5708};

}  // namespace

class TestTaughtCourse : public QObject {
  Q_OBJECT
 private slots:
  void followsTheTaughtEdgeInAnotherOdometryFrame() {
    // The demo's door 0 -> corridor z 2: 1.2 m straight on, then a left turn of 91 deg.
    const geometry::RobotPose door{1.09, 1.99, -1.559}, corridor{-0.15, 2.01, 0.032};
    navigation::TaughtCourse b(door, corridor);
    const geometry::RobotPose start{5.0, -3.0, 0.7};  // this session's odometry at the door
    const auto r = drive(b, start);
    QVERIFY2(r.reason.find("waiting for the view") != std::string::npos, r.reason.c_str());
    // Where the target lies from the start in the teach session, and now.
    const auto taught = geometry::relativePose(door, corridor);
    const auto driven = geometry::relativePose(start, r.pose);
    qInfo("taught (%.3f, %.3f, %.1f deg), driven (%.3f, %.3f, %.1f deg) in %d steps", taught.x,
          taught.z, taught.theta * 180 / M_PI, driven.x, driven.z, driven.theta * 180 / M_PI,
          r.steps);
    QVERIFY(std::hypot(driven.x - taught.x, driven.z - taught.z) < 0.1);
    QVERIFY(std::abs(geometry::wrapAngle(driven.theta - taught.theta)) < 0.06);
    QVERIFY(std::abs(driven.theta) > 1.4);  // it did turn

    // Control: without taught poses, straight on at its speed, the heading kept.
    navigation::TaughtCourse plain(std::nullopt, std::nullopt);
    const auto p = drive(plain, start, 30);
    QCOMPARE(p.reason, std::string("straight on"));
    QVERIFY(std::abs(geometry::wrapAngle(p.pose.theta - start.theta)) < 1e-9);
  }

  void roundTripsThroughTheCourseFrame() {
    navigation::CourseFrame f;
    QVERIFY(!f.placed());
    QVERIFY_THROWS_EXCEPTION(std::logic_error, f.toSession(kB));
    const geometry::RobotPose now{4.0, -1.0, 2.5};
    f.place(kB, now);
    const auto b = f.toSession(kB);
    QVERIFY(std::hypot(b.x - now.x, b.z - now.z) < 1e-12 && std::abs(b.theta - now.theta) < 1e-12);
    // Relative geometry is kept: C seen from B is the same in both frames.
    const auto taught = geometry::relativePose(kB, kC);
    const auto placed = geometry::relativePose(now, f.toSession(kC));
    QVERIFY(std::hypot(taught.x - placed.x, taught.z - placed.z) < 1e-12);
    QVERIFY(std::abs(geometry::wrapAngle(taught.theta - placed.theta)) < 1e-12);
  }

  void anEdgeEndedShortDoesNotShiftTheNext() {
    const geometry::RobotPose start{5.0, -3.0, 0.7};  // this session's odometry at A
    // Where C lies in this session: the taught A -> C transform from the start.
    const auto cTruth = geometry::composePose(start, geometry::relativePose(kA, kC));
    auto secondEdgeEnd = [&](bool shared) {
      auto frame = shared ? std::make_shared<navigation::CourseFrame>() : nullptr;
      navigation::TaughtCourse ab(kA, kB, {}, frame);
      // Localization ends A -> B after 1.8 m of its 3 m (arriveMinProgress 0.6).
      const auto r = drive(ab, start, 60);
      navigation::TaughtCourse bc(kB, kC, {}, frame);
      return drive(bc, r.pose).pose;
    };
    const auto withFrame = secondEdgeEnd(true), perEdge = secondEdgeEnd(false);
    navigation::TaughtCourse ab(kA, kB);
    QVERIFY(geometry::distance(drive(ab, start, 60).pose, start) < 1.9);  // 1.2 m short of B
    const double eShared = geometry::distance(withFrame, cTruth),
                 ePerEdge = geometry::distance(perEdge, cTruth);
    qInfo("B -> C ends %.3f m from C with the run's frame, %.3f m with a frame per edge", eShared,
          ePerEdge);
    QVERIFY(eShared < 0.12);  // it stops within arriveDistance (0.1 m), then turns
    QVERIFY(std::abs(geometry::wrapAngle(withFrame.theta - cTruth.theta)) < 0.06);
    QVERIFY(ePerEdge > 1.0);  // control: the shortfall carried into the next edge
  }

  void homingsArrivalPlacesTheFrameAgain() {
    // The frame was placed 0.4 m off (odometry drift, or a start beside A); homing then arrives
    // at B for real, at `atB` in this session's odometry.
    auto frame = std::make_shared<navigation::CourseFrame>();
    frame->place(kA, {0.4, 0.0, 0.0});
    const geometry::RobotPose atB{0.0, 3.0, 0.0};
    navigation::PlaceFrameOnArrival homing(std::make_shared<ArrivesAtOnce>(), frame, kB);
    navigation::BehaviourInput in;
    in.odometry = atB;
    QVERIFY(homing.step(in).progress == navigation::BehaviourProgress::Done);
    QCOMPARE(homing.name(), std::string("homing"));
    navigation::TaughtCourse bc(kB, kC, {}, frame);
    const auto end = drive(bc, atB).pose;
    QVERIFY2(geometry::distance(end, kC) < 0.12,
             qPrintable(QString::number(geometry::distance(end, kC))));
    // Control: without the arrival the course ends where the frame placed 0.4 m off puts C.
    auto stale = std::make_shared<navigation::CourseFrame>();
    stale->place(kA, {0.4, 0.0, 0.0});
    navigation::TaughtCourse bcStale(kB, kC, {}, stale);
    QVERIFY(geometry::distance(drive(bcStale, atB).pose, kC) > 0.3);
  }

  void aStandoffEndsTheCourseShortWithDone() {
    // Into a docking node: the course ends 1 m before B along B's heading and reports Done there
    // (the final docking starts from it).
    navigation::TaughtCourseSettings s;
    s.standoff = 1.0;
    s.doneAtEnd = true;
    navigation::TaughtCourse ab(kA, kB, s);
    geometry::RobotPose pose{0.1, 0.0, 0.05};
    navigation::BehaviourOutput out;
    int steps = 0;
    for (; steps < 600; ++steps) {
      navigation::BehaviourInput in;
      in.time = 0.1 * steps;
      in.odometry = pose;
      out = ab.step(in);
      if (out.progress != navigation::BehaviourProgress::Running) break;
      pose = sim::DiffDriveModel::integrate(pose, out.twist, 0.1);
    }
    qInfo("ends at (%.3f, %.3f, %.1f deg) after %d steps: %s", pose.x, pose.z,
          pose.theta * 180 / M_PI, steps, out.reason.c_str());
    QVERIFY(out.progress == navigation::BehaviourProgress::Done);
    // 1 m before B: 2 m along the start's heading (the frame places A on the start pose).
    const auto before = geometry::composePose({0.1, 0.0, 0.05}, {0.0, 2.0, 0.0});
    QVERIFY(geometry::distance(pose, before) < 0.11);
    QVERIFY(std::abs(geometry::wrapAngle(pose.theta - 0.05)) < 0.06);
    QVERIFY(out.twist.v == 0.0 && out.twist.omega == 0.0);
    // Control: without the standoff it drives on to B and, without doneAtEnd, only waits.
    navigation::TaughtCourse plain(kA, kB);
    const auto r = drive(plain, {0.1, 0.0, 0.05});
    QVERIFY(geometry::distance(r.pose, geometry::composePose({0.1, 0.0, 0.05}, kB)) < 0.11);
    QVERIFY2(r.reason.find("waiting for the view") != std::string::npos, r.reason.c_str());
  }

  void aFrameOrientedByTheStartHeadingKeepsTheNextEdge() {
    // The robot starts at A turned 12 deg right of A's taught heading (the seeded starts are
    // up to 15 deg off). Oriented by that heading (what localization measures in the omni view,
    // omni_heading.h), the course A -> B -> C ends at C; the frame placed as if the robot stood
    // on A's taught pose (control) turns the whole route by 12 deg.
    const double off = -12.0 * M_PI / 180.0;
    const geometry::RobotPose start{0.0, 0.0, off};  // this session's odometry = the truth here
    auto end = [&](bool oriented) {
      auto frame = std::make_shared<navigation::CourseFrame>();
      if (oriented) frame->place({kA.x, kA.z, kA.theta + off}, start);
      navigation::TaughtCourse ab(kA, kB, {}, frame);
      const auto r = drive(ab, start);
      navigation::TaughtCourse bc(kB, kC, {}, frame);
      return drive(bc, r.pose).pose;
    };
    const auto oriented = end(true), assumed = end(false);
    qInfo("C reached %.3f m off oriented, %.3f m off assumed", geometry::distance(oriented, kC),
          geometry::distance(assumed, kC));
    QVERIFY(geometry::distance(oriented, kC) < 0.12);
    QVERIFY(std::abs(geometry::wrapAngle(oriented.theta - kC.theta)) < 0.06);
    QVERIFY(geometry::distance(assumed, kC) > 0.6);
  }

  void theNodeZoneGatesALayer() {
    // Around B (taught 3 m ahead of A), 1 m: homing acts only inside, centering only outside,
    // a turn begun goes on inside; before the frame is placed both act.
    auto frame = std::make_shared<navigation::CourseFrame>();
    auto layer = std::make_shared<ArrivesAtOnce>();
    bool busy = false;
    navigation::NodeZoneGate homing(layer, frame, kB, 1.0, navigation::NodeZone::ActiveInside);
    navigation::NodeZoneGate centering(layer, frame, kB, 1.0, navigation::NodeZone::PassiveInside,
                                       [&] { return busy; });
    auto at = [](double z) {
      navigation::BehaviourInput in;
      in.odometry = {0.0, z, 0.0};
      return in;
    };
    QVERIFY(homing.step(at(0.0)).active && centering.step(at(0.0)).active);  // no frame yet
    frame->place(kA, {0.0, 0.0, 0.0});
    QVERIFY(!homing.step(at(1.5)).active);  // 1.5 m from B
    QVERIFY(centering.step(at(1.5)).active);
    QVERIFY(homing.step(at(2.2)).active);  // 0.8 m from B
    const auto passive = centering.step(at(2.2));
    QVERIFY(!passive.active);
    QVERIFY2(passive.reason.find("within 1.0 m") != std::string::npos, passive.reason.c_str());
    busy = true;  // e.g. a turn-around already turning
    QVERIFY(centering.step(at(2.2)).active);
  }
};

QTEST_GUILESS_MAIN(TestTaughtCourse)
#include "test_taught_course.moc"
