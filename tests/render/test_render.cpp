// Tests of the OSG render service: pixel-exact pinhole projection, lens distortion, the omni
// model (eq. 2.8) and its azimuth convention, golden images, determinism, lights, the robot
// body's node mask, texture errors, thread safety and timing. Worlds and their textures are
// made here (procedural, seeded); nothing depends on resources/.

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "osg_render_service.h"
#include "visnav_build_paths.h"

using namespace visnav;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Camera on a level head at (x, y, z) looking along heading yaw (frames.md: pMc = R_z(180)).
Eigen::Isometry3d cameraAt(double x, double y, double z, double yaw, double tilt = 0.0) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = Eigen::Vector3d(x, y, z);
  m.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix() *
               Eigen::Vector3d(-1, -1, 1).asDiagonal();
  return m;
}

/// Omni viewpoint at (x, y, z) with heading yaw: y up, z = azimuth 0.
Eigen::Isometry3d omniAt(double x, double y, double z, double yaw) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = Eigen::Vector3d(x, y, z);
  m.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return m;
}

/// A seeded procedural texture: smooth noise, then random discs and rectangles.
void writeTexture(const QString& path, int seed) {
  cv::RNG rng(seed);
  cv::Mat noise(256, 256, CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 3.0);
  for (int i = 0; i < 25; ++i) {
    const cv::Scalar colour(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255));
    const cv::Point p(rng.uniform(0, 256), rng.uniform(0, 256));
    if (i % 2)
      cv::circle(noise, p, rng.uniform(4, 30), colour, cv::FILLED, cv::LINE_8);
    else
      cv::rectangle(noise, p, p + cv::Point(rng.uniform(5, 50), rng.uniform(5, 50)), colour,
                    cv::FILLED);
  }
  QVERIFY(cv::imwrite(path.toStdString(), noise));
}

sim::Material textured(const std::string& file, double tile) {
  sim::Material m;
  m.texture = file;
  m.textureTile_m = tile;
  return m;
}

sim::Material plain(float r, float g, float b) {
  sim::Material m;
  m.colour = {r, g, b};
  return m;
}

/// A 10 m x 8 m textured room with a poster, door, pillar, boxes, docking station, two lights.
sim::World officeWorld(const std::filesystem::path& textureDir) {
  sim::World w;
  w.name = "render test office";
  w.textureDir = textureDir;
  w.floor = textured("floor.png", 1.0);
  w.ceiling = plain(0.9f, 0.9f, 0.85f);
  w.ambient = {0.3f, 0.3f, 0.3f};
  auto wall = [&](Eigen::Vector2d a, Eigen::Vector2d b, sim::Material m) {
    sim::Wall x;
    x.a = a;
    x.b = b;
    x.material = std::move(m);
    w.walls.push_back(x);
  };
  wall({-5, 4}, {5, 4}, textured("wall.png", 1.5));
  wall({5, 4}, {5, 1}, textured("wall.png", 1.5));
  wall({5, 0}, {5, -4}, textured("wall.png", 1.5));
  wall({5, -4}, {-5, -4}, textured("wall.png", 0.0));
  wall({-5, -4}, {-5, 4}, plain(0.85f, 0.85f, 0.8f));  // textureless
  sim::Door door;
  door.a = {5, 1};
  door.b = {5, 0};
  door.open = false;
  door.material = plain(0.55f, 0.35f, 0.2f);
  door.frame = plain(0.3f, 0.3f, 0.3f);
  w.doors.push_back(door);
  sim::Poster poster;  // on the wall z = 4, visible from inside (normal -z)
  poster.a = {-1.2, 4};
  poster.b = {1.2, 4};
  poster.bottom = 0.8;
  poster.top = 2.0;
  poster.material = textured("poster.png", 0.0);
  w.posters.push_back(poster);
  sim::Box cabinet;
  cabinet.centre = {-3.5, 2.5};
  cabinet.size = {1.2, 0.6};
  cabinet.yaw = 0.3;
  cabinet.height = 1.1;
  cabinet.material = textured("box.png", 0.5);
  w.boxes.push_back(cabinet);
  sim::Cylinder pillar;
  pillar.centre = {2.0, 2.0};
  pillar.radius = 0.25;
  pillar.material = plain(0.7f, 0.7f, 0.75f);
  w.cylinders.push_back(pillar);
  sim::DockingStation dock;
  dock.centre = {0, -3.6};
  dock.yaw = 0.0;  // faces +z, into the room
  dock.markers = {{-0.15, 0.1}, {0.15, 0.1}, {-0.15, -0.1}, {0.15, -0.1}};
  dock.material = plain(0.9f, 0.9f, 0.9f);
  w.docks.push_back(dock);
  sim::Light a, b;
  a.position = {-2, 2.4, 1};
  a.intensity = 0.5f;
  b.position = {3, 2.4, -2};
  b.intensity = 0.5f;
  w.lights = {a, b};
  return w;
}

