// The omni image circle (core/calibration/image_circle.h): on omni images rendered by the
// simulator's render service (the true circle is the mirror model the renderer was given), on
// synthetic off-centre discs with noise and an occluding strut, and refusals of images without
// a disc.

#include <QtTest>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "osg_render_service.h"
#include "visnav/calibration/image_circle.h"
#include "visnav/sim/world_loader.h"
#include "visnav_build_paths.h"

using namespace visnav;

namespace {

Eigen::Isometry3d omniAt(double x, double z, double yaw) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = Eigen::Vector3d(x, 1.4, z);
  m.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return m;
}

/// A seeded texture in grey levels 60..250 (never as dark as the surround).
cv::Mat texture(cv::Size size, int seed) {
  cv::RNG rng(seed);
  cv::Mat t(size, CV_8UC3);
  rng.fill(t, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::GaussianBlur(t, t, cv::Size(0, 0), 4.0);
  cv::normalize(t, t, 60, 250, cv::NORM_MINMAX);
  return t;
}

struct Disc {
  cv::Size image{640, 640};
  double cx = 331.3, cy = 305.8, r = 287.4;
  bool strut = true;
  double noiseSigma = 8.0;
};

/// An antialiased disc (subpixel centre and radius) on black with a black blind spot, a dark
/// strut from the rim to the centre and Gaussian noise.
cv::Mat syntheticOmni(const Disc& d, int seed) {
  constexpr int kShift = 4, kScale = 1 << kShift;
  cv::Mat mask(d.image, CV_8U, cv::Scalar(0));
  const cv::Point c(int(std::lround(d.cx * kScale)), int(std::lround(d.cy * kScale)));
  cv::circle(mask, c, int(std::lround(d.r * kScale)), cv::Scalar(255), cv::FILLED, cv::LINE_AA,
             kShift);
  cv::circle(mask, c, int(std::lround(0.33 * d.r * kScale)), cv::Scalar(0), cv::FILLED, cv::LINE_AA,
             kShift);
  if (d.strut) {
    const double a = 40.0 * std::numbers::pi / 180.0;
    const cv::Point end(int(std::lround((d.cx + 1.1 * d.r * std::cos(a)) * kScale)),
                        int(std::lround((d.cy + 1.1 * d.r * std::sin(a)) * kScale)));
    cv::line(mask, c, end, cv::Scalar(0), 12, cv::LINE_AA, kShift);
  }
  cv::Mat mask3, image;
  cv::cvtColor(mask, mask3, cv::COLOR_GRAY2BGR);
  cv::multiply(texture(d.image, seed), mask3, image, 1.0 / 255.0);
  cv::Mat noise(d.image, CV_16SC3);
  cv::RNG rng(seed + 100);
  rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(d.noiseSigma));
  cv::Mat noisy;
  image.convertTo(noisy, CV_16SC3);
  noisy += noise;
  noisy.convertTo(image, CV_8UC3);  // saturating
  return image;
}

QString describe(const calibration::ImageCircle& c) {
  return QString("centre (%1, %2) radius %3, %4/%5 inliers, rms %6 px, coverage %7, contrast %8")
      .arg(c.cx, 0, 'f', 2)
      .arg(c.cy, 0, 'f', 2)
      .arg(c.radius, 0, 'f', 2)
      .arg(c.inliers)
      .arg(c.edgePoints)
      .arg(c.rmsPx, 0, 'f', 2)
      .arg(c.sectorCoverage, 0, 'f', 2)
      .arg(c.rimContrast, 0, 'f', 1);
}

void expectRefused(const cv::Mat& image, const char* expectedWords) {
  try {
    const auto c = calibration::estimateImageCircle({image});
    QFAIL(qPrintable("accepted: " + describe(c)));
  } catch (const calibration::ImageCircleError& e) {
    qInfo("refused: %s", e.what());
    QVERIFY2(std::string(e.what()).find(expectedWords) != std::string::npos, e.what());
  }
}

}  // namespace

