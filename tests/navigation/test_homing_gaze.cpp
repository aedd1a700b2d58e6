// The pieces under visual homing: the virtual camera plane (eq. 4.3-4.6) is independent of pan
// and tilt, the gaze control (eq. 4.7-4.8, fig. 4.4) keeps the reference centroid centred while
// the base turns (only with its feed-forward), and the reference-view switch (sec. 4.4.4)
// happens when the next view's features appear in the omni view.

#include <QtTest>
#include <cmath>
#include <numbers>

#include "homing_episode.h"
#include "visnav/navigation/gaze_controller.h"
#include "visnav/navigation/virtual_camera_plane.h"
#include "visnav/navigation/visual_homing.h"
#include "visnav/sim/diff_drive.h"
#include "visnav/sim/projected_feature_camera.h"
#include "visnav/vision/perception_pipeline.h"

using namespace visnav;
using namespace visnav::navigation;
using visnav::bench::panTiltCameraPose;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Pixel of a world point in the camera wMc (no distortion); false when behind.
bool project(const geometry::CameraIntrinsics& k, const Eigen::Isometry3d& wMc,
             const Eigen::Vector3d& pw, double& u, double& v) {
  const Eigen::Vector3d pc = wMc.inverse() * pw;
  if (pc.z() <= 0) return false;
  u = k.cx + k.fx * pc.x() / pc.z();
  v = k.cy + k.fy * pc.y() / pc.z();
  return true;
}

/// Pairs on the plane for the views `cur` (at pan, tilt) and `ref` (at refPan, refTilt).
std::vector<HomingPair> pairsOf(const VirtualCameraPlane& plane, const sim::ProjectedView& cur,
                                double pan, double tilt, const sim::ProjectedView& ref,
                                double refPan, double refTilt) {
  std::vector<HomingPair> out;
  for (const auto& m : sim::matchByIdentity(cur, ref)) {
    const auto& a = cur.features.features[std::size_t(m.query)];
    const auto& b = ref.features.features[std::size_t(m.train)];
    const auto pc = plane.toVirtual(a.u, a.v, pan, tilt);
    const auto pr = plane.toVirtual(b.u, b.v, refPan, refTilt);
    if (!pc || !pr) continue;
    HomingPair p;
    p.xCur = pc->x;
    p.yCur = pc->y;
    p.xRef = pr->x;
    p.yRef = pr->y;
    out.push_back(p);
  }
  return out;
}

}  // namespace

class TestHomingGaze : public QObject {
  Q_OBJECT
 private slots:
  void virtualPlaneIsIndependentOfPanTilt();
  void planeChoiceAt45Degrees();
  void turnedVirtualIsTheTurnedRobotsView();
  void gazeKeepsCentroidWhileTurning();
  void gazeRespectsJointLimits();
  void referenceViewSwitchOnOmniVisibility();
};

void TestHomingGaze::virtualPlaneIsIndependentOfPanTilt() {
  geometry::CameraIntrinsics k;
  const geometry::RobotPose robot{0.3, -1.0, 0.4};
  const Eigen::Isometry3d wMc0 = panTiltCameraPose(robot, 0.0, 0.0);  // C_ref
  // Points ahead of the robot, at and above the camera (heights 1.1 .. 3.1 m).
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j)
      points.push_back(wMc0 * Eigen::Vector3d(-0.6 + 0.3 * i, -0.8 * j, 2.0 + 0.5 * j));
  for (auto kind : {VirtualPlaneKind::Vertical, VirtualPlaneKind::Horizontal}) {
    const VirtualCameraPlane plane(k, kind);
    int checked = 0;
    double rawSpread = 0.0;
    for (const auto& pw : points) {
      const Eigen::Vector3d b = wMc0.inverse() * pw;
      if (kind == VirtualPlaneKind::Horizontal && b.y() > -0.1) continue;  // not above
      const double ex = kind == VirtualPlaneKind::Vertical ? b.x() / b.z() : b.x() / -b.y();
      const double ey = kind == VirtualPlaneKind::Vertical ? b.y() / b.z() : b.z() / -b.y();
      double raw0x = 0, raw0y = 0;
      bool first = true;
      for (double pan : {-40.0, -10.0, 0.0, 25.0})
        for (double tilt : {-10.0, 0.0, 20.0, 40.0}) {
          double u, v;
          const auto wMc = panTiltCameraPose(robot, pan * kDeg, tilt * kDeg);
          if (!project(k, wMc, pw, u, v)) continue;
          const auto p = plane.toVirtual(u, v, pan * kDeg, tilt * kDeg);
          QVERIFY(p);
          QVERIFY2(std::abs(p->x - ex) < 1e-9 && std::abs(p->y - ey) < 1e-9,
                   qPrintable(QString("pan %1 tilt %2: (%3, %4) vs (%5, %6)")
                                  .arg(pan)
                                  .arg(tilt)
                                  .arg(p->x)
                                  .arg(p->y)
                                  .arg(ex)
                                  .arg(ey)));
          const auto back = plane.toImage(*p, pan * kDeg, tilt * kDeg);
          QVERIFY(back);
          QVERIFY(std::abs(back->x - u) < 1e-6 && std::abs(back->y - v) < 1e-6);
          // Negative control: the raw normalised image point moves with the joints.
          const double rx = (u - k.cx) / k.fx, ry = (v - k.cy) / k.fy;
          if (first) {
            raw0x = rx;
            raw0y = ry;
            first = false;
          }
          rawSpread = std::max(rawSpread, std::hypot(rx - raw0x, ry - raw0y));
          ++checked;
        }
    }
    QVERIFY2(checked > 60, qPrintable(QString::number(checked)));
    QVERIFY2(rawSpread > 0.3, qPrintable(QString::number(rawSpread)));
  }
  // A ray that does not meet the horizontal plane (below the camera) is refused, not NaN.
  const VirtualCameraPlane h(k, VirtualPlaneKind::Horizontal);
  QVERIFY(!h.toVirtual(k.cx, k.cy + 100.0, 0.0, 0.0));
  QVERIFY(!h.toVirtual(std::nan(""), 0.0, 0.0, 0.0));
}

