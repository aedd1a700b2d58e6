// The simulated eye-in-hand arms (core/sim arm_models.h, eye_in_hand_arm.h): forward kinematics
// against hand-derived poses, executing a feasible twist like the free-flying camera, joint limits
// never exceeded, the 5-DOF chain reporting the twist component it cannot execute (negative
// control: the 6-DOF arm reports ~0), and the moments controller converging with an arm in the
// loop.

#include <QtTest>
#include <random>

#include "servo_fixtures.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/sim/arm_models.h"
#include "visnav/sim/servo_episode.h"

using namespace visnav;
using namespace visnav::testing;

namespace {

Eigen::VectorXd deg(std::initializer_list<double> v) {
  Eigen::VectorXd q(int(v.size()));
  int i = 0;
  for (double x : v) q(i++) = x * kDeg;
  return q;
}

double angleBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

}  // namespace

class TestArms : public QObject {
  Q_OBJECT

 private slots:
  void forwardKinematicsKnownPoses() {
    const auto arm6 = sim::arm6Chain();
    // q = 0: upper arm horizontal (a2 = 0.45 along x), forearm along x (d4 = 0.45), flange
    // d6 = 0.08 further: (0.98, 0, 0.40), approach = base x.
    auto t = arm6.forward(deg({0, 0, 0, 0, 0, 0}));
    QVERIFY((t.translation() - Eigen::Vector3d(0.98, 0, 0.40)).norm() < 1e-12);
    QVERIFY((t.linear().col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-12);
    // base yaw 90: the same pose turned about base z
    t = arm6.forward(deg({90, 0, 0, 0, 0, 0}));
    QVERIFY((t.translation() - Eigen::Vector3d(0, 0.98, 0.40)).norm() < 1e-12);
    // shoulder 90: the arm points straight up, flange at 0.40 + 0.45 + 0.45 + 0.08
    t = arm6.forward(deg({0, 90, 0, 0, 0, 0}));
    QVERIFY((t.translation() - Eigen::Vector3d(0, 0, 1.38)).norm() < 1e-12);
    QVERIFY((t.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
    // wrist pitch 90 at q = 0 turns the approach from +x to straight up: flange above the wrist
    t = arm6.forward(deg({0, 0, 0, 0, 90, 0}));
    QVERIFY((t.translation() - Eigen::Vector3d(0.90, 0, 0.40 + 0.08)).norm() < 1e-12);
    QVERIFY((t.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);

    const auto katana = sim::katana5Chain();
    // q = 0: links horizontal: flange at 0.190 + 0.139 + 0.1473 along x, height 0.2015; the camera
    // 4 cm above, looking along +x, x right (-y), y down (-z).
    t = katana.forward(deg({0, 0, 0, 0, 0}));
    QVERIFY((t.translation() - Eigen::Vector3d(0.4763, 0, 0.2415)).norm() < 1e-12);
    QVERIFY((t.linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm() < 1e-12);
    QVERIFY((t.linear().col(1) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
    QVERIFY((t.linear().col(2) - Eigen::Vector3d(1, 0, 0)).norm() < 1e-12);
    // home (0, 60, -80, 20, 0): the pitch angles sum to 0, so the camera looks horizontally;
    // wrist at 0.190 (cos 60, sin 60) + 0.139 (cos -20, sin -20) in the arm plane
    t = katana.forward(sim::homeJoints(katana));
    const double wx = 0.190 * std::cos(60 * kDeg) + 0.139 * std::cos(-20 * kDeg);
    const double wz = 0.2015 + 0.190 * std::sin(60 * kDeg) + 0.139 * std::sin(-20 * kDeg);
    QVERIFY((t.translation() - Eigen::Vector3d(wx + 0.1473, 0, wz + 0.04)).norm() < 1e-12);
    QVERIFY((t.linear().col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-12);
    // the Jacobian agrees with finite differences of the forward kinematics
    for (const auto* chain : {&arm6, &katana}) {
      const Eigen::VectorXd q = sim::homeJoints(*chain);
      const Eigen::MatrixXd j = chain->toolJacobian(q);
      const auto t0 = chain->forward(q);
      for (int i = 0; i < chain->dofs(); ++i) {
        Eigen::VectorXd dq = q;
        dq(i) += 1e-7;
        const Eigen::Isometry3d d = t0.inverse() * chain->forward(dq);
        const Eigen::AngleAxisd aa(d.linear());
        QVERIFY((d.translation() / 1e-7 - j.block<3, 1>(0, i)).norm() < 1e-5);
        QVERIFY((aa.angle() * aa.axis() / 1e-7 - j.block<3, 1>(3, i)).norm() < 1e-5);
      }
    }
  }

  void executesFeasibleTwist() {
    const auto wMcd = desiredCamera(0.5);
    for (const char* kind : {"arm6"}) {
      auto arm = sim::mountedArm(kind, wMcd);
      QVERIFY((arm.pose().translation() - wMcd.translation()).norm() < 1e-12);
      qInfo("%s home: smallest singular value %.3f", kind, arm.smallestSingularValue());
      QVERIFY(arm.smallestSingularValue() > 0.2);
      sim::FreeFlyingCamera free(arm.pose());
      const servo::CameraTwist tw{{0.05, -0.03, 0.04}, {0.10, -0.05, 0.20}};
      double worstMm = 0, worstDeg = 0, travelled = 0;
      for (int i = 0; i < 25; ++i) {  // 1 s
        const auto step = arm.apply(tw, 0.04);
        QVERIFY(step.nonExecutableLinear < 1e-9 && step.nonExecutableAngular < 1e-9);
        QVERIFY(step.nonExecutableAxes.empty());
        free.apply(tw.v, tw.w, 0.04);
        const auto e = sim::taskSpaceError(free.pose(), arm.pose());
        worstMm = std::max(worstMm, e.translationNorm() * 1e3);
        worstDeg = std::max(worstDeg, e.angle() / kDeg);
      }
      travelled = (free.pose().translation() - wMcd.translation()).norm() * 1e3;
      qInfo(
          "%s: 1 s of a feasible twist: %.1f mm travelled, worst deviation from the free camera "
          "%.3f mm %.4f deg",
          kind, travelled, worstMm, worstDeg);
      // joint speeds held over each 40 ms step vs the exact SE(3) exponential: second order
      QVERIFY(worstMm < 0.01 * travelled);
      QVERIFY(worstDeg < 0.01 * (0.229 / kDeg));  // |w| t = 0.229 rad over the second
    }
  }

  void jointLimitsNeverExceeded() {
    const auto wMcd = desiredCamera(0.5);
    for (const char* kind : {"arm6", "katana5"}) {
      for (double latency : {0.0, 0.1}) {
        sim::ArmSettings as;
        as.latency = latency;
        auto arm = sim::mountedArm(kind, wMcd, as);
        // roll about the optical axis at 30 deg/s and move: the roll joint runs into its limit
        const servo::CameraTwist tw{{0.0, 0.0, 0.02}, {0.0, 0.0, 30 * kDeg}};
        int limitSteps = 0, wzReported = 0;
        for (int i = 0; i < 600; ++i) {
          const auto s = arm.apply(tw, 0.04);
          QVERIFY2(arm.chain().withinLimits(arm.joints(), 0.0), kind);
          limitSteps += s.jointLimitHit ? 1 : 0;
          wzReported += s.nonExecutableAxes.find("wz") != std::string::npos ? 1 : 0;
        }
        qInfo("%s latency %.2f s: %d of 600 steps at a joint limit, wz reported in %d", kind,
              latency, limitSteps, wzReported);
        QVERIFY(limitSteps > 100);
        QVERIFY(wzReported > 100);
      }
      // random twists for 30 s: never outside the limits, never above the joint speed limits
      auto arm = sim::mountedArm(kind, wMcd);
      std::mt19937_64 rng(3);
      std::uniform_real_distribution<double> u(-1, 1);
      for (int i = 0; i < 750; ++i) {
        const servo::CameraTwist tw{{0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)},
                                    {0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)}};
        const Eigen::VectorXd before = arm.joints();
        arm.apply(tw, 0.04);
        QVERIFY(arm.chain().withinLimits(arm.joints(), 0.0));
        for (int j = 0; j < arm.chain().dofs(); ++j)
          QVERIFY(std::abs(arm.joints()(j) - before(j)) <=
                  arm.chain().joints()[std::size_t(j)].maxSpeed * 0.04 + 1e-12);
      }
    }
  }

  void fiveDofReportsNonExecutable() {
    const auto wMcd = desiredCamera(0.5);
    auto katana = sim::mountedArm("katana5", wMcd);
    auto arm6 = sim::mountedArm("arm6", wMcd);
    // a pure sideways translation with fixed orientation: the Katana's base yaw turns the camera
    // too and no joint turns it back about the vertical, so part of the twist is missing
    const servo::CameraTwist tw{{0.05, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    const auto k = katana.apply(tw, 0.04);
    const auto a = arm6.apply(tw, 0.04);
    qInfo("sideways 0.05 m/s: katana5 non-executable %.4f m/s, %.4f rad/s (%s); arm6 %.2e, %.2e",
          k.nonExecutableLinear, k.nonExecutableAngular, k.nonExecutableAxes.c_str(),
          a.nonExecutableLinear, a.nonExecutableAngular);
    QVERIFY(k.nonExecutableLinear + 0.1 * k.nonExecutableAngular > 0.005);  // > 10 % of the twist
    QVERIFY(!k.nonExecutableAxes.empty());
    QVERIFY(a.nonExecutableLinear < 1e-9 && a.nonExecutableAngular < 1e-9);  // negative control
    QVERIFY(a.nonExecutableAxes.empty());
    // the missing direction is orthogonal to what the chain can do: J^T r ~ 0
    const Eigen::MatrixXd j = katana.chain().toolJacobian(sim::homeJoints(katana.chain()));
    QVERIFY((j.transpose() * k.nonExecutable).norm() < 1e-9);
    // a twist in the chain's range (its own joint 2 motion) is executed fully
    const Eigen::Matrix<double, 6, 1> feasible = 0.2 * j.col(1);
    auto k2 = sim::mountedArm("katana5", wMcd);
    const auto s = k2.apply({feasible.head<3>(), feasible.tail<3>()}, 0.04);
    QVERIFY(s.nonExecutableLinear < 1e-9 && s.nonExecutableAngular < 1e-9);
  }

  void momentsConvergeWithArm6() {
    // thesis-4dof (sec. 5.3.2) with the 6-DOF arm in the loop, without and with 80 ms latency
    const auto k = servoCamera();
    const auto wMcd = desiredCamera(0.5);
    const auto start = sim::displacedCamera(wMcd, {0.02, 0.0, -0.04}, rotXYZ(0, 0, 25 * kDeg));
    for (double latency : {0.0, 0.08}) {
      sim::ArmSettings as;
      as.latency = latency;
      auto arm = sim::mountedArm("arm6", wMcd, as);
      const auto e0 = arm.moveTowards(start);
      QVERIFY(e0.translationNorm() < 1e-6 && e0.angle() < 1e-6);
      sim::ProjectedFeatureCamera cam(k, poster(150, 9, {0.15, 0, 0}, 0.3, 0.4), {0.3, 0.5, 0.01},
                                      4);
      servo::MomentsControllerSettings s;
      s.moments.dofs = servo::MomentDofs::Four;
      s.gains.kp = {2.5, 2.5, 1.0, 0, 0, 5.0};
      // Stop only inside the 0.5 mm this test asserts: the default z threshold (2e-3, ~1 mm at
      // 0.5 m) lets the run end anywhere below 1 mm (clang-14 stopped at 0.52 mm, gcc 0.17 mm).
      s.thresholds[2] = 1e-3;
      servo::MomentsController c(k, s);
      const auto r = sim::runServoEpisode(cam, c, wMcd, arm);
      qInfo(
          "thesis-4dof on arm6, latency %.0f ms: converged %d at %d, residual %.3f mm %.3f deg, "
          "max non-executable %.2e m/s %.2e rad/s, %d limit steps",
          latency * 1e3, int(r.converged), r.iterations, r.residualMm, r.residualDeg,
          r.maxNonExecutableLinear, r.maxNonExecutableAngular, r.jointLimitIterations);
      QVERIFY2(r.converged, r.failure.c_str());
      QVERIFY(r.residualMm < 0.5 && r.residualDeg < 0.5);
      QCOMPARE(r.carrier, std::string("arm6"));
      QVERIFY(r.maxNonExecutableLinear < 1e-6);
    }
  }
};

QObject* makeArmTests() {
  return new TestArms;
}

#include "test_arms.moc"
