// The open-door check of door passing (thesis sec. 3.2 c) on ray-cast frontal views: a robot
// creeps at 0.25 m/s from 2.4 m towards a door 0.9 m wide in a textured wall, one view every
// 0.1 s (200 x 90 px, 75 deg, the omni frontal view's geometry), with seeded image noise.
// Asserts: with a wall 2.5 m behind the opening the door reads open and the depth behind it is
// within 0.25 m of the truth; a closed textured leaf reads closed, within 0.3 m of the plane; an
// untextured leaf is a homogeneous opening (closed); the base turning slowly reads open, with the
// odometry telling the turn (purged) and with the odometry missing it (estimated from the flow).
// Negative controls: the same open door measured over one frame's travel (2.5 cm, the perception
// pipeline's flow baseline) is not measured within 0.6 m; and without the estimate a turn the
// odometry missed spoils the depth.

#include <QtTest>
#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <random>

#include "visnav/navigation/door_opening_check.h"
#include "visnav/vision/perception_pipeline.h"

using namespace visnav;
using navigation::DoorOpeningCheck;
using navigation::DoorOpeningSettings;
using navigation::DoorOpeningVerdict;

namespace {

constexpr double kSpeed = 0.25, kFrameDt = 0.1, kCameraHeight = 1.4, kLintel = 2.06;
constexpr double kHalfWidth = 0.45;

geometry::CameraIntrinsics frontalK() {
  geometry::CameraIntrinsics k;
  k.fx = k.fy = 100.0 / std::tan(37.5 * M_PI / 180.0);
  k.cx = 99.5;
  k.cy = 44.5;
  return k;
}

/// Value noise: a grey level per 4 cm cell, bilinear between cells (corners at every cell).
double texture(double a, double b, unsigned salt) {
  const auto cell = [salt](long i, long j) {
    std::uint64_t h =
        std::uint64_t(i) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(j) * 0xC2B2AE3D27D4EB4Full ^ salt;
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    return double(h % 200) + 28.0;
  };
  const double u = a / 0.04, v = b / 0.04;
  const long i = long(std::floor(u)), j = long(std::floor(v));
  const double fu = u - double(i), fv = v - double(j);
  return (cell(i, j) * (1 - fu) + cell(i + 1, j) * fu) * (1 - fv) +
         (cell(i, j + 1) * (1 - fu) + cell(i + 1, j + 1) * fu) * fv;
}

enum class Opening { Through, TexturedLeaf, PlainLeaf };

/// The frontal view of a camera at `lateral` (m, + right) and `distance` before the door plane,
/// the base turned by `yaw` (rad, + left); behind the opening a textured wall `behind` m further.
cv::Mat render(double lateral, double distance, double yaw, Opening opening, double behind,
               std::mt19937& rng) {
  const auto k = frontalK();
  std::normal_distribution<double> noise(0.0, 2.0);
  cv::Mat img(90, 200, CV_8UC1);
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      // Ray in the camera frame (x right, y down, z ahead), turned into the door's frame.
      const double rx0 = (x - k.cx) / k.fx, ry = (y - k.cy) / k.fy;
      const double rx = c * rx0 - s, rz = s * rx0 + c;
      double value = 128.0;
      const double t = distance / rz;
      const double X = lateral + rx * t, up = -ry * t;  // on the door plane; above the camera
      const bool inOpening =
          std::abs(X) < kHalfWidth && up > -kCameraHeight && up < kLintel - kCameraHeight;
      if (!inOpening) {
        value = texture(X, up, 1u);
      } else if (opening == Opening::Through) {
        const double t2 = (distance + behind) / rz;
        value = texture(lateral + rx * t2, -ry * t2, 2u);
      } else if (opening == Opening::TexturedLeaf) {
        value = texture(X, up, 3u);
      }
      img.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(value + noise(rng));
    }
  return img;
}

struct Run {
  DoorOpeningVerdict verdict = DoorOpeningVerdict::Undecided;
  std::string why;
};

