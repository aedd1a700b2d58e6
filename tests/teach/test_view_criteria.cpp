// Control criteria of sec. 6.2.1 (vision::viewCriteria) and the teach-time waypoint quality built
// on them, with numbers: uniform spread -> entropy 1 and spread ~1, one cell -> 0, two cells ->
// log_10 2; centroid deviation (the text) against the printed eq. 6.5; C_n of eq. 6.2; warnings
// at the configurable thresholds; the default edge-type rule.

#include <QtTest>
#include <cmath>
#include <opencv2/core.hpp>

#include "visnav/teach/edge_rules.h"
#include "visnav/teach/waypoint_quality.h"
#include "visnav/vision/vision_error.h"

using namespace visnav;
using vision::CriteriaImage;

namespace {

const CriteriaImage kImage = CriteriaImage::centred(640, 480);

std::vector<cv::Point2f> grid(int cols, int rows, float x0, float x1, float y0, float y1) {
  std::vector<cv::Point2f> p;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      p.emplace_back(x0 + (x1 - x0) * (c + 0.5f) / cols, y0 + (y1 - y0) * (r + 0.5f) / rows);
  return p;
}

/// n SIFT-like features at random places with random descriptors (distinct enough for the ratio
/// test to pair each with itself).
vision::FeatureSet randomFeatures(int n, int seed, const CriteriaImage& image = kImage) {
  vision::FeatureSet s;
  s.kind = vision::ExtractorKind::Sift;
  cv::RNG rng(seed);
  for (int i = 0; i < n; ++i) {
    vision::AugmentedFeature f;
    f.u = rng.uniform(0.f, float(image.width - 1));
    f.v = rng.uniform(0.f, float(image.height - 1));
    f.sigma = 2.f;
    s.features.push_back(f);
  }
  s.descriptors.create(n, 128, CV_32F);
  rng.fill(s.descriptors, cv::RNG::UNIFORM, 0.f, 255.f);
  return s;
}

bool contains(const std::vector<std::string>& all, const std::string& part) {
  for (const auto& s : all)
    if (s.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

class TestViewCriteria : public QObject {
  Q_OBJECT
 private slots:
  void uniformSpreadHasEntropyOne() {
    // 20 x 20 grid over the whole image: every column and row of the 10 x 10 partition holds 10 %.
    const auto c = vision::viewCriteria(grid(20, 20, -0.5f, 639.5f, -0.5f, 479.5f), kImage);
    QCOMPARE(c.count, std::size_t(400));
    QVERIFY(std::abs(c.entropyU - 1.0) < 1e-12);
    QVERIFY(std::abs(c.entropyV - 1.0) < 1e-12);
    // Discrete uniform over 20 positions: variance = (20² - 1)/12 step², spread = 399/400.
    QVERIFY(std::abs(c.spreadU - 399.0 / 400.0) < 1e-6);
    QVERIFY(std::abs(c.spreadV - 399.0 / 400.0) < 1e-6);
    QVERIFY(c.centroidDeviationU < 1e-3 && c.centroidDeviationV < 1e-3);
    // Random uniform positions: close to 1 as well.
    const auto r = vision::viewCriteria(randomFeatures(2000, 3), kImage);
    QVERIFY2(r.entropyU > 0.99 && r.entropyV > 0.99, qPrintable(QString::number(r.entropyU)));
    QVERIFY(std::abs(r.spreadU - 1.0) < 0.08 && std::abs(r.spreadV - 1.0) < 0.08);
  }

  void oneCellHasEntropyZero() {
    // 50 features inside the cell [128, 192) x [96, 144).
    const auto c = vision::viewCriteria(grid(5, 10, 130.f, 190.f, 100.f, 140.f), kImage);
    QCOMPARE(c.entropyU, 0.0);
    QCOMPARE(c.entropyV, 0.0);
    QVERIFY(c.spreadU < 0.01 && c.spreadV < 0.01);
    // Two columns with half of the features each: E_u = log_10 2.
    auto two = grid(1, 10, 10.f, 20.f, -0.5f, 479.5f);
    for (auto p : grid(1, 10, 600.f, 610.f, -0.5f, 479.5f)) two.push_back(p);
    const auto t = vision::viewCriteria(two, kImage);
    QVERIFY(std::abs(t.entropyU - std::log10(2.0)) < 1e-12);
    QVERIFY(std::abs(t.entropyV - 1.0) < 1e-12);  // the rows are uniform
    // No features: 0, not NaN.
    const auto e = vision::viewCriteria(std::vector<cv::Point2f>{}, kImage);
    QCOMPARE(e.entropyU, 0.0);
    QCOMPARE(e.spreadU, 0.0);
  }

  void outsidePositionsCountInBorderCells() {
    const std::vector<float> u{-5.f, -0.5f, 639.4f, 700.f};
    // Two in the first column, two in the last: log_10 2.
    QVERIFY(std::abs(vision::axisEntropy(u, 640) - std::log10(2.0)) < 1e-12);
    QVERIFY_THROWS_EXCEPTION(vision::VisionError, vision::axisEntropy(u, 0));
    QVERIFY_THROWS_EXCEPTION(vision::VisionError,
                             vision::viewCriteria(std::vector<cv::Point2f>{}, CriteriaImage{}));
  }

  void centroidDeviationFollowsTheText() {
    // Symmetric about the principal point, on both borders: the centroid is centred, so the
    // deviation is 0; the printed eq. 6.5 (mean |u_i - u0|) gives 319.5 px, calling the widest
    // possible spread bad (docs/thesis-errata.md).
    const std::vector<cv::Point2f> sym{{0.f, 0.f}, {639.f, 479.f}, {0.f, 479.f}, {639.f, 0.f}};
    const auto c = vision::viewCriteria(sym, kImage);
    QVERIFY(c.centroidDeviationU < 1e-9 && c.centroidDeviationV < 1e-9);
    QVERIFY(std::abs(c.meanAbsoluteOffsetU - 319.5) < 1e-9);
    QVERIFY(std::abs(c.spreadU - 3.0 * 639.0 * 639.0 / (640.0 * 640.0)) < 1e-9);  // the maximum
    // All features in the right half: centroid at u = 479.5, half-way to the border.
    const auto right = vision::viewCriteria(grid(10, 10, 319.5f, 639.5f, -0.5f, 479.5f), kImage);
    QVERIFY(std::abs(right.centroidDeviationU - 160.0) < 1e-3);
    QVERIFY(std::abs(right.centroidDeviationUNorm - 0.5) < 1e-3);
    QVERIFY(right.centroidDeviationV < 1e-3);
  }

  void normalisedCorrespondences() {
    const vision::CorrespondenceLimits l;  // n_min 3, n_max 40
    QCOMPARE(vision::normalisedCorrespondences(0, l), 0.0);
    QCOMPARE(vision::normalisedCorrespondences(2, l), 0.0);
    QCOMPARE(vision::normalisedCorrespondences(3, l), 3.0 / 40.0);
    QCOMPARE(vision::normalisedCorrespondences(20, l), 0.5);
    QCOMPARE(vision::normalisedCorrespondences(40, l), 1.0);
    QCOMPARE(vision::normalisedCorrespondences(400, l), 1.0);
    QCOMPARE(vision::normalisedCorrespondences(5, {10, 40}), 0.0);
  }

  void matchedPairCriteria() {
    const auto current = randomFeatures(300, 11);
    // The reference saw only the features of the current view's left half.
    std::vector<int> leftIdx;
    for (int i = 0; i < int(current.size()); ++i)
      if (current.features[i].u < 320.f) leftIdx.push_back(i);
    const auto reference = current.subset(leftIdx);
    const auto matches = vision::Matcher().match(current, reference);
    QCOMPARE(matches.size(), leftIdx.size());
    const auto c = vision::correspondenceCriteria(current, kImage, reference, kImage, matches);
    QCOMPARE(c.correspondences, leftIdx.size());
    QCOMPARE(c.normalisedCorrespondences, 1.0);
    // Matched features fill the left five columns: E_u = log_10 5, all rows: E_v near 1.
    QVERIFY2(std::abs(c.current.entropyU - std::log10(5.0)) < 0.02,
             qPrintable(QString::number(c.current.entropyU)));
    QVERIFY(c.current.entropyV > 0.97);
    QVERIFY(std::abs(c.current.centroidDeviationUNorm - 0.5) < 0.06);
    QCOMPARE(c.reference.count, leftIdx.size());
    // The unmatched view spreads over everything.
    QVERIFY(vision::viewCriteria(current, kImage).entropyU > 0.97);
    std::vector<vision::FeatureMatch> bad{{0, int(reference.size())}};
    QVERIFY_THROWS_EXCEPTION(vision::VisionError, vision::correspondenceCriteria(
                                                      current, kImage, reference, kImage, bad));
  }

  void waypointQualityWarnsWhenWeak() {
    const vision::Matcher matcher;
    const teach::QualityThresholds defaults;  // 80 features, entropy 0.6, 5 shared
    const auto rich = randomFeatures(400, 5);
    // A rich view that shares 100 features with the previous waypoint: no warning.
    std::vector<int> some;
    for (int i = 0; i < 100; ++i) some.push_back(i);
    const auto previous = rich.subset(some);
    const auto good = teach::assessView("omni", rich, kImage, &previous, matcher, defaults);
    QVERIFY2(good.warnings.empty(), good.warnings.empty() ? "" : good.warnings[0].c_str());
    QCOMPARE(good.sharedWithPrevious.value(), std::size_t(100));

    // 40 features bunched in one corner, nothing shared with the previous waypoint.
    auto bunched = randomFeatures(40, 6, CriteriaImage::centred(60, 40));
    const auto unrelated = randomFeatures(200, 99);
    const auto weak = teach::assessView("pantilt", bunched, kImage, &unrelated, matcher, defaults);
    QCOMPARE(weak.warnings.size(), std::size_t(4));
    QVERIFY(contains(weak.warnings, "40 features (< 80)"));
    QVERIFY(contains(weak.warnings, "E_u 0.00 (< 0.60)"));
    QVERIFY(contains(weak.warnings, "E_v 0.00 (< 0.60)"));
    QVERIFY(contains(weak.warnings, "0 features shared with the previous waypoint (< 5)"));
    teach::WaypointQuality q{{good, weak}};
    QVERIFY(q.weak());
    QCOMPARE(q.warnings().size(), std::size_t(4));
    QVERIFY(q.warnings()[0].rfind("pantilt: ", 0) == 0);
    QVERIFY(!teach::WaypointQuality{{good}}.weak());

    // Thresholds are configurable: 40 bunched features pass lowered thresholds.
    teach::QualityThresholds lenient{30, 0.0, 0};
    QVERIFY(teach::assessView("pantilt", bunched, kImage, &unrelated, matcher, lenient)
                .warnings.empty());
    // Without a previous waypoint nothing is shared, and nothing is warned about it.
    const auto first = teach::assessView("omni", rich, kImage, nullptr, matcher, defaults);
    QVERIFY(!first.sharedWithPrevious);
    QVERIFY(first.warnings.empty());
  }

  void defaultEdgeTypes() {
    using store::EdgeType;
    using store::NodeType;
    const NodeType types[] = {NodeType::Room, NodeType::Door, NodeType::Corridor};
    const EdgeType expected[3][3] = {
        // to: room, door, corridor
        {EdgeType::OpenSpace, EdgeType::Door, EdgeType::OpenSpace},  // from room
        {EdgeType::Door, EdgeType::Door, EdgeType::Door},            // from door
        {EdgeType::OpenSpace, EdgeType::Door, EdgeType::Corridor},   // from corridor
    };
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        QCOMPARE(teach::defaultEdgeType(types[a], types[b]), expected[a][b]);
    QVERIFY(contains(teach::defaultBehaviours(EdgeType::Door), "door_passing"));
    QVERIFY(contains(teach::defaultBehaviours(EdgeType::Corridor), "corridor_centering"));
    QVERIFY(!contains(teach::defaultBehaviours(EdgeType::OpenSpace), "door_passing"));
  }
};

QTEST_GUILESS_MAIN(TestViewCriteria)
#include "test_view_criteria.moc"