// turnedVirtual: a virtual point of the robot, turned by a yaw, equals the virtual point of the
// robot turned by that yaw about the pan axis (a pure rotation through the focal point, sec. 4.2
// assumption 1), on both planes. Negative control: the unturned point differs.
void TestHomingGaze::turnedVirtualIsTheTurnedRobotsView() {
  const geometry::RobotPose robot{0.3, -1.0, 0.4};
  const auto virtualOf = [](const Eigen::Isometry3d& wMc, const Eigen::Vector3d& pw,
                            VirtualPlaneKind kind) {
    const Eigen::Vector3d b = wMc.inverse() * pw;
    return kind == VirtualPlaneKind::Vertical ? PlanePoint{b.x() / b.z(), b.y() / b.z()}
                                              : PlanePoint{b.x() / -b.y(), b.z() / -b.y()};
  };
  const Eigen::Isometry3d wMc0 = panTiltCameraPose(robot, 0.0, 0.0);
  double worst = 0.0, unturned = 0.0;
  for (double yaw : {-0.3, -0.05, 0.12, 0.4})
    for (auto kind : {VirtualPlaneKind::Vertical, VirtualPlaneKind::Horizontal})
      for (const Eigen::Vector3d& local :
           {Eigen::Vector3d(-0.6, -0.9, 2.0), Eigen::Vector3d(0.4, -1.5, 3.0),
            Eigen::Vector3d(0.1, -0.5, 4.0)}) {
        const Eigen::Vector3d pw = wMc0 * local;
        const auto a = virtualOf(wMc0, pw, kind);
        const auto b = virtualOf(panTiltCameraPose(robot, yaw, 0.0), pw, kind);
        const auto t = turnedVirtual(a, yaw, kind);
        QVERIFY(t);
        worst = std::max(worst, std::hypot(t->x - b.x, t->y - b.y));
        unturned = std::max(unturned, std::hypot(a.x - b.x, a.y - b.y));
      }
  QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
  QVERIFY2(unturned > 0.3, qPrintable(QString::number(unturned)));
  // A ray turned behind the vertical plane's camera is refused.
  QVERIFY(!turnedVirtual({0.0, 0.0}, 1.7, VirtualPlaneKind::Vertical));
}

void TestHomingGaze::planeChoiceAt45Degrees() {
  QVERIFY(choosePlane(0.0) == VirtualPlaneKind::Vertical);
  QVERIFY(choosePlane(44.0 * kDeg) == VirtualPlaneKind::Vertical);
  QVERIFY(choosePlane(46.0 * kDeg) == VirtualPlaneKind::Horizontal);
  QVERIFY(choosePlane(-60.0 * kDeg) == VirtualPlaneKind::Vertical);
}