/// Creeps from 2.4 m towards the door until a verdict or 0.6 m. `turnRate`: the base's (rad/s);
/// `odometryTurns`: whether the odometry's heading follows it.
Run creep(Opening opening, unsigned seed, DoorOpeningSettings settings = {}, double turnRate = 0.0,
          bool odometryTurns = true) {
  std::mt19937 rng(seed);
  DoorOpeningCheck check(settings);
  const auto k = frontalK();
  double yaw = 0.0, lateral = 0.0, d = 2.4, travelled = 0.0;
  std::uint64_t n = 0;
  const double inner = 0.6 * kHalfWidth;  // 20 % of the width in from the posts
  for (; d > 0.6; ++n) {
    auto m = std::make_shared<vision::MotionProducts>();
    m->omni = true;
    m->frontalK = k;
    m->frontal = render(lateral, d, yaw, opening, 2.5, rng);
    vision::PerceptionFrame frame;
    frame.number = n + 1;
    frame.motion = m;
    // The opening's azimuths in the robot frame (+ left) and the distance along the heading, as
    // door passing gives them; the odometry in the start's frame (docs/frames.md: x left, z ahead).
    const double left = std::atan2(inner + lateral, d) - yaw;
    const double right = -std::atan2(inner - lateral, d) - yaw;
    const geometry::RobotPose odometry{-lateral, travelled, odometryTurns ? yaw : 0.0};
    check.add(frame, left, right, d / std::cos(yaw), kSpeed, turnRate, odometry, kCameraHeight,
              kLintel);
    if (check.verdict() != DoorOpeningVerdict::Undecided) break;
    // The base drives along its heading (turned left by yaw: towards -x of the door frame).
    const double step = kSpeed * kFrameDt;
    lateral -= std::sin(yaw) * step;
    d -= std::cos(yaw) * step;
    travelled += step;
    yaw += turnRate * kFrameDt;
  }
  return {check.verdict() == DoorOpeningVerdict::Undecided ? check.decideNow() : check.verdict(),
          check.explain()};
}

/// "median depth 2.31 m beyond the door plane (...)": the 2.31.
double beyond(const std::string& why) {
  const auto at = why.find("median depth ");
  return at == std::string::npos ? -99.0 : std::stod(why.substr(at + 13));
}

}  // namespace

class TestDoorOpeningCheck : public QObject {
  Q_OBJECT

 private slots:
  void openDoorAndClosedLeaf() {
    for (unsigned seed : {1u, 2u}) {
      const auto open = creep(Opening::Through, seed);
      const auto leaf = creep(Opening::TexturedLeaf, seed);
      qInfo("seed %u: open door: %s; closed leaf: %s", seed, open.why.c_str(), leaf.why.c_str());
      QCOMPARE(open.verdict, DoorOpeningVerdict::Open);
      QVERIFY2(std::abs(beyond(open.why) - 2.5) <= 0.25, open.why.c_str());
      QCOMPARE(leaf.verdict, DoorOpeningVerdict::Closed);
      QVERIFY2(std::abs(beyond(leaf.why)) <= 0.3, leaf.why.c_str());
    }
  }

  void untexturedLeafIsHomogeneous() {
    const auto r = creep(Opening::PlainLeaf, 3u);
    qInfo("plain leaf: %s", r.why.c_str());
    QCOMPARE(r.verdict, DoorOpeningVerdict::Closed);
    QVERIFY2(r.why.find("homogeneous") != std::string::npos, r.why.c_str());
  }

  void slowTurnIsPurged() {
    const auto r = creep(Opening::Through, 4u, {}, 0.06, true);
    qInfo("turning at 0.06 rad/s: %s", r.why.c_str());
    QCOMPARE(r.verdict, DoorOpeningVerdict::Open);
    QVERIFY2(std::abs(beyond(r.why) - 2.5) <= 0.25, r.why.c_str());
  }

  void turnTheOdometryMissedIsEstimated() {
    // The odometry says straight while the base turns at 0.06 rad/s: the sideways shift is
    // estimated from the flow. Negative control: without the estimate the rotation stays in
    // the flow and spoils the depth.
    const auto blind = creep(Opening::Through, 4u, {}, 0.06, false);
    qInfo("turn the odometry missed: %s", blind.why.c_str());
    QCOMPARE(blind.verdict, DoorOpeningVerdict::Open);
    QVERIFY2(std::abs(beyond(blind.why) - 2.5) <= 0.35, blind.why.c_str());
    DoorOpeningSettings uncorrected;
    uncorrected.correctResidualYaw = false;
    const auto raw = creep(Opening::Through, 4u, uncorrected, 0.06, false);
    qInfo("not estimated: %s", raw.why.c_str());
    QVERIFY2(std::abs(beyond(raw.why) - 2.5) > 0.6, raw.why.c_str());
  }

  void oneFrameBaselineCannotTell() {
    // Negative control: over one frame's 2.5 cm the radial flow in the opening is a fraction of
    // a pixel, and the depth behind the door is lost in the noise.
    DoorOpeningSettings shortBaseline;
    shortBaseline.baseline = 0.8 * kSpeed * kFrameDt;
    const auto open = creep(Opening::Through, 1u, shortBaseline);
    qInfo("one-frame baseline, open door: %s", open.why.c_str());
    QVERIFY2(std::abs(beyond(open.why) - 2.5) > 0.6, open.why.c_str());
  }
};

QTEST_APPLESS_MAIN(TestDoorOpeningCheck)
#include "test_door_opening_check.moc"
