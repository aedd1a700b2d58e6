// Tests of the operator's 3D scene view (RenderBackend::renderSceneView) in the OSG render
// service, on the default world (resources/worlds/default.json): top-down floor plan with the
// robot body where the pinhole projection of its pose lands, the pan-tilt frustum and the omni
// field drawn along their lines, robot cameras blind to both, size changes and timing; and
// geometry::lookAt / orbitPose. VISNAV_SAVE_SCENE_VIEW=file.png saves the oblique view
// (docs/screenshots/scene-view.png).

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "osg_render_service.h"
#include "visnav/geometry/look_at.h"
#include "visnav/sim/world_loader.h"
#include "visnav_build_paths.h"

using namespace visnav;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// The 960x600 view the GUI uses by default.
geometry::CameraIntrinsics viewIntrinsics(int width = 960, int height = 600, double f = 700) {
  geometry::CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = f;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

/// wMc of the pan-tilt camera (docs/frames.md): wMr * T(0, h, forward) * R_y(pan) * R_x(-tilt)
/// * R_z(180 deg).
Eigen::Isometry3d panTiltCamera(const sim::RobotConfig& robot, const geometry::RobotPose& wMr,
                                double pan, double tilt) {
  Eigen::Isometry3d rMp = Eigen::Isometry3d::Identity();
  rMp.translate(Eigen::Vector3d(0, robot.panTiltHeight, robot.panTiltForward));
  rMp.rotate(Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()));
  rMp.rotate(Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()));
  return geometry::toIsometry(wMr) * rMp *
         Eigen::Isometry3d(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
}

/// Pixel (u, v) of a W point in a pinhole view at wMv (OpenCV convention).
cv::Point2d project(const Eigen::Isometry3d& wMv, const geometry::CameraIntrinsics& k,
                    const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = wMv.inverse() * p;
  return {k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy};
}

bool inside(const cv::Mat& image, const cv::Point2d& p, int margin) {
  return p.x >= margin && p.y >= margin && p.x < image.cols - margin && p.y < image.rows - margin;
}

/// Largest per-channel difference between a and b in the (2r+1)^2 box around p.
int maxDiffAround(const cv::Mat& a, const cv::Mat& b, const cv::Point2d& p, int r = 2) {
  const cv::Rect box(cvRound(p.x) - r, cvRound(p.y) - r, 2 * r + 1, 2 * r + 1);
  cv::Mat d;
  cv::absdiff(a(box), b(box), d);
  double m = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &m);
  return int(m);
}

double grayStdDev(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(g, mean, stddev);
  return stddev[0];
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// Fraction of `points` (W) where the two images differ by more than 40 near the projection.
double changedFraction(const cv::Mat& on, const cv::Mat& off, const Eigen::Isometry3d& wMv,
                       const geometry::CameraIntrinsics& k,
                       const std::vector<Eigen::Vector3d>& points) {
  int seen = 0, changed = 0;
  for (const auto& p : points) {
    const cv::Point2d px = project(wMv, k, p);
    if (!inside(on, px, 3)) continue;
    ++seen;
    if (maxDiffAround(on, off, px) > 40) ++changed;
  }
  return seen ? double(changed) / seen : 0.0;
}

const geometry::RobotPose kRobot{0.2, 3.0, 0.15};
constexpr double kPan = 0.35, kTilt = -0.15;

}  // namespace

class TestSceneView : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cleanupTestCase();
  void lookAtFollowsTheOpenCvConvention();
  void topDownShowsFloorPlanAndRobot();
  void frustaAreDrawnAlongTheirLines();
  void robotCamerasNeverSeeRobotOrFrusta();
  void sizeChangesFollowTheIntrinsics();
  void obliqueViewAndTiming();

 private:
  sim::World world_;
  std::unique_ptr<sim::RenderBackend> render_;
  Eigen::Isometry3d wMc_;
};

void TestSceneView::initTestCase() {
  world_ = sim::loadWorld(visnav::build_paths::sourcePath("/resources/worlds/default.json"));
  render_ = simosg::createOsgRenderService(world_);
  wMc_ = panTiltCamera(world_.robot, kRobot, kPan, kTilt);
  render_->setRobotPose(kRobot);
  render_->setPanTiltCameraPose(wMc_, world_.robot.perspective);
}