/// Camera-frame point (X, Y, Z) of the targets camera at (0, 1.5, 0), heading 0 -> W.
Eigen::Vector3d targetsCameraToWorld(const Eigen::Vector3d& c) {
  return cameraAt(0, 1.5, 0, 0) * c;
}

/// A flat upright square (a thin box) centred at p_w, its face towards heading `facing`.
sim::Box flatTarget(const Eigen::Vector3d& p, double yaw, double side, sim::Material m) {
  sim::Box b;
  b.centre = {p.x(), p.z()};
  b.size = {side, 0.002};
  b.yaw = yaw;
  b.bottom = p.y() - 0.5 * side;
  b.height = side;
  b.material = std::move(m);
  return b;
}

const std::vector<Eigen::Vector3d> kPinholeTargets = {
    {0, 0, 3}, {-1.2, -0.6, 4}, {1.0, 0.7, 3.5}, {0.5, -0.5, 2}, {-0.9, 0.55, 2.5}};

struct OmniTarget {
  double azimuthDeg, elevationDeg;
  Eigen::Vector3f colour;
};
const std::vector<OmniTarget> kOmniTargets = {{60, 10, {1, 0, 0}}, {200, -20, {0, 1, 0}}};
constexpr double kOmniHeading = 0.3;
const Eigen::Vector3d kOmniCentre(0, 1.4, 0);

/// Untextured world lit by ambient 1 only: white targets for the pinhole camera, coloured
/// targets for the omni camera, dark walls.
sim::World targetsWorld() {
  sim::World w;
  w.name = "render test targets";
  w.floor = plain(0.1f, 0.1f, 0.1f);
  w.ceiling = plain(0.1f, 0.1f, 0.1f);
  w.ambient = {1, 1, 1};
  const sim::Material dark = plain(0.1f, 0.1f, 0.1f);
  for (auto [a, b] : {std::pair{Eigen::Vector2d(-8, 8), Eigen::Vector2d(8, 8)},
                      {Eigen::Vector2d(8, 8), Eigen::Vector2d(8, -8)},
                      {Eigen::Vector2d(8, -8), Eigen::Vector2d(-8, -8)},
                      {Eigen::Vector2d(-8, -8), Eigen::Vector2d(-8, 8)}}) {
    sim::Wall wall;
    wall.a = a;
    wall.b = b;
    wall.material = dark;
    w.walls.push_back(wall);
  }
  for (const auto& c : kPinholeTargets)
    w.boxes.push_back(flatTarget(targetsCameraToWorld(c), 0.0, 0.12, plain(1, 1, 1)));
  for (const auto& t : kOmniTargets) {
    const double a = t.azimuthDeg * kDeg, e = t.elevationDeg * kDeg;
    const Eigen::Vector3d rayO(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e));
    const Eigen::Vector3d rayW = omniAt(0, 0, 0, kOmniHeading).linear() * rayO;
    const double yaw = std::atan2(rayW.x(), rayW.z());
    w.boxes.push_back(flatTarget(kOmniCentre + 3.0 * rayW, yaw, 0.2,
                                 plain(t.colour.x(), t.colour.y(), t.colour.z())));
  }
  return w;
}

