// Differential-drive kinematics against closed form (eq. 2.25), wheel limits, odometry noise
// statistics against the configuration, and collisions that stop the robot.

#include <QtTest>
#include <cmath>
#include <numbers>

#include "visnav/sim/diff_drive.h"
#include "visnav/sim/simulation.h"

using namespace visnav;
using namespace std::chrono_literals;
using hardware::fromSeconds;

namespace {

sim::World openWorld(double accel = 1e6) {
  sim::World w;
  w.robot.maxWheelAccel = accel;
  w.robot.maxWheelSpeed = 2.0;
  return w;
}

/// Drive a constant command for `seconds` of simulated time, reading odometry at 30 Hz as the
/// engine would.
hardware::Odometry drive(sim::Simulation& s, geometry::Twist2D cmd, double seconds, double t0 = 0.0) {
  s.setTwist(cmd, fromSeconds(t0));
  hardware::Odometry o;
  const int steps = static_cast<int>(std::round(seconds * 30.0));
  for (int i = 1; i <= steps; ++i) o = s.readOdometry(fromSeconds(t0 + i / 30.0));
  return o;
}

}  // namespace

class TestKinematics : public QObject {
  Q_OBJECT

 private slots:
  void straightLine() {
    sim::Simulation s(openWorld(), 1);
    const auto o = drive(s, {0.5, 0.0}, 4.0);
    const auto g = s.oracle().groundTruth();
    QVERIFY(std::abs(g.pose.z - 2.0) < 1e-9);
    QVERIFY(std::abs(g.pose.x) < 1e-12);
    QVERIFY(std::abs(g.distanceDriven - 2.0) < 1e-9);
    QVERIFY(std::abs(o.pose.z - 2.0) < 1e-9);  // noise-free odometry is exact
  }

  void accelerationLimitedStart() {
    // Both wheels ramp at 1 m/s^2 to 0.5 m/s: 0.125 m during the ramp, then 0.5 m/s.
    sim::Simulation s(openWorld(1.0), 1);
    drive(s, {0.5, 0.0}, 4.0);
    QVERIFY2(std::abs(s.oracle().groundTruth().pose.z - 1.875) < 1e-3,
             qPrintable(QString::number(s.oracle().groundTruth().pose.z, 'f', 6)));
  }

  void turnInPlace() {
    sim::Simulation s(openWorld(), 1);
    drive(s, {0.0, 1.0}, std::numbers::pi / 2);
    const auto g = s.oracle().groundTruth();
    QVERIFY(std::abs(g.pose.theta - std::numbers::pi / 2) < 0.02);  // 30 Hz rounding of the time
    QVERIFY(std::hypot(g.pose.x, g.pose.z) < 1e-12);
    QCOMPARE(g.distanceDriven, 0.0);
  }

  void arcMatchesClosedForm() {
    sim::Simulation s(openWorld(), 1);
    drive(s, {0.4, 0.2}, 5.0);  // radius 2 m, 1 rad
    const auto g = s.oracle().groundTruth();
    QVERIFY(std::abs(g.pose.x - 2.0 * (1.0 - std::cos(1.0))) < 1e-6);
    QVERIFY(std::abs(g.pose.z - 2.0 * std::sin(1.0)) < 1e-6);
    QVERIFY(std::abs(g.pose.theta - 1.0) < 1e-9);
  }

  void integrateIsExactOnArcs() {
    // Many small steps agree with one big step (the integrator is exact, not Euler).
    geometry::RobotPose p{0.3, -1.0, 0.7};
    const geometry::Twist2D t{0.5, -0.8};
    geometry::RobotPose q = p;
    for (int i = 0; i < 1000; ++i) q = sim::DiffDriveModel::integrate(q, t, 0.002);
    const auto one = sim::DiffDriveModel::integrate(p, t, 2.0);
    QVERIFY(std::abs(q.x - one.x) < 1e-9 && std::abs(q.z - one.z) < 1e-9);
  }

  void wheelSpeedLimitKeepsCurvature() {
    sim::DiffDriveModel m({0.4, 0.6, 1e6});
    const auto fast = m.limitedTwist({2.0, 0.0}, 1.0);
    QVERIFY(std::abs(fast.v - 0.6) < 1e-12);
    const auto spin = m.limitedTwist({0.5, 5.0}, 1.0);  // wheels 0.5 -+ 1.0 -> saturated
    const double peak = std::max(std::abs(spin.v - spin.omega * 0.2), std::abs(spin.v + spin.omega * 0.2));
    QVERIFY(std::abs(peak - 0.6) < 1e-12);
    QVERIFY(std::abs(spin.omega / spin.v - 10.0) < 1e-9);  // same curvature as commanded
  }

