// Rendered acceptance cases of issue 4 (one or two seeds each; bench/perception_bench runs the
// full statistics): rotation estimate, scale vs distance, selection on a box with repeated
// texture, ttc against ground truth on the pan-tilt camera and the omni frontal view, a
// textureless wall, and the heading with a pillar ahead-left / ahead-right.

#include <QtTest>

#include <opencv2/core.hpp>

#include "perception_bench.h"
#include "visnav_build_paths.h"

using namespace visnav;

namespace {
const std::filesystem::path kTextures = visnav::build_paths::sourcePath("/resources/textures");
}

class PerceptionTests : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { cv::setNumThreads(2); }

  void rotationEstimate() {
    const auto r = bench::rotationSweep(kTextures, 32, 0.0, vision::ExtractorKind::Sift, 500);
    qInfo() << "rotation: mean abs" << r.meanAbsDeg << "max" << r.maxAbsDeg << "plain mean"
            << r.meanAbsPlainMeanDeg;
    QVERIFY2(r.meanAbsDeg <= 1.0, qPrintable(QString::number(r.meanAbsDeg)));
    QVERIFY(r.meanAbsPlainMeanDeg > 10 * r.meanAbsDeg);  // eq. 5.1 literally: negative control
  }

  void scaleVersusDistance() {
    const auto r = bench::scaleVersusDistance(kTextures, {0.3, 0.5, 0.8, 1.1, 1.5});
    for (std::size_t i = 0; i < r.z.size(); ++i)
      qInfo() << "scale z" << r.z[i] << "sigma*z" << r.scaleTimesZ[i];
    QVERIFY2(r.maxRelDeviation <= 0.05, qPrintable(QString::number(r.maxRelDeviation)));
  }

  void selectionReducesWrongMatches() {
    const auto r = bench::selectionOnRepeatedBox(kTextures, 4);
    qInfo() << "selection: candidates" << r.candidates << "stage1" << r.afterSimilarity << "stage2"
            << r.afterMultiView << "without" << r.wrongWithout << "/" << r.matchesWithout << "with"
            << r.wrongWith << "/" << r.matchesWith;
    QVERIFY(r.matchesWith > 20);
    QVERIFY2(r.wrongShareWithout() >= 3.0 * r.wrongShareWith(),
             "selection does not cut wrong matches 3x");
    QVERIFY(r.wrongWithout > r.wrongWith);  // negative control: without selection, more outliers
  }

  void ttcAgainstGroundTruth() {
    for (auto cam : {bench::TtcCamera::PanTilt, bench::TtcCamera::OmniFrontal}) {
      const auto r = bench::ttcApproach(kTextures, cam, true, 6);
      for (int i = 0; i < r.frames; ++i)
        qInfo() << "ttc true" << r.trueTtc[std::size_t(i)] << "measured"
                << r.measuredTtc[std::size_t(i)];
      QVERIFY2(r.medianRelError <= 0.15, qPrintable(QString::number(r.medianRelError)));
      qInfo() << "mean confidence" << r.meanConfidence;
      QVERIFY(r.meanConfidence > 0.02);
    }
  }

  void texturelessWallGivesZeroConfidence() {
    const auto r = bench::ttcApproach(kTextures, bench::TtcCamera::OmniFrontal, false, 2);
    QCOMPARE(r.meanConfidence, 0.0);
    for (double t : r.measuredTtc) QCOMPARE(t, 0.0);
  }

  void headingToTheFreeSide() {
    // Pillar ahead-left (seeds 1..5) and ahead-right (seeds 101..105); the bench runs 10 each.
    // Negative controls on the same flows: eq. 3.6 over all columns (no left/right choice of
    // sec. 3.3.3) and receding cells clamped to maxTtc with full confidence (session 1).
    vision::TimeToContactGridSettings noHalves, clamped, session1;
    noHalves.hemisphereChoice = false;
    clamped.recedingAsMaxTtc = true;
    session1.hemisphereChoice = false;
    session1.recedingAsMaxTtc = true;
    int runs = 0, free = 0, freeNoHalves = 0, freeClamped = 0, freeSession1 = 0;
    for (bool left : {true, false}) {
      const auto r = bench::obstacleAhead(kTextures, left, 5, left ? 1 : 101);
      for (int i = 0; i < r.runs; ++i)
        qInfo() << (left ? "pillar left" : "pillar right") << "heading"
                << r.headingDeg[std::size_t(i)] << "gains L" << r.fields[std::size_t(i)].leftGain
                << "R" << r.fields[std::size_t(i)].rightGain << r.columns[std::size_t(i)].c_str();
      QVERIFY2(r.toFreeSide == r.runs, qPrintable(QString("pillar %1: %2 of %3 to the free side")
                                                      .arg(left ? "left" : "right")
                                                      .arg(r.toFreeSide)
                                                      .arg(r.runs)));
      runs += r.runs;
      free += r.toFreeSide;
      freeNoHalves += bench::toFreeSide(r, left, noHalves);
      freeClamped += bench::toFreeSide(r, left, clamped);
      freeSession1 += bench::toFreeSide(r, left, session1);
    }
    qInfo() << "to the free side of" << runs << ": fixed" << free << "no left/right choice"
            << freeNoHalves << "receding clamped" << freeClamped << "both (session 1)"
            << freeSession1;
    QVERIFY2(runs - freeSession1 >= 2, qPrintable(QString::number(freeSession1)));
  }
};

QTEST_MAIN(PerceptionTests)
#include "test_perception.moc"