/// Centroids of the blobs of `mask` (8-connected, at least minArea pixels).
std::vector<cv::Point2d> blobCentroids(const cv::Mat& mask, int minArea = 20) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
  std::vector<cv::Point2d> result;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= minArea)
      result.emplace_back(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
  return result;
}

double nearestDistance(const std::vector<cv::Point2d>& points, const cv::Point2d& p) {
  double best = 1e9;
  for (const auto& q : points) best = std::min(best, cv::norm(q - p));
  return best;
}

/// OpenCV's distortion model (eq. 2.2-2.3) applied to normalised coordinates.
cv::Point2d distort(double x, double y, const std::array<double, 5>& d) {
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  return {x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x),
          y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y};
}

cv::Mat gray(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

double grayStdDev(const cv::Mat& bgr, const cv::Mat& mask = cv::Mat()) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(gray(bgr), mean, stddev, mask);
  return stddev[0];
}

double meanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d.reshape(1))[0];
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// A picture whose left half is red and right half blue, with a green band along its top.
bool writeHalvesPicture(const QString& file) {
  cv::Mat picture(100, 200, CV_8UC3, cv::Scalar(0, 0, 255));
  picture.colRange(100, 200).setTo(cv::Scalar(255, 0, 0));
  picture.rowRange(0, 20).setTo(cv::Scalar(0, 255, 0));
  return cv::imwrite(file.toStdString(), picture);
}

}  // namespace

class TestRender : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cleanupTestCase();
  void perspectiveIsTexturedAndMoves();
  void projectionIsPixelExact();
  void distortionFollowsOpenCvModel();
  void goldenImages();
  void renderingIsDeterministic();
  void omniRingAndBlindSpot();
  void omniTargetsLandWhereTheModelSays();
  void setLightChangesBrightness();
  void robotBodyIsInvisibleToRobotCameras();
  void missingTextureIsNamed();
  void noGlPlatformIsAClearError();
  void posterFacesItsNormalUnmirrored();
  void panoramaIsSeenFromInsideUnmirrored();
  void boxFaceAtlasGivesEachFaceItsCell();
  void imageSizeFollowsIntrinsics();
  void concurrentCallersGetTheSameImages();
  void timing();

 private:
  QTemporaryDir textures_;
  sim::World office_;
  std::unique_ptr<sim::RenderBackend> render_;   // office
  std::unique_ptr<sim::RenderBackend> targets_;  // targets world
  geometry::CameraIntrinsics k_;                 // 640 x 480 default
};

void TestRender::initTestCase() {
  QVERIFY(textures_.isValid());
  writeTexture(textures_.filePath("floor.png"), 1);
  writeTexture(textures_.filePath("wall.png"), 2);
  writeTexture(textures_.filePath("poster.png"), 3);
  writeTexture(textures_.filePath("box.png"), 4);
  office_ = officeWorld(textures_.path().toStdString());
  render_ = simosg::createOsgRenderService(office_);
  targets_ = simosg::createOsgRenderService(targetsWorld());
  qInfo("GL platform: %s", render_->platform().c_str());
  QVERIFY(render_->platform().starts_with("EGL") || render_->platform().starts_with("GLX"));
}

void TestRender::cleanupTestCase() {
  render_.reset();  // joins the render threads, releases GL
  targets_.reset();
}

void TestRender::perspectiveIsTexturedAndMoves() {
  const cv::Mat a = render_->renderPerspective(cameraAt(0, 1.2, 0, 0), k_);
  QCOMPARE(a.type(), CV_8UC3);
  QCOMPARE(a.cols, 640);
  QCOMPARE(a.rows, 480);
  QVERIFY2(grayStdDev(a) > 20, qPrintable(QString::number(grayStdDev(a))));
  const cv::Mat b = render_->renderPerspective(cameraAt(0.4, 1.2, 0.3, 0.25), k_);
  QVERIFY2(meanAbsDiff(a, b) > 10, qPrintable(QString::number(meanAbsDiff(a, b))));
  QCOMPARE(render_->perspectiveStats().frames >= 2, true);
  QVERIFY(render_->perspectiveStats().lastMs > 0);
}