void TestSceneView::cleanupTestCase() {
  render_.reset();
}

void TestSceneView::lookAtFollowsTheOpenCvConvention() {
  const Eigen::Vector3d eye(1, 2, -3), target(2, 1, 4);
  const Eigen::Isometry3d wMv = geometry::lookAt(eye, target);
  QVERIFY(wMv.linear().isUnitary(1e-9));
  QVERIFY(std::abs(wMv.linear().determinant() - 1) < 1e-9);
  const Eigen::Vector3d t = wMv.inverse() * target;  // on the optical axis, in front
  QVERIFY(std::abs(t.x()) < 1e-9 && std::abs(t.y()) < 1e-9);
  QVERIFY(std::abs(t.z() - (target - eye).norm()) < 1e-9);
  QVERIFY((wMv.inverse() * (target + Eigen::Vector3d(0, 0.5, 0))).y() < 0);  // up: image up
  QVERIFY(std::abs(wMv.linear().col(0).y()) < 1e-9);                         // level horizon
  // Looking along +z with y up, image right is W's -x (docs/frames.md).
  const Eigen::Isometry3d ahead = geometry::lookAt({0, 1, 0}, {0, 1, 5});
  QVERIFY((ahead.linear().col(0) - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-9);
  QVERIFY((ahead.linear().col(1) - Eigen::Vector3d(0, -1, 0)).norm() < 1e-9);
  // Straight down: a map with +z at the top of the image and +x to the left.
  const Eigen::Isometry3d down = geometry::lookAt({0, 10, 0}, {0, 0, 0});
  QVERIFY((down.inverse() * Eigen::Vector3d(0, 0, 1)).y() < 0);
  QVERIFY((down.inverse() * Eigen::Vector3d(1, 0, 0)).x() < 0);
  // Heading-up map for a robot heading theta = 90 deg (+x): +x to the top.
  const Eigen::Isometry3d headingUp = geometry::lookAt({0, 10, 0}, {0, 0, 0}, {1, 0, 0});
  QVERIFY((headingUp.inverse() * Eigen::Vector3d(1, 0, 0)).y() < 0);
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, geometry::lookAt(eye, eye));
  // Orbit: distance kept, target on the axis, continuous at the pole.
  const Eigen::Isometry3d orbit = geometry::orbitPose(target, 7.0, 0.6, 0.5);
  QVERIFY(std::abs((orbit.translation() - target).norm() - 7.0) < 1e-9);
  QVERIFY((orbit.inverse() * target).head<2>().norm() < 1e-9);
  QVERIFY(orbit.translation().y() > target.y());
  const Eigen::Matrix3d pole =
      geometry::orbitPose(target, 7.0, 0.6, 0.5 * std::numbers::pi).linear();
  const Eigen::Matrix3d below =
      geometry::orbitPose(target, 7.0, 0.6, 0.5 * std::numbers::pi - 1e-4).linear();
  QVERIFY((pole - below).norm() < 1e-3);
}