  void odometryNoiseMatchesConfiguration() {
    // Random-walk errors: after D metres the distance error has sigma = s_t * sqrt(D), the
    // heading error sigma = s_d * sqrt(D) on a straight line.
    const double st = 0.02, sd = 0.01, dist = 4.0;
    const int runs = 200;
    double sum = 0, sum2 = 0, hsum2 = 0;
    for (int seed = 1; seed <= runs; ++seed) {
      sim::World w = openWorld();
      w.robot.odometryNoise = {st, 0.0, sd};
      sim::Simulation s(w, seed);
      const auto o = drive(s, {1.0, 0.0}, dist);
      const auto g = s.oracle().groundTruth();
      const double along = std::hypot(o.pose.x, o.pose.z) - g.pose.z;
      sum += along;
      sum2 += along * along;
      hsum2 += o.pose.theta * o.pose.theta;
    }
    const double mean = sum / runs;
    const double sdev = std::sqrt(sum2 / runs - mean * mean);
    const double hdev = std::sqrt(hsum2 / runs);
    const double expected = st * std::sqrt(dist), hexpected = sd * std::sqrt(dist);
    qInfo("distance error sigma %.4f (expected %.4f), heading sigma %.4f (expected %.4f)", sdev,
          expected, hdev, hexpected);
    QVERIFY(std::abs(mean) < 4 * expected / std::sqrt(runs));
    QVERIFY(std::abs(sdev / expected - 1.0) < 0.2);
    QVERIFY(std::abs(hdev / hexpected - 1.0) < 0.2);
  }

  void sameSeedSameNumbers() {
    auto run = [](std::uint64_t seed) {
      sim::World w = openWorld();
      w.robot.odometryNoise = {0.01, 0.01, 0.005};
      sim::Simulation s(w, seed);
      return drive(s, {0.4, 0.3}, 3.0).pose;
    };
    const auto a = run(7), b = run(7), c = run(8);
    QCOMPARE(a.x, b.x);
    QCOMPARE(a.theta, b.theta);
    QVERIFY(a.x != c.x);
  }

  void collisionStopsRobotAtTheWall() {
    sim::World w = openWorld(1.0);
    sim::Wall wall;
    wall.a = {-2.0, 2.0};
    wall.b = {2.0, 2.0};
    wall.thickness = 0.02;  // thin: nothing may tunnel through
    w.walls.push_back(wall);
    w.robot.maxWheelSpeed = 0.6;
    sim::Simulation s(w, 1);
    const auto o = drive(s, {0.6, 0.0}, 8.0);
    const auto g = s.oracle().groundTruth();
    QVERIFY(o.collision);
    QVERIFY(g.inCollision);
    QCOMPARE(g.collisions, std::uint64_t(1));
    const double gap = 2.0 - 0.01 - g.pose.z;  // wall face to robot centre
    QVERIFY2(gap >= w.robot.radius && gap < w.robot.radius + 0.01, qPrintable(QString::number(gap)));
    QVERIFY(std::abs(o.twist.v) < 1e-9);  // wheels stopped
    // Backing away clears the flag.
    const auto back = drive(s, {-0.3, 0.0}, 1.0, 8.0);
    QVERIFY(!back.collision);
    QVERIFY(s.oracle().groundTruth().pose.z < g.pose.z - 0.1);
  }

  void pillarAndBoxBlock() {
    sim::World w = openWorld(1.0);
    w.robot.maxWheelSpeed = 0.6;
    sim::Cylinder pillar;
    pillar.centre = {0.0, 1.5};
    pillar.radius = 0.2;
    w.cylinders.push_back(pillar);
    sim::Box box;
    box.centre = {-1.5, 0.0};
    box.size = {0.4, 2.0};
    box.yaw = 0.3;
    w.boxes.push_back(box);
    sim::Simulation s(w, 1);
    drive(s, {0.6, 0.0}, 5.0);
    QVERIFY(s.oracle().groundTruth().inCollision);
    QVERIFY(s.oracle().groundTruth().pose.z < 1.5 - 0.2 - 0.25 + 1e-6);
    sim::CollisionMap map(w);
    QVERIFY(map.collides({-1.5, 0.0}, 0.01));  // inside the box
    QVERIFY(!map.collides({-0.5, 0.0}, 0.25));
  }

  void panTiltRespectsLimitsAndRates() {
    sim::World w = openWorld();
    sim::Simulation s(w, 1);
    s.setPanTiltRates(100.0, 100.0, 0s);  // clamped to the max rates
    auto st = s.readPanTilt(fromSeconds(0.5));
    QVERIFY(std::abs(st.pan - 0.5 * w.robot.maxPanRate) < 1e-9);
    st = s.readPanTilt(fromSeconds(10.0));
    QCOMPARE(st.pan, w.robot.maxPan);
    QCOMPARE(st.tilt, w.robot.maxTilt);
  }
};

QTEST_GUILESS_MAIN(TestKinematics)
#include "test_kinematics.moc"