void TestRender::projectionIsPixelExact() {
  geometry::CameraIntrinsics k;  // deliberately fx != fy and an off-centre principal point
  k.fx = 500;
  k.fy = 530;
  k.cx = 310.2;
  k.cy = 245.7;
  const cv::Mat image = targets_->renderPerspective(cameraAt(0, 1.5, 0, 0), k);
  cv::Mat mask;
  cv::threshold(gray(image), mask, 128, 255, cv::THRESH_BINARY);
  const auto blobs = blobCentroids(mask);
  QCOMPARE(blobs.size(), kPinholeTargets.size());
  for (const auto& c : kPinholeTargets) {
    const cv::Point2d expected(k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy);
    const double error = nearestDistance(blobs, expected);
    QVERIFY2(
        error < 0.5,
        qPrintable(
            QString("target (%1, %2, %3): %4 px off").arg(c.x()).arg(c.y()).arg(c.z()).arg(error)));
  }
}

void TestRender::distortionFollowsOpenCvModel() {
  geometry::CameraIntrinsics k;
  k.distortion = {-0.25, 0.08, 0.001, -0.0015, 0.0};
  const cv::Mat image = targets_->renderPerspective(cameraAt(0, 1.5, 0, 0), k);
  QCOMPARE(image.cols, k.width);
  QCOMPARE(image.rows, k.height);
  cv::Mat mask;
  cv::threshold(gray(image), mask, 128, 255, cv::THRESH_BINARY);
  const auto blobs = blobCentroids(mask);
  QCOMPARE(blobs.size(), kPinholeTargets.size());
  for (const auto& c : kPinholeTargets) {
    const cv::Point2d n = distort(c.x() / c.z(), c.y() / c.z(), k.distortion);
    const cv::Point2d expected(k.fx * n.x + k.cx, k.fy * n.y + k.cy);
    const double error = nearestDistance(blobs, expected);
    QVERIFY2(error < 0.7, qPrintable(QString("distorted target %1 px off").arg(error)));
  }
}

void TestRender::goldenImages() {
  const bool update = qEnvironmentVariableIntValue("VISNAV_UPDATE_GOLDEN") == 1;
  const std::vector<std::pair<std::string, cv::Mat>> images = {
      {"office_perspective", render_->renderPerspective(cameraAt(-1.0, 1.2, -2.0, 0.35), k_)},
      {"office_omni", render_->renderOmni(omniAt(0.5, 1.4, -0.5, 0.5), office_.robot.omni)}};
  for (const auto& [name, image] : images) {
    const std::string path =
        visnav::build_paths::sourcePath("/tests/render/golden/") + name + ".png";
    if (update) {
      QVERIFY(cv::imwrite(path, image));
      qInfo("wrote golden image %s", path.c_str());
      continue;
    }
    const cv::Mat golden = cv::imread(path, cv::IMREAD_COLOR);
    QVERIFY2(
        !golden.empty(),
        qPrintable(QString::fromStdString(path + " missing: run with VISNAV_UPDATE_GOLDEN=1")));
    QCOMPARE(golden.size(), image.size());
    cv::Mat diff, channelMax, bad;
    cv::absdiff(golden, image, diff);
    const double mean = cv::mean(diff.reshape(1))[0];
    cv::Mat channels[3];
    cv::split(diff, channels);
    channelMax = cv::max(channels[0], cv::max(channels[1], channels[2]));
    const double badFraction = cv::countNonZero(channelMax > 40) / double(diff.total());
    QVERIFY2(mean < 2.0 && badFraction < 0.01,
             qPrintable(QString("%1: mean abs diff %2, %3 % pixels off by > 40")
                            .arg(name.c_str())
                            .arg(mean)
                            .arg(100 * badFraction)));
  }
}