void TestSceneView::topDownShowsFloorPlanAndRobot() {
  const auto k = viewIntrinsics();
  const Eigen::Vector3d above(kRobot.x, 12.0, kRobot.z);
  QVERIFY(above.y() > world_.ceilingHeight);
  const Eigen::Isometry3d wMv = geometry::lookAt(above, Eigen::Vector3d(kRobot.x, 0.0, kRobot.z));
  sim::SceneViewOptions withRobot;
  withRobot.showFrusta = false;
  sim::SceneViewOptions noRobot = withRobot;
  noRobot.showRobot = false;
  const cv::Mat a = render_->renderSceneView(wMv, k, withRobot);
  const cv::Mat b = render_->renderSceneView(wMv, k, noRobot);
  QCOMPARE(a.type(), CV_8UC3);
  QCOMPARE(a.cols, 960);
  QCOMPARE(a.rows, 600);
  QVERIFY2(grayStdDev(b) > 15, qPrintable(QString::number(grayStdDev(b))));
  // On top of the robot's base (0.3 m high), behind the mast: blue with the robot, floor without.
  const Eigen::Vector3d onBase = geometry::toIsometry(kRobot) * Eigen::Vector3d(0.08, 0.3, -0.12);
  const cv::Point2d px = project(wMv, k, onBase);
  QVERIFY(inside(a, px, 3));
  const cv::Vec3b robot = a.at<cv::Vec3b>(cvRound(px.y), cvRound(px.x));
  const cv::Vec3b floor = b.at<cv::Vec3b>(cvRound(px.y), cvRound(px.x));
  const QString colours = QString("robot (%1, %2, %3), floor (%4, %5, %6) at (%7, %8)")
                              .arg(robot[0])
                              .arg(robot[1])
                              .arg(robot[2])
                              .arg(floor[0])
                              .arg(floor[1])
                              .arg(floor[2])
                              .arg(px.x)
                              .arg(px.y);
  QVERIFY2(robot[0] > robot[2] + 40, qPrintable(colours));  // the blue base, BGR
  QVERIFY2(cv::norm(cv::Vec3d(robot) - cv::Vec3d(floor)) > 40, qPrintable(colours));
  // Away from the robot (2 m), the images are the same.
  const cv::Point2d far = project(wMv, k, geometry::toIsometry(kRobot) * Eigen::Vector3d(0, 0, 2));
  QCOMPARE(maxDiffAround(a, b, far, 4), 0);
  QVERIFY(render_->sceneViewStats().frames >= 2);
}

void TestSceneView::frustaAreDrawnAlongTheirLines() {
  const auto k = viewIntrinsics();
  const auto& camera = world_.robot.perspective;
  const Eigen::Isometry3d wMv = geometry::lookAt(Eigen::Vector3d(kRobot.x, 8.0, kRobot.z + 1.0),
                                                 Eigen::Vector3d(kRobot.x, 0.0, kRobot.z + 1.0));
  sim::SceneViewOptions on;
  on.showRobot = false;
  on.frustumDepth = 2.0;
  sim::SceneViewOptions off = on;
  off.showFrusta = false;
  const cv::Mat a = render_->renderSceneView(wMv, k, on);
  const cv::Mat b = render_->renderSceneView(wMv, k, off);

  // Pan-tilt frustum: the four corner rays to depth 2 m and the far rectangle.
  const double d = on.frustumDepth;
  std::vector<Eigen::Vector3d> corners;
  for (auto [u, v] : {std::pair{-0.5, -0.5},
                      {camera.width - 0.5, -0.5},
                      {camera.width - 0.5, camera.height - 0.5},
                      {-0.5, camera.height - 0.5}})
    corners.push_back(wMc_ * Eigen::Vector3d(d * (u - camera.cx) / camera.fx,
                                             d * (v - camera.cy) / camera.fy, d));
  std::vector<Eigen::Vector3d> frustum;
  for (int i = 0; i < 4; ++i)
    for (double s = 0.15; s < 0.9; s += 0.1) {
      frustum.push_back(wMc_.translation() + s * (corners[i] - wMc_.translation()));
      frustum.push_back(corners[i] + s * (corners[(i + 1) % 4] - corners[i]));
    }
  const double frustumChanged = changedFraction(a, b, wMv, k, frustum);
  // Omni field: the circles of the lowest and highest elevation on a sphere of radius d / 2.
  Eigen::Isometry3d wMo = geometry::toIsometry(kRobot);
  wMo.translate(Eigen::Vector3d(0, world_.robot.omniHeight, 0));
  std::vector<Eigen::Vector3d> ring;
  for (double e : {world_.robot.omni.minElevationDeg, world_.robot.omni.maxElevationDeg})
    for (int i = 0; i < 24; ++i) {
      const double az = (i + 0.5) * 2 * std::numbers::pi / 24;  // between the meridians
      ring.push_back(wMo * (0.5 * d *
                            Eigen::Vector3d(std::sin(az) * std::cos(e * kDeg), std::sin(e * kDeg),
                                            std::cos(az) * std::cos(e * kDeg))));
    }
  const double ringChanged = changedFraction(a, b, wMv, k, ring);
  qInfo("frustum samples changed: %.0f %%, omni ring samples changed: %.0f %%",
        100 * frustumChanged, 100 * ringChanged);
  QVERIFY(frustumChanged > 0.9);
  QVERIFY(ringChanged > 0.9);
  // Thin lines only: a small part of the image changes, the corners not at all.
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  const double fraction = cv::countNonZero(diff > 10) / double(diff.total());
  QVERIFY2(fraction > 0.002 && fraction < 0.08, qPrintable(QString::number(fraction)));
  QCOMPARE(cv::countNonZero(diff(cv::Rect(0, 0, 60, 60))), 0);
}