class TestImageCircle : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void renderedOmniImages();
  void renderedWithAnotherMirror();
  void syntheticOffCentreDiscWithStrutAndNoise();
  void discClippedByTheImageFrame();
  void mirrorModelFromTheCircle();
  void imagesWithoutADiscAreRefused();

 private:
  sim::World world_;
  std::unique_ptr<sim::RenderBackend> render_;
};

void TestImageCircle::initTestCase() {
  world_ = sim::loadWorld(std::filesystem::path(visnav::build_paths::sourceDir()) /
                          "resources/worlds/default.json");
  render_ = simosg::createOsgRenderService(world_);
}

void TestImageCircle::renderedOmniImages() {
  // The truth is the mirror model the simulator renders with (world.robot.omni).
  const auto& model = world_.robot.omni;
  std::vector<cv::Mat> images;
  for (const auto& [x, z, yaw] : {std::tuple{0.0, 0.0, 0.0}, {1.5, -1.0, 1.2}, {-2.0, 1.0, 2.5}})
    images.push_back(render_->renderOmni(omniAt(x, z, yaw), model));
  for (std::size_t n : {std::size_t(1), images.size()}) {
    const std::vector<cv::Mat> use(images.begin(), images.begin() + long(n));
    calibration::ImageCircle c;
    try {
      c = calibration::estimateImageCircle(use);
    } catch (const calibration::ImageCircleError& e) {
      QFAIL(e.what());
    }
    qInfo("%zu rendered image(s): %s; true centre %.2f radius %.2f", n, qPrintable(describe(c)),
          model.centre(), model.outerRadius());
    QVERIFY2(std::hypot(c.cx - model.centre(), c.cy - model.centre()) <= 1.0,
             qPrintable(describe(c)));
    QVERIFY2(std::abs(c.radius - model.outerRadius()) <= 0.01 * model.outerRadius(),
             qPrintable(describe(c)));
  }
}

void TestImageCircle::renderedWithAnotherMirror() {
  geometry::ParabolicOmniModel model = world_.robot.omni;
  model.size = 560;
  model.h = 160.0;
  model.maxElevationDeg = 30.0;
  const auto c =
      calibration::estimateImageCircle({render_->renderOmni(omniAt(0.5, 0.5, 0.7), model)});
  qInfo("other mirror: %s; true centre %.2f radius %.2f", qPrintable(describe(c)), model.centre(),
        model.outerRadius());
  QVERIFY2(std::hypot(c.cx - model.centre(), c.cy - model.centre()) <= 1.0,
           qPrintable(describe(c)));
  QVERIFY2(std::abs(c.radius - model.outerRadius()) <= 0.01 * model.outerRadius(),
           qPrintable(describe(c)));
  // h back from the radius (eq. 2.8), given the nominal elevations.
  geometry::ParabolicOmniModel nominal = world_.robot.omni;
  nominal.maxElevationDeg = 30.0;
  const auto m = calibration::mirrorModel(c, nominal);
  QCOMPARE(m.size, 560);
  QVERIFY2(std::abs(m.h - model.h) <= 0.01 * model.h, qPrintable(QString::number(m.h)));
}

void TestImageCircle::syntheticOffCentreDiscWithStrutAndNoise() {
  for (int seed = 1; seed <= 3; ++seed) {
    Disc d;
    d.cx += 7.3 * seed - 10;
    d.cy -= 4.1 * seed;
    d.r -= 9.7 * seed;
    const auto c = calibration::estimateImageCircle({syntheticOmni(d, seed)});
    qInfo("seed %d: %s; true (%.2f, %.2f) %.2f", seed, qPrintable(describe(c)), d.cx, d.cy, d.r);
    QVERIFY2(std::hypot(c.cx - d.cx, c.cy - d.cy) <= 1.0, qPrintable(describe(c)));
    QVERIFY2(std::abs(c.radius - d.r) <= 0.01 * d.r, qPrintable(describe(c)));
  }
}