void TestRender::renderingIsDeterministic() {
  const auto pose = cameraAt(1.0, 1.0, 0.5, -0.6, 0.2);
  const cv::Mat a = render_->renderPerspective(pose, k_);
  render_->renderPerspective(cameraAt(-2, 1.5, 1, 2.0), k_);
  const cv::Mat b = render_->renderPerspective(pose, k_);
  QVERIFY(identical(a, b));
  const cv::Mat oa = render_->renderOmni(omniAt(1, 1.4, 1, 1.0), office_.robot.omni);
  render_->renderOmni(omniAt(-1, 1.4, 0, 0.0), office_.robot.omni);
  const cv::Mat ob = render_->renderOmni(omniAt(1, 1.4, 1, 1.0), office_.robot.omni);
  QVERIFY(identical(oa, ob));
}

void TestRender::omniRingAndBlindSpot() {
  const auto& model = office_.robot.omni;
  const cv::Mat image = render_->renderOmni(omniAt(0, 1.4, 0, 0), model);
  QCOMPARE(image.type(), CV_8UC3);
  QCOMPARE(image.cols, model.size);
  QCOMPARE(image.rows, model.size);
  cv::Mat inside(image.size(), CV_8U, cv::Scalar(0)), outside(image.size(), CV_8U, cv::Scalar(255)),
      ring;
  const cv::Point centre(cvRound(model.centre()), cvRound(model.centre()));
  cv::circle(inside, centre, int(model.blindSpotRadius()) - 2, cv::Scalar(255), cv::FILLED);
  cv::circle(outside, centre, int(model.outerRadius()) + 2, cv::Scalar(0), cv::FILLED);
  cv::Mat ringOuter(image.size(), CV_8U, cv::Scalar(0));
  cv::circle(ringOuter, centre, int(model.outerRadius()) - 2, cv::Scalar(255), cv::FILLED);
  cv::circle(ringOuter, centre, int(model.blindSpotRadius()) + 2, cv::Scalar(0), cv::FILLED);
  double maxInside = 0, maxOutside = 0;
  cv::minMaxLoc(gray(image), nullptr, &maxInside, nullptr, nullptr, inside);
  cv::minMaxLoc(gray(image), nullptr, &maxOutside, nullptr, nullptr, outside);
  QCOMPARE(maxInside, 0.0);
  QCOMPARE(maxOutside, 0.0);
  QVERIFY2(grayStdDev(image, ringOuter) > 20,
           qPrintable(QString::number(grayStdDev(image, ringOuter))));
  cv::Mat dark = (gray(image) < 3) & ringOuter;
  QVERIFY2(cv::countNonZero(dark) < 0.01 * cv::countNonZero(ringOuter), "black holes in the ring");
}

void TestRender::omniTargetsLandWhereTheModelSays() {
  const auto& model = office_.robot.omni;
  const cv::Mat image = targets_->renderOmni(
      omniAt(kOmniCentre.x(), kOmniCentre.y(), kOmniCentre.z(), kOmniHeading), model);
  std::vector<cv::Mat> bgr;
  cv::split(image, bgr);
  for (const auto& t : kOmniTargets) {
    const int strong = t.colour.x() > 0.5 ? 2 : 1;  // red or green channel
    const int weak = strong == 2 ? 1 : 2;
    const cv::Mat mask = (bgr[strong] > 150) & (bgr[weak] < 80) & (bgr[0] < 80);
    const auto blobs = blobCentroids(mask, 5);
    QCOMPARE(blobs.size(), std::size_t(1));
    // The documented convention: u = c - r sin(a), v = c - r cos(a), r from eq. 2.8.
    const double r = model.radiusForElevation(t.elevationDeg * kDeg);
    const double a = t.azimuthDeg * kDeg;
    const cv::Point2d expected(model.centre() - r * std::sin(a), model.centre() - r * std::cos(a));
    const double error = cv::norm(blobs[0] - expected);
    QVERIFY2(error < 3.0, qPrintable(QString("azimuth %1, elevation %2: %3 px off")
                                         .arg(t.azimuthDeg)
                                         .arg(t.elevationDeg)
                                         .arg(error)));
  }
}

