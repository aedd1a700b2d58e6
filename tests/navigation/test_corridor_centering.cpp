// Corridor centering (issue 7, sec. 3.3.1, eq. 3.1) rendered in the default world's corridor
// (walls textured, doors closed; bench/reactive_scenes.h): from a quarter of the width (0.6 m)
// off the centre line the robot returns to the centre. Negative controls: eq. 3.1 with its sign
// flipped drives to the wall; without centering (constant velocity) the offset stays.
// In the same run its wall fits pull a course frame placed 0.35 m and 8 deg wrong onto the
// corridor (corridor_frame_alignment.h); the control, the same frame left alone, stays wrong.

#include <QtTest>
#include <cmath>
#include <opencv2/core.hpp>

#include "reactive_test_paths.h"
#include "visnav/navigation/constant_velocity.h"
#include "visnav/navigation/corridor_centering.h"
#include "visnav/navigation/corridor_frame_alignment.h"
#include "visnav/navigation/course_frame.h"
#include "visnav/navigation/subsumption_arbiter.h"

using namespace visnav;

namespace {

/// Mean |x| (true lateral offset from the centre line) over the last `seconds` of the run.
double meanAbsOffset(const bench::ReactiveRun& r, double seconds) {
  double sum = 0;
  int n = 0;
  for (const auto& s : r.trace)
    if (s.time >= r.seconds - seconds) sum += std::abs(s.x), ++n;
  return n ? sum / n : 1e9;
}

/// Places two course frames at the first step with the same error (the taught frame here is the
/// world: the centre line x = 0 along +z): `aligned`, which the wrapped layer aligns, and
/// `fixed`, left alone (the control). Remembers the last odometry.
class FrameProbe final : public navigation::Behaviour {
 public:
  FrameProbe(std::shared_ptr<navigation::Behaviour> inner,
             std::shared_ptr<navigation::CourseFrame> aligned, geometry::RobotPose wrongStart)
      : aligned_(std::move(aligned)), inner_(std::move(inner)), wrongStart_(wrongStart) {}
  std::string name() const override { return inner_->name(); }
  navigation::BehaviourOutput step(const navigation::BehaviourInput& in) override {
    if (!aligned_->placed()) {
      aligned_->place(wrongStart_, in.odometry);
      fixed.place(wrongStart_, in.odometry);
    }
    odometry = in.odometry;
    return inner_->step(in);
  }
  navigation::CourseFrame fixed;
  geometry::RobotPose odometry;

 private:
  std::shared_ptr<navigation::CourseFrame> aligned_;
  std::shared_ptr<navigation::Behaviour> inner_;
  geometry::RobotPose wrongStart_;
};

}  // namespace

class TestCorridorCentering : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { cv::setNumThreads(2); }

  void returnsToTheCentre() {
    auto sc = bench::centeringScenario(test::reactivePaths(tmp_), 0.6,
                                       bench::CenteringVariant::Centering);
    // The scene starts at x 0.6, z 12, heading +z; the frames are told x 0.95 and 8 deg left.
    constexpr double kDeg = 3.14159265358979 / 180.0;
    const geometry::RobotPose wrong{0.95, 12.0, 8 * kDeg};
    auto frame = std::make_shared<navigation::CourseFrame>();
    auto alignment = std::make_shared<navigation::CorridorFrameAlignment>(
        std::make_shared<navigation::CorridorCentering>(sc.reactive.corridorCentering), frame,
        geometry::RobotPose{0.0, 9.0, 0.0}, geometry::RobotPose{0.0, 16.0, 0.0});
    auto probe = std::make_shared<FrameProbe>(alignment, frame, wrong);
    // As on a mission's corridor edge, a course layer lies below: the aligned layer lets go
    // where it has nothing to balance (no flow yet at the start, a doorway) and this drives.
    sc.stack = std::make_shared<navigation::SubsumptionArbiter>(
        std::vector<std::shared_ptr<navigation::Behaviour>>{
            probe,
            std::make_shared<navigation::ConstantVelocity>(sc.reactive.corridorCentering.speed)});
    const auto r = bench::runReactive(sc);
    test::logRun("centering", r);
    const double tail = meanAbsOffset(r, 3.0);
    qInfo("centering from 0.60 m: mean |x| over the last 3 s %.3f m, final heading %.1f deg", tail,
          r.theta * 57.2958);
    QVERIFY(!r.collided);
    QVERIFY2(tail <= 0.15, qPrintable(QString::number(tail)));
    QVERIFY2(std::abs(r.theta) <= 10.0 / 57.2958, qPrintable(QString::number(r.theta)));

    // The frames against the truth at the end (lateral x and heading; z moved on by < 5 cm).
    const auto aligned = frame->toTaught(probe->odometry);
    const auto fixed = probe->fixed.toTaught(probe->odometry);
    const double lateral = std::abs(aligned.x - r.x), heading = std::abs(aligned.theta - r.theta);
    qInfo(
        "course frame after %d readings: lateral %.3f m, heading %.2f deg (left alone: %.3f m, "
        "%.2f deg); last width %.2f m",
        alignment->readingsUsed(), lateral, heading / kDeg, std::abs(fixed.x - r.x),
        std::abs(fixed.theta - r.theta) / kDeg,
        alignment->lastReading() ? alignment->lastReading()->width : 0.0);
    QVERIFY(alignment->readingsUsed() >= 20);
    QVERIFY2(lateral <= 0.10, qPrintable(QString::number(lateral)));
    QVERIFY2(heading <= 2.0 * kDeg, qPrintable(QString::number(heading / kDeg)));
    // The control: the same frame without the wall fits keeps its error.
    QVERIFY(std::abs(fixed.x - r.x) >= 0.3);
    QVERIFY(std::abs(fixed.theta - r.theta) >= 6.0 * kDeg);
  }

  void flippedSignDrivesToTheWall() {
    const auto r = bench::runReactive(bench::centeringScenario(
        test::reactivePaths(tmp_), 0.6, bench::CenteringVariant::FlippedSign, 8.0));
    test::logRun("flipped sign", r);
    QVERIFY2(r.collided || r.minClearance < 0.1, qPrintable(QString::number(r.minClearance)));
  }

  void withoutCenteringTheOffsetStays() {
    const auto r = bench::runReactive(bench::centeringScenario(test::reactivePaths(tmp_), 0.6,
                                                               bench::CenteringVariant::Off, 4.0));
    test::logRun("off", r);
    QVERIFY2(meanAbsOffset(r, 2.0) >= 0.5, qPrintable(QString::number(meanAbsOffset(r, 3.0))));
  }
};

QTEST_MAIN(TestCorridorCentering)
#include "test_corridor_centering.moc"