void TestSceneView::robotCamerasNeverSeeRobotOrFrusta() {
  // A robot camera behind the robot looking at it, and the omni camera at the robot's own
  // viewpoint, inside the omni ring: first with robot and frustum far away, then close.
  const auto& k = world_.robot.perspective;
  const Eigen::Isometry3d camera =
      geometry::lookAt(Eigen::Vector3d(0.0, 1.3, 0.5), Eigen::Vector3d(kRobot.x, 0.8, kRobot.z));
  Eigen::Isometry3d wMo = geometry::toIsometry(kRobot);
  wMo.translate(Eigen::Vector3d(0, world_.robot.omniHeight, 0));
  const geometry::RobotPose away{0.0, 38.0, 0.0};
  render_->setRobotPose(away);
  render_->setPanTiltCameraPose(panTiltCamera(world_.robot, away, 0, 0), k);
  const cv::Mat a = render_->renderPerspective(camera, k);
  const cv::Mat oa = render_->renderOmni(wMo, world_.robot.omni);
  render_->setRobotPose(kRobot);
  render_->setPanTiltCameraPose(wMc_, k);
  const cv::Mat view = render_->renderSceneView(camera, k, {});  // robot and frusta shown here
  QVERIFY(!identical(view, a));
  QVERIFY(identical(a, render_->renderPerspective(camera, k)));
  QVERIFY(identical(oa, render_->renderOmni(wMo, world_.robot.omni)));
}

void TestSceneView::sizeChangesFollowTheIntrinsics() {
  const Eigen::Isometry3d wMv = geometry::orbitPose({0, 1, 4}, 9.0, 2.6, 0.6);
  const sim::SceneViewOptions options;
  const cv::Mat a = render_->renderSceneView(wMv, viewIntrinsics(), options);
  const cv::Mat small = render_->renderSceneView(wMv, viewIntrinsics(480, 300, 350), options);
  QCOMPARE(small.cols, 480);
  QCOMPARE(small.rows, 300);
  const cv::Mat again = render_->renderSceneView(wMv, viewIntrinsics(), options);
  QVERIFY(identical(a, again));
  cv::Mat half, diff;
  cv::resize(a, half, small.size(), 0, 0, cv::INTER_AREA);
  cv::absdiff(half, small, diff);
  const double mean = cv::mean(diff.reshape(1))[0];
  QVERIFY2(mean < 20, qPrintable(QString::number(mean)));
}

void TestSceneView::obliqueViewAndTiming() {
  const auto k = viewIntrinsics();
  const Eigen::Vector3d target(0.2, 0.5, kRobot.z + 3.0);
  const Eigen::Isometry3d wMv = geometry::lookAt({-1.2, 5.2, kRobot.z - 4.0}, target);
  const cv::Mat image = render_->renderSceneView(wMv, k, {});
  QVERIFY2(grayStdDev(image) > 20, qPrintable(QString::number(grayStdDev(image))));
  if (const QByteArray path = qgetenv("VISNAV_SAVE_SCENE_VIEW"); !path.isEmpty()) {
    QVERIFY(cv::imwrite(path.toStdString(), image));
    qInfo("wrote %s", path.constData());
  }
  constexpr int kFrames = 20;
  std::vector<double> ms;
  for (int i = 0; i < kFrames; ++i) {
    render_->renderSceneView(geometry::orbitPose(target, 11.0, 3.6 + 0.1 * i, 0.7), k, {});
    ms.push_back(render_->sceneViewStats().lastMs);
  }
  qInfo("median 3D scene view render time over %d frames: %dx%d %.2f ms", kFrames, k.width,
        k.height, median(ms));
  QVERIFY(median(ms) < 250);
}

QTEST_GUILESS_MAIN(TestSceneView)
#include "test_scene_view.moc"