void TestRender::setLightChangesBrightness() {
  const auto pose = cameraAt(0, 1.2, 0, 0.4);
  const double before = cv::mean(gray(render_->renderPerspective(pose, k_)))[0];
  sim::Light off = office_.lights[0];
  off.intensity = 0.0f;
  render_->setLight(0, off);
  const double dimmed = cv::mean(gray(render_->renderPerspective(pose, k_)))[0];
  QVERIFY2(before - dimmed > 5, qPrintable(QString("%1 -> %2").arg(before).arg(dimmed)));
  render_->setLight(0, office_.lights[0]);
  const double restored = cv::mean(gray(render_->renderPerspective(pose, k_)))[0];
  QCOMPARE(restored, before);
  QVERIFY_THROWS_EXCEPTION(std::out_of_range, render_->setLight(5, off));
}

void TestRender::robotBodyIsInvisibleToRobotCameras() {
  const auto camera = cameraAt(0, 1.2, 0, 0, 0.4);  // tilted down to the floor ahead
  const auto omni = omniAt(0, 1.4, 0, 0);
  geometry::RobotPose away{-4.0, -3.0, 0.0};
  render_->setRobotPose(away);
  const cv::Mat a = render_->renderPerspective(camera, k_);
  const cv::Mat oa = render_->renderOmni(omni, office_.robot.omni);
  render_->setRobotPose({0.0, 1.0, 0.5});  // right in front of the camera
  QVERIFY(identical(a, render_->renderPerspective(camera, k_)));
  render_->setRobotPose({0.0, 0.0, 0.0});  // around the omni viewpoint
  QVERIFY(identical(oa, render_->renderOmni(omni, office_.robot.omni)));
}

void TestRender::missingTextureIsNamed() {
  sim::World world = officeWorld(textures_.path().toStdString());
  world.walls[1].material.texture = "no_such_texture.png";
  try {
    simosg::createOsgRenderService(world);
    QFAIL("no exception for a missing texture");
  } catch (const std::runtime_error& e) {
    QVERIFY2(std::string(e.what()).find("no_such_texture.png") != std::string::npos, e.what());
  }
}

void TestRender::noGlPlatformIsAClearError() {
  const QByteArray saved = qgetenv("VISNAV_GL_PLATFORM");
  qputenv("VISNAV_GL_PLATFORM", "no-such-platform");
  try {
    simosg::createOsgRenderService(office_);
    QFAIL("no exception without a GL platform");
  } catch (const std::runtime_error& e) {
    QVERIFY2(std::string(e.what()).find("no offscreen OpenGL platform") != std::string::npos,
             e.what());
  }
  if (saved.isNull())
    qunsetenv("VISNAV_GL_PLATFORM");
  else
    qputenv("VISNAV_GL_PLATFORM", saved);
}

void TestRender::posterFacesItsNormalUnmirrored() {
  QVERIFY(writeHalvesPicture(textures_.filePath("halves.png")));
  sim::World w;
  w.textureDir = textures_.path().toStdString();
  w.ambient = {1, 1, 1};
  sim::Wall wall;  // centre line z = 3, 0.1 m thick: its surface towards the camera is z = 2.95
  wall.a = {-2, 3};
  wall.b = {2, 3};
  wall.material = plain(0.2f, 0.2f, 0.2f);
  w.walls.push_back(wall);
  sim::Poster poster;  // a->b along +x: normal R_y(+90 deg) x = -z, towards the camera
  poster.a = {-1, 3};
  poster.b = {1, 3};
  poster.bottom = 1.0;
  poster.top = 2.0;
  poster.material = textured("halves.png", 0.0);
  w.posters.push_back(poster);
  const auto render = simosg::createOsgRenderService(w);
  const cv::Mat image = render->renderPerspective(cameraAt(0, 1.5, 0, 0), k_);
  auto at = [&](int u, int v) { return image.at<cv::Vec3b>(v, u); };
  QVERIFY(at(220, 240)[2] > 200 && at(220, 240)[0] < 50);  // red on the image's left (at b)
  QVERIFY(at(420, 240)[0] > 200 && at(420, 240)[2] < 50);  // blue on the right (at a)
  QVERIFY(at(320, 160)[1] > 200 && at(320, 160)[2] < 50);  // green band on top
  // Seen from behind the wall (z = 5, looking back), the poster is hidden.
  const cv::Mat back = render->renderPerspective(cameraAt(0, 1.5, 5, std::numbers::pi), k_);
  const cv::Vec3b behind = back.at<cv::Vec3b>(240, 320);
  QVERIFY(behind[0] < 80 && behind[1] < 80 && behind[2] < 80);
}

