// The robot's heading relative to a taught omni view from the azimuths of shared features
// (omni_heading.h), on projected features: 3D points on the walls of a room around the taught
// place, projected into the parabolic omni model (eq. 2.8) from the taught pose and from a start
// turned and shifted from it, each with its own descriptor. Checks the heading against the
// truth over seeded starts with the parallax of a lateral offset, outliers among the matches,
// and the localizer reporting it at a node. Controls: views of another place give no heading;
// the plain mean of the shifts (no consensus) misses with the outliers.
#include <QtTest>
#include <cmath>
#include <opencv2/core.hpp>

#include "synthetic_places.h"
#include "visnav/geometry/omni_projection.h"
#include "visnav/geometry/planar_transform.h"
#include "visnav/navigation/localizer.h"
#include "visnav/navigation/omni_heading.h"

using namespace visnav;

namespace {

const geometry::ParabolicOmniModel kOmni{};

/// Floor-frame points (x left, y up, z forward of the taught pose) on the walls of a 6 x 5 m
/// room, at heights the omni camera (1.4 m up) sees.
std::vector<Eigen::Vector3d> roomPoints(int n, cv::RNG& rng) {
  std::vector<Eigen::Vector3d> p;
  while (int(p.size()) < n) {
    const int wall = rng.uniform(0, 4);
    const double t = rng.uniform(-1.0, 1.0), y = rng.uniform(0.6, 2.2);
    if (wall == 0) p.push_back({3.0 * t, y, 2.5});
    if (wall == 1) p.push_back({3.0 * t, y, -2.5});
    if (wall == 2) p.push_back({3.0, y, 2.5 * t});
    if (wall == 3) p.push_back({-3.0, y, 2.5 * t});
  }
  return p;
}

/// The points seen from `pose` (docs/frames.md): features at their omni pixels, descriptor i
/// for point i (+ noise), pixel noise sigma 0.5.
vision::FeatureSet view(const std::vector<Eigen::Vector3d>& points, const cv::Mat& descriptors,
                        const geometry::RobotPose& pose, cv::RNG& rng) {
  vision::FeatureSet f;
  f.kind = vision::ExtractorKind::Sift;
  std::vector<int> rows;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& w = points[i];
    // The point in the robot frame: x left, z forward.
    const auto rel = geometry::relativePose(pose, {w.x(), w.z(), 0.0});
    const auto px = geometry::projectOmni(kOmni, Eigen::Vector3d(rel.x, w.y() - 1.4, rel.z));
    if (!px) continue;
    f.features.push_back(
        {float(px->x() + rng.gaussian(0.5)), float(px->y() + rng.gaussian(0.5)), 0.f, 2.f});
    rows.push_back(int(i));
  }
  f.descriptors.create(int(rows.size()), 128, CV_32F);
  for (std::size_t k = 0; k < rows.size(); ++k)
    descriptors.row(rows[k]).copyTo(f.descriptors.row(int(k)));
  cv::Mat noise(f.descriptors.size(), CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 3.0);
  f.descriptors += noise;
  return f;
}

cv::Mat randomDescriptors(int n, cv::RNG& rng) {
  cv::Mat d(n, 128, CV_32F);
  rng.fill(d, cv::RNG::UNIFORM, 0.0, 100.0);
  return d;
}

/// `count` of `f`'s features moved to random pixels (wrong matches).
void scramble(vision::FeatureSet& f, int count, cv::RNG& rng) {
  for (int i = 0; i < count && i < int(f.size()); ++i)
    f.features[std::size_t(i)] = {rng.uniform(20.f, 620.f), rng.uniform(20.f, 620.f), 0.f, 2.f};
}

}  // namespace

class TestOmniHeading : public QObject {
  Q_OBJECT
 private slots:
  void headingOfSeededStartsWithParallaxAndOutliers() {
    // The seeded starts of the docking mission: up to 0.5 m lateral, up to 15 deg heading.
    cv::RNG rng(7);
    double worst = 0.0, worstMean = 0.0;
    for (int s = 0; s < 20; ++s) {
      const auto points = roomPoints(300, rng);
      const auto desc = randomDescriptors(300, rng);
      const auto taught = view(points, desc, {0.0, 0.0, 0.0}, rng);
      const double lateral = rng.uniform(-0.5, 0.5),
                   heading = rng.uniform(-15.0, 15.0) * M_PI / 180;
      auto current = view(points, desc, {lateral, rng.uniform(-0.2, 0.2), heading}, rng);
      scramble(current, 60, rng);  // a fifth of the view: moved things, repeated texture
      const auto h = navigation::omniHeading(current, taught, kOmni);
      QVERIFY2(h, qPrintable(QString("start %1: no heading").arg(s)));
      worst = std::max(worst, std::abs(geometry::wrapAngle(h->delta - heading)));
      // Control: the plain mean of every match's shift.
      double sum = 0.0;
      const auto matches = vision::Matcher({0.8, false}).match(current, taught);
      for (const auto& m : matches) {
        const auto& c = current.features[std::size_t(m.query)];
        const auto& t = taught.features[std::size_t(m.train)];
        const double ac = std::atan2(kOmni.centre() - c.u, kOmni.centre() - c.v);
        const double at = std::atan2(kOmni.centre() - t.u, kOmni.centre() - t.v);
        sum += geometry::wrapAngle(at - ac);
      }
      worstMean = std::max(worstMean, std::abs(sum / double(matches.size()) - heading));
    }
    qInfo("worst heading error over 20 starts: consensus %.2f deg, plain mean %.2f deg",
          worst * 180 / M_PI, worstMean * 180 / M_PI);
    QVERIFY(worst < 1.5 * M_PI / 180);
    QVERIFY(worstMean > 2.0 * worst);  // the outliers pull the mean
  }

  void anotherPlaceGivesNoHeading() {
    cv::RNG rng(11);
    const auto points = roomPoints(300, rng);
    const auto taught = view(points, randomDescriptors(300, rng), {0, 0, 0}, rng);
    const auto elsewhere = view(points, randomDescriptors(300, rng), {0, 0, 0.3}, rng);
    QVERIFY(!navigation::omniHeading(elsewhere, taught, kOmni));
  }

  void theLocalizerReportsItAtANode() {
    cv::RNG rng(3);
    const auto points = roomPoints(300, rng);
    const auto desc = randomDescriptors(300, rng);
    const auto taught = view(points, desc, {0, 0, 0}, rng);
    auto places = synthetic::places(3, 300, rng);
    places[1].views[0].features = taught;  // node 2 is this room
    navigation::LocalizerSettings s;
    s.omni = kOmni;
    navigation::Localizer loc(navigation::TopologicalGraph(synthetic::chain(3)), places, s);
    const double heading = 10.0 * M_PI / 180;
    const auto st = loc.localize(view(points, desc, {0.3, 0.0, heading}, rng));
    QVERIFY(st.state == navigation::LocalizationState::AtNode);
    QCOMPARE(st.node, std::int64_t(2));
    QVERIFY(st.headingToNode);
    qInfo("heading at node 2: %.2f deg (truth 10)", *st.headingToNode * 180 / M_PI);
    QVERIFY(std::abs(*st.headingToNode - heading) < 1.0 * M_PI / 180);
    // Control: without the omni camera, no heading.
    navigation::Localizer plain(navigation::TopologicalGraph(synthetic::chain(3)), places);
    QVERIFY(!plain.localize(view(points, desc, {0.3, 0.0, heading}, rng)).headingToNode);
  }
};

QTEST_GUILESS_MAIN(TestOmniHeading)
#include "test_omni_heading.moc"
