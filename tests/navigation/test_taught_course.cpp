// TaughtCourse (taught_course.h): the lowest layer of a taught edge drives, by odometry, to where
// the taught poses put the edge's target relative to its start, and turns to the target's taught
// heading, from a session whose odometry frame differs from the teach session's. Control:
// without taught poses it is plain constant velocity and keeps its heading.
#include <QtTest>
#include <cmath>

#include "visnav/navigation/taught_course.h"
#include "visnav/sim/diff_drive.h"

using namespace visnav;

namespace {

struct Run {
  geometry::RobotPose pose;
  std::string reason;
  int steps = 0;
};

Run drive(navigation::TaughtCourse& b, geometry::RobotPose pose, int maxSteps = 600) {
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
    const auto rel = [](const geometry::RobotPose& a, const geometry::RobotPose& p) {
      const double dx = p.x - a.x, dz = p.z - a.z, c = std::cos(a.theta), s = std::sin(a.theta);
      return geometry::RobotPose{c * dx - s * dz, s * dx + c * dz,
                                 geometry::wrapAngle(p.theta - a.theta)};
    };
    const auto taught = rel(door, corridor), driven = rel(start, r.pose);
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
};

QTEST_GUILESS_MAIN(TestTaughtCourse)
#include "test_taught_course.moc"