void TestHomingGaze::gazeKeepsCentroidWhileTurning() {
  // The base turns on the spot at 0.6 rad/s for 2.3 s (80 deg; the vertical plane is robot-fixed
  // and ends at 90 deg) while the gaze tracks a poster
  // 2.5 m ahead; the centroid of the matched reference features must stay within 10 % of the
  // image centre. Without the feed-forward the P feedback lags by omega / gain.
  geometry::CameraIntrinsics k;
  Eigen::Isometry3d wMo = Eigen::Isometry3d::Identity();
  wMo.translate(Eigen::Vector3d(0.0, 1.4, 2.6));
  for (bool feedForward : {true, false}) {
    sim::ProjectedFeatureCamera cam(k, sim::texturedPoster(1.0, 0.8, 60, 5, wMo),
                                    sim::FeatureNoise{0.3, 1.0, 0.01}, 11);
    geometry::RobotPose robot{0.0, 0.0, 0.0};
    double pan = 0.0, tilt = std::atan2(0.3, 2.5);
    const auto ref = cam.view(panTiltCameraPose(robot, pan, tilt));
    const double refTilt = tilt;
    GazeSettings gs;
    gs.feedForward = feedForward;
    const VirtualCameraPlane plane(k, VirtualPlaneKind::Vertical);
    const GazeController gaze(plane, gs);
    const geometry::Twist2D base{0.0, 0.6};
    const double dt = 0.1;
    double worst = 0.0;
    int steps = 0;
    for (int i = 0; i < 23; ++i) {
      const auto view = cam.view(panTiltCameraPose(robot, pan, tilt));
      const auto pairs = pairsOf(plane, view, pan, tilt, ref, 0.0, refTilt);
      if (feedForward) QVERIFY2(pairs.size() >= 40, qPrintable(QString::number(pairs.size())));
      double u = 0, v = 0;
      for (const auto& m : sim::matchByIdentity(view, ref)) {
        u += view.features.features[std::size_t(m.query)].u;
        v += view.features.features[std::size_t(m.query)].v;
      }
      const auto n = double(sim::matchByIdentity(view, ref).size());
      if (n == 0) {
        worst = 1.0;  // lost the poster
        break;
      }
      worst =
          std::max({worst, std::abs(u / n - k.cx) / k.width, std::abs(v / n - k.cy) / k.height});
      const auto g = gaze.step(pairs, base, pan, tilt, dt);
      QVERIFY(g.feedback || pairs.empty());
      robot = sim::DiffDriveModel::integrate(robot, base, dt);
      pan += g.rates.pan * dt;
      tilt += g.rates.tilt * dt;
      ++steps;
    }
    if (feedForward) {
      QCOMPARE(steps, 23);
      QVERIFY(std::abs(robot.theta) > 1.3);  // the base did turn
    }
    qInfo("feed-forward %d: worst centroid offset %.3f of the image size", feedForward, worst);
    if (feedForward)
      QVERIFY2(worst <= 0.10, qPrintable(QString("worst offset %1").arg(worst)));
    else
      QVERIFY2(worst > 0.10, qPrintable(QString("worst offset %1").arg(worst)));
  }
}

void TestHomingGaze::gazeRespectsJointLimits() {
  const JointRange r{-1.0, 1.0};
  QCOMPARE(limitJointRate(5.0, 0.95, r, 10.0, 0.1), 0.5);  // reaches the limit exactly
  QCOMPARE(limitJointRate(2.0, 1.0, r, 10.0, 0.1), 0.0);   // at it: no further
  QCOMPARE(limitJointRate(-2.0, 1.0, r, 1.5, 0.1), -1.5);  // back in, rate-limited
  QCOMPARE(limitJointRate(std::nan(""), 0.0, r, 1.5, 0.1), 0.0);
  // The gaze controller asking for a target far to the left stops at the pan limit.
  geometry::CameraIntrinsics k;
  GazeSettings gs;
  gs.pan = {-0.5, 0.5};
  const GazeController gaze(VirtualCameraPlane(k, VirtualPlaneKind::Vertical), gs);
  std::vector<HomingPair> pairs(6);
  for (int i = 0; i < 6; ++i) {
    pairs[std::size_t(i)].xCur = pairs[std::size_t(i)].xRef = -3.0 + 0.1 * i;  // 70 deg left
    pairs[std::size_t(i)].yCur = pairs[std::size_t(i)].yRef = 0.05 * (i % 3);
  }
  double pan = 0.45;
  for (int i = 0; i < 20; ++i) pan += gaze.step(pairs, {}, pan, 0.0, 0.1).rates.pan * 0.1;
  QVERIFY2(std::abs(pan - 0.5) < 1e-12, qPrintable(QString::number(pan)));
}