void TestImageCircle::discClippedByTheImageFrame() {
  Disc d;  // a 4:3 camera whose image cuts the disc at the top and bottom
  d.image = cv::Size(800, 600);
  d.cx = 405.6;
  d.cy = 296.2;
  d.r = 322.0;
  const auto c = calibration::estimateImageCircle({syntheticOmni(d, 7)});
  qInfo("clipped: %s", qPrintable(describe(c)));
  QVERIFY2(std::hypot(c.cx - d.cx, c.cy - d.cy) <= 1.0, qPrintable(describe(c)));
  QVERIFY2(std::abs(c.radius - d.r) <= 0.01 * d.r, qPrintable(describe(c)));
}

void TestImageCircle::mirrorModelFromTheCircle() {
  Disc d;
  d.cx = d.cy = 319.5 + 0.4;  // within 1 px of the image centre
  d.r = 300.0;
  const auto c = calibration::estimateImageCircle({syntheticOmni(d, 4)});
  const auto m = calibration::mirrorModel(c, world_.robot.omni);
  const double expectedH =
      d.r / std::tan(0.5 * (0.5 * std::numbers::pi +
                            world_.robot.omni.maxElevationDeg * std::numbers::pi / 180));
  QVERIFY2(std::abs(m.h - expectedH) <= 0.01 * expectedH, qPrintable(QString::number(m.h)));
  QVERIFY2(std::abs(m.outerRadius() - d.r) <= 0.01 * d.r,
           qPrintable(QString::number(m.outerRadius())));
  // Negative: an off-centre disc cannot be written as a mirror model (centre fixed).
  Disc off;
  const auto co = calibration::estimateImageCircle({syntheticOmni(off, 5)});
  QVERIFY_THROWS_EXCEPTION(calibration::ImageCircleError,
                           calibration::mirrorModel(co, world_.robot.omni));
  try {
    calibration::mirrorModel(co, world_.robot.omni);
  } catch (const calibration::ImageCircleError& e) {
    QVERIFY2(std::string(e.what()).find("px from the image centre") != std::string::npos, e.what());
  }
}

void TestImageCircle::imagesWithoutADiscAreRefused() {
  // A perspective image of the simulated office: no dark surround, no disc.
  geometry::CameraIntrinsics k;
  Eigen::Isometry3d wMc = Eigen::Isometry3d::Identity();
  wMc.translation() = Eigen::Vector3d(0, 1.2, 0);
  wMc.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  const cv::Mat perspective = render_->renderPerspective(wMc, k);
  try {
    const auto c = calibration::estimateImageCircle({perspective});
    QFAIL(qPrintable("perspective image accepted: " + describe(c)));
  } catch (const calibration::ImageCircleError& e) {
    qInfo("perspective image refused: %s", e.what());
  }
  // A textured bright square on black: a bright region, but not a disc.
  cv::Mat square(640, 640, CV_8UC3, cv::Scalar::all(0));
  texture(cv::Size(400, 400), 9).copyTo(square(cv::Rect(120, 120, 400, 400)));
  expectRefused(square, "not a disc");
  // Black everywhere, and texture everywhere.
  expectRefused(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0)), "no region brighter");
  // The same disc as above with its surround lit: the disc edge is gone.
  Disc d;
  cv::Mat lit = syntheticOmni(d, 3);
  cv::Mat outside(lit.size(), CV_8U, cv::Scalar(255));
  cv::circle(outside, cv::Point(int(d.cx), int(d.cy)), int(d.r) + 1, cv::Scalar(0), cv::FILLED);
  texture(lit.size(), 11).copyTo(lit, outside);
  try {
    const auto c = calibration::estimateImageCircle({lit});
    QFAIL(qPrintable("lit surround accepted: " + describe(c)));
  } catch (const calibration::ImageCircleError& e) {
    qInfo("lit surround refused: %s", e.what());
  }
  // Images of different sizes.
  QVERIFY_THROWS_EXCEPTION(
      calibration::ImageCircleError,
      calibration::estimateImageCircle({syntheticOmni(d, 1), square(cv::Rect(0, 0, 100, 100))}));
}

QTEST_GUILESS_MAIN(TestImageCircle)
#include "test_image_circle.moc"