void TestRender::panoramaIsSeenFromInsideUnmirrored() {
  // The poster's picture on a panorama arc from azimuth 0 (+x) to 180 deg (-x) through -z,
  // seen from its axis looking along -z: left half red on the image's left (towards to_deg).
  QVERIFY(writeHalvesPicture(textures_.filePath("halves.png")));
  sim::World w;
  w.textureDir = textures_.path().toStdString();
  w.ambient = {1, 1, 1};
  sim::Panorama wall;
  wall.centre = {0, 0};
  wall.radius = 2.0;
  wall.bottom = 1.0;
  wall.top = 2.0;
  wall.fromDeg = 0.0;
  wall.toDeg = 180.0;
  wall.material = textured("halves.png", 0.0);
  w.panoramas.push_back(wall);
  const auto render = simosg::createOsgRenderService(w);
  const cv::Mat image = render->renderPerspective(cameraAt(0, 1.5, 0, std::numbers::pi), k_);
  auto at = [&](int u, int v) { return image.at<cv::Vec3b>(v, u); };
  QVERIFY(at(220, 240)[2] > 200 && at(220, 240)[0] < 50);  // red on the left (to_deg side)
  QVERIFY(at(420, 240)[0] > 200 && at(420, 240)[2] < 50);  // blue on the right
  QVERIFY(at(320, 120)[1] > 200 && at(320, 120)[2] < 50);  // green band on top
  // The arc's outside (looking along +z, away from it) shows nothing of it.
  const cv::Vec3b away =
      render->renderPerspective(cameraAt(0, 1.5, 0, 0), k_).at<cv::Vec3b>(240, 320);
  QVERIFY(!(away[2] > 200 && away[0] < 50) && !(away[0] > 200 && away[2] < 50));
}

void TestRender::boxFaceAtlasGivesEachFaceItsCell() {
  // Six solid cells (BGR): +x red, -x green, +z blue; -z yellow, top cyan, bottom magenta.
  const std::vector<cv::Scalar> cells = {{0, 0, 255},   {0, 255, 0},   {255, 0, 0},
                                         {0, 255, 255}, {255, 255, 0}, {255, 0, 255}};
  cv::Mat atlas(200, 300, CV_8UC3);
  for (int k = 0; k < 6; ++k)
    atlas(cv::Rect(100 * (k % 3), 100 * (k / 3), 100, 100)).setTo(cells[k]);
  QVERIFY(cv::imwrite(textures_.filePath("atlas.png").toStdString(), atlas));
  sim::World w;
  w.textureDir = textures_.path().toStdString();
  w.ambient = {1, 1, 1};
  sim::Box box;
  box.centre = {0, 0};
  box.size = {0.4, 0.4};
  box.bottom = 1.0;
  box.height = 0.4;
  box.material = textured("atlas.png", 0.0);
  box.faceAtlas = true;
  w.boxes.push_back(box);
  const auto render = simosg::createOsgRenderService(w);
  const double h = std::numbers::pi / 2;
  const auto centreColour = [&](const Eigen::Isometry3d& pose) {
    return render->renderPerspective(pose, k_).at<cv::Vec3b>(240, 320);
  };
  const auto is = [](const cv::Vec3b& c, const cv::Scalar& want) {
    for (int i = 0; i < 3; ++i)
      if (std::abs(int(c[i]) - int(want[i])) > 40) return false;
    return true;
  };
  QVERIFY(is(centreColour(cameraAt(1.5, 1.2, 0, -h)), cells[0]));                // +x
  QVERIFY(is(centreColour(cameraAt(-1.5, 1.2, 0, h)), cells[1]));                // -x
  QVERIFY(is(centreColour(cameraAt(0, 1.2, 1.5, std::numbers::pi)), cells[2]));  // +z
  QVERIFY(is(centreColour(cameraAt(0, 1.2, -1.5, 0)), cells[3]));                // -z
  QVERIFY(is(centreColour(cameraAt(0, 2.5, 0, 0, -h)), cells[4]));               // top
  // Without the atlas every face shows the whole picture: the +x face's centre is a middle cell.
  w.boxes[0].faceAtlas = false;
  const auto whole = simosg::createOsgRenderService(w);
  QVERIFY(!is(whole->renderPerspective(cameraAt(1.5, 1.2, 0, -h), k_).at<cv::Vec3b>(240, 320),
              cells[0]));
}