void TestHomingGaze::referenceViewSwitchOnOmniVisibility() {
  // An edge with two reference views: the robot drives towards the second view's poster. The
  // omni camera resolves a feature only when its image scale is at least 1 px (a wide,
  // low-resolution camera: f = 120 px), so the second view's features appear as the robot
  // closes in; the switch must happen within the streak of frames after the count first
  // reaches the threshold, and never before it.
  geometry::CameraIntrinsics k;
  geometry::CameraIntrinsics omniK;
  omniK.fx = omniK.fy = 120.0;
  Eigen::Isometry3d wA = Eigen::Isometry3d::Identity(), wB = Eigen::Isometry3d::Identity();
  wA.translate(Eigen::Vector3d(0.0, 1.35, 2.0));
  wB.translate(Eigen::Vector3d(0.0, 1.4, 9.0));
  sim::ProjectedFeatureCamera camA(k, sim::texturedPoster(1.0, 0.8, 60, 3, wA),
                                   sim::FeatureNoise{0.3, 1.0, 0.01}, 4);
  auto posterB = sim::texturedPoster(1.2, 0.9, 80, 8, wB);
  for (auto& f : posterB.features) f.radius = 0.03;  // coarse texture
  sim::ProjectedFeatureCamera omniB(omniK, posterB, sim::FeatureNoise{0.3, 1.0, 0.01}, 9);

  const geometry::RobotPose start{0.0, 0.0, 0.0};
  const auto refA = camA.view(panTiltCameraPose(start, 0.0, 0.0));
  auto viewA = std::make_shared<vision::FeatureSet>(refA.features);
  auto viewB = std::make_shared<vision::FeatureSet>(refA.features);  // content irrelevant here
  VisualHomingSettings hs;
  hs.camera = k;
  hs.switching.minVisible = 20;
  hs.switching.minFraction = 0.25;
  hs.switching.consecutive = 3;
  for (bool posterPresent : {true, false}) {
    VisualHoming homing(makeHomingControl(HomingController::Polar), hs);
    homing.setReferences(
        {HomingReference{viewA, 0, 0, nullptr, "A"}, HomingReference{viewB, 0, 0, nullptr, "B"}});
    QCOMPARE(homing.activeIndex(), std::size_t(0));
    int firstEnough = -1, switchedAt = -1, streak = 0;
    for (int i = 0; i < 80; ++i) {
      const geometry::RobotPose pose{0.0, 0.08 * i, 0.0};  // 8 cm per frame along the edge
      Eigen::Isometry3d wMo = Eigen::Isometry3d::Identity();
      wMo.translate(Eigen::Vector3d(pose.x, 1.4, pose.z));  // omni viewpoint, looking ahead
      wMo.rotate(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
      int visible = 0;
      if (posterPresent)
        for (const auto& f : omniB.view(wMo).features.features)
          if (f.sigma >= 1.0f) ++visible;
      const int total = int(posterB.features.size());
      const bool enough = visible >= 20 && visible >= 0.25 * total;
      streak = enough ? streak + 1 : 0;
      if (enough && firstEnough < 0) firstEnough = i;
      homing.observeOmniCount(visible, total);
      if (homing.activeIndex() == 1 && switchedAt < 0) switchedAt = i;
      if (switchedAt < 0) QVERIFY2(streak < 3, qPrintable(QString("frame %1").arg(i)));
    }
    if (posterPresent) {
      QVERIFY2(firstEnough > 10, qPrintable(QString::number(firstEnough)));  // not at the start
      QVERIFY2(switchedAt >= firstEnough && switchedAt <= firstEnough + 4,
               qPrintable(QString("first %1 switched %2").arg(firstEnough).arg(switchedAt)));
      QCOMPARE(homing.activeReference()->name, std::string("B"));
      // The pipeline still matches against A: homing holds until it matches against B.
      auto fp = std::make_shared<vision::FeatureProducts>();
      fp->features = refA.features;
      fp->reference = viewA;
      for (int i = 0; i < int(refA.features.size()); ++i) fp->matches.push_back({i, i, 1.f, 2.f});
      auto frame = std::make_shared<vision::PerceptionFrame>();
      frame->features = fp;
      BehaviourInput in;
      in.perception = frame;
      const auto out = homing.step(in);
      QVERIFY(out.active && out.twist.v == 0.0 && out.twist.omega == 0.0);
      QVERIFY2(QString::fromStdString(out.reason).contains("reference view 1"), out.reason.c_str());
    } else {
      QCOMPARE(switchedAt, -1);  // negative control: nothing appears, no switch
      QCOMPARE(homing.activeIndex(), std::size_t(0));
    }
  }
}

QTEST_GUILESS_MAIN(TestHomingGaze)
#include "test_homing_gaze.moc"
