// Rendered acceptance cases of issue 4 (one or two seeds each; bench/perception_bench runs the
// full statistics): rotation estimate, scale vs distance, selection on a box with repeated
// texture, ttc against ground truth on the pan-tilt camera and the omni frontal view, a
// textureless wall, and the heading with a pillar ahead-left / ahead-right.

#include <QtTest>

#include <opencv2/core.hpp>

#include "perception_bench.h"

using namespace visnav;

namespace {
const std::filesystem::path kTextures = VISNAV_SOURCE_DIR "/resources/textures";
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
    for (bool left : {true, false}) {
      const auto r = bench::obstacleAhead(kTextures, left, 2);
      for (int i = 0; i < r.runs; ++i)
        qInfo() << "heading" << r.headingDeg[std::size_t(i)] << r.columns[std::size_t(i)].c_str();
      // Open (issue 4): with per-cell corner quotas the far wall now has flow (before: no
      // tracks on the free side, side-wall rule excluded it; 1 of 10 runs). Measured 5 of 10
      // per side: eq. 3.6 picks the equally free gap on the pillar's outer side about as often
      // as the free side; the heading rule needs a decision, see docs/thesis-errata.md.
      QEXPECT_FAIL("", "heading to the free side in about 5 of 10 runs (open, issue 4)", Continue);
      QVERIFY2(r.toFreeSide == r.runs,
               qPrintable(QString("%1 of %2").arg(r.toFreeSide).arg(r.runs)));
    }
  }
};

QTEST_MAIN(PerceptionTests)
#include "test_perception.moc"