void TestRender::imageSizeFollowsIntrinsics() {
  geometry::CameraIntrinsics small;
  small.width = 320;
  small.height = 240;
  small.fx = small.fy = 262.5;
  small.cx = 159.5;
  small.cy = 119.5;
  const auto pose = cameraAt(0, 1.2, 0, 0.2);
  const cv::Mat a = render_->renderPerspective(pose, small);
  QCOMPARE(a.cols, 320);
  QCOMPARE(a.rows, 240);
  const cv::Mat b = render_->renderPerspective(pose, k_);
  QCOMPARE(b.cols, 640);
  QCOMPARE(b.rows, 480);
  cv::Mat half;
  cv::resize(b, half, a.size(), 0, 0, cv::INTER_AREA);
  QVERIFY2(meanAbsDiff(a, half) < 20, qPrintable(QString::number(meanAbsDiff(a, half))));
  geometry::ParabolicOmniModel omni = office_.robot.omni;
  omni.size = 400;
  omni.h = 120;
  QCOMPARE(render_->renderOmni(omniAt(0, 1.4, 0, 0), omni).cols, 400);
}

void TestRender::concurrentCallersGetTheSameImages() {
  const auto p1 = cameraAt(0, 1.2, 0, 0.1), p2 = cameraAt(1, 1.2, -1, 2.0);
  const cv::Mat e1 = render_->renderPerspective(p1, k_), e2 = render_->renderPerspective(p2, k_);
  bool ok1 = true, ok2 = true;
  std::thread t1([&] {
    for (int i = 0; i < 5; ++i) ok1 = ok1 && identical(e1, render_->renderPerspective(p1, k_));
  });
  std::thread t2([&] {
    for (int i = 0; i < 5; ++i) ok2 = ok2 && identical(e2, render_->renderPerspective(p2, k_));
  });
  t1.join();
  t2.join();
  QVERIFY(ok1);
  QVERIFY(ok2);
}

void TestRender::timing() {
  constexpr int kFrames = 120;
  std::vector<double> perspective, omni;
  for (int i = 0; i < kFrames; ++i) {
    const double s = double(i) / kFrames;
    render_->renderPerspective(cameraAt(-2 + 4 * s, 1.2, -1 + 2 * s, 6.0 * s), k_);
    perspective.push_back(render_->perspectiveStats().lastMs);
    render_->renderOmni(omniAt(-2 + 4 * s, 1.4, -1 + 2 * s, 6.0 * s), office_.robot.omni);
    omni.push_back(render_->omniStats().lastMs);
  }
  const double mp = median(perspective), mo = median(omni);
  qInfo(
      "median render time over %d frames: perspective 640x480 %.2f ms, omni %dx%d %.2f ms, "
      "sum %.2f ms",
      kFrames, mp, office_.robot.omni.size, office_.robot.omni.size, mo, mp + mo);
  QVERIFY(mp < 200);
  QVERIFY(mo < 200);
}

QTEST_GUILESS_MAIN(TestRender)
#include "test_render.moc"
