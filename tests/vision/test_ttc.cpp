// Time-to-contact grid and peripheral ttc on a projected-feature camera (no rendering): accuracy
// over seeds, the errata fixes of eq. 3.3, 3.5, 3.6 against their literal readings, empty cells,
// the side-wall rule and the heading choice.

#include <QtTest>

#include <algorithm>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>

#include "projected_feature_camera.h"
#include "visnav/vision/omni_perspective_view.h"
#include "visnav/vision/optical_flow.h"
#include "visnav/vision/peripheral_time_to_contact.h"
#include "visnav/vision/time_to_contact_grid.h"

using namespace visnav;

namespace {

constexpr double kV = 0.4, kDt = 5.0 / 30.0;  // 0.4 m/s, baseline of 5 frames at 30 Hz

geometry::CameraIntrinsics frontal() {
  return vision::OmniPerspectiveView(geometry::ParabolicOmniModel{}, vision::frontalViewSpec())
      .intrinsics();
}

/// Points in front of the camera: depth(u) chosen by the caller per image column.
std::vector<Eigen::Vector3d> scene(const geometry::CameraIntrinsics& k, int n, std::mt19937& rng,
                                   const std::function<double(double)>& depthAtU) {
  std::uniform_real_distribution<double> u(0, k.width - 1), v(0, k.height - 1);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) {
    const double uu = u(rng), vv = v(rng), z = depthAtU(uu);
    if (z <= 0) continue;
    p.emplace_back((uu - k.cx) / k.fx * z, (vv - k.cy) / k.fy * z, z);
  }
  return p;
}

double median(std::vector<double> v) {
  if (v.empty()) return 1e9;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

bool allFinite(const vision::TimeToContactField& f) {
  for (const auto& c : f.cells)
    if (!std::isfinite(c.ttc) || !std::isfinite(c.confidence) || !std::isfinite(c.divergence))
      return false;
  return std::isfinite(f.headingRad);
}

/// Relative ttc errors of the cells of a wall at `depth` approached at kV over kDt.
std::vector<double> wallErrors(const vision::TimeToContactGridSettings& s, double depth, int seed,
                               std::vector<double>* confidences = nullptr) {
  std::mt19937 rng(seed);
  const auto k = frontal();
  const auto pts = scene(k, 400, rng, [&](double) { return depth; });
  const auto flow =
      testing::projectedFlow(pts, k, testing::forwardAndYaw(kV * kDt, 0), kDt, 0.1, rng);
  const auto field = vision::TimeToContactGrid(s).compute(flow, k);
  const double truth = (depth - 0.5 * kV * kDt) / kV;
  std::vector<double> err;
  for (const auto& c : field.cells) {
    if (confidences) confidences->push_back(c.confidence);
    if (c.pairs > 0) err.push_back(std::abs(c.ttc - truth) / truth);
  }
  return err;
}

}  // namespace

class TimeToContactTests : public QObject {
  Q_OBJECT
 private slots:
  void cornerQuotasReachWeakCells() {
    // Left half strongly textured, right half weakly: a global budget goes to the left; per-cell
    // quotas give the right half corners too; a blank image gives none either way.
    cv::Mat img(90, 200, CV_8UC1, cv::Scalar(128));
    cv::Mat noise(90, 100, CV_8UC1);
    cv::randu(noise, 0, 255);
    noise.copyTo(img(cv::Rect(0, 0, 100, 90)));
    cv::randu(noise, 118, 138);
    noise.copyTo(img(cv::Rect(100, 0, 100, 90)));
    cv::GaussianBlur(img, img, {3, 3}, 0);
    vision::OpticalFlowSettings s;
    s.maxCorners = 60;
    auto rightCount = [](const vision::FlowField& f) {
      return std::count_if(f.vectors.begin(), f.vectors.end(),
                           [](const auto& v) { return v.from.x > 105; });
    };
    const auto global = vision::pyramidalLucasKanade(img, img, 1.0, s);
    s.cornerCols = 2;
    s.cornerRows = 1;
    s.cornersPerCell = 30;
    const auto quota = vision::pyramidalLucasKanade(img, img, 1.0, s);
    QVERIFY2(rightCount(quota) >= 20, qPrintable(QString::number(rightCount(quota))));
    QVERIFY(rightCount(quota) > rightCount(global));
    const cv::Mat blank(90, 200, CV_8UC1, cv::Scalar(90));
    QVERIFY(vision::pyramidalLucasKanade(blank, blank, 1.0, s).vectors.empty());
  }

  void maskedCornersCanTakeTheWholeImagesThreshold() {
    // A strongly textured image with a nearly flat patch (grey 126-130): masked to the patch,
    // the threshold relative to the patch's own strongest corner finds its noise; relative to
    // the whole image (qualityOverWholeImage, as the open-door check asks) it finds none.
    cv::Mat img(90, 200, CV_8UC1);
    cv::randu(img, 0, 255);
    cv::GaussianBlur(img, img, {3, 3}, 0);
    const cv::Rect patch(80, 20, 40, 50);
    cv::Mat flat(patch.size(), CV_8UC1);
    cv::randu(flat, 126, 131);
    flat.copyTo(img(patch));
    cv::Mat mask = cv::Mat::zeros(img.size(), CV_8UC1);
    mask(cv::Rect(patch.x + 4, patch.y + 4, patch.width - 8, patch.height - 8)).setTo(255);
    vision::OpticalFlowSettings s;
    s.qualityLevel = 0.01;
    const auto own = vision::pyramidalLucasKanade(img, img, 1.0, s, mask);
    s.qualityOverWholeImage = true;
    const auto whole = vision::pyramidalLucasKanade(img, img, 1.0, s, mask);
    QVERIFY2(own.vectors.size() >= 20, qPrintable(QString::number(own.vectors.size())));
    QCOMPARE(whole.vectors.size(), std::size_t(0));
    // Textured inside the mask, the whole image's threshold keeps its corners.
    mask.setTo(0);
    mask(cv::Rect(10, 20, 40, 50)).setTo(255);
    QVERIFY(vision::pyramidalLucasKanade(img, img, 1.0, s, mask).vectors.size() >= 20);
  }

  void wallApproachMatchesGroundTruth() {
    std::vector<double> all, conf;
    for (int seed = 1; seed <= 10; ++seed)
      for (double depth : {0.8, 1.6, 2.4}) {  // true ttc 2 .. 6 s
        const auto e = wallErrors({}, depth, seed, &conf);
        all.insert(all.end(), e.begin(), e.end());
      }
    QVERIFY2(median(all) <= 0.12, qPrintable(QString::number(median(all))));
    for (double c : conf) QVERIFY(c >= 0.0 && c <= 1.0);
  }

  void literalEquationsFail() {
    // eq. 3.3 as printed (all pairs divided by du, dv; normalised by 1/n): far off.
    vision::TimeToContactGridSettings literal33;
    literal33.literalDivergence = true;
    std::vector<double> e33;
    for (int seed = 1; seed <= 5; ++seed) {
      const auto e = wallErrors(literal33, 1.6, seed);
      e33.insert(e33.end(), e.begin(), e.end());
    }
    QVERIFY2(median(e33) > 0.5, qPrintable(QString::number(median(e33))));
    // eq. 3.5 as printed (no abs, 1/n with m terms): negative or > 1 confidences.
    vision::TimeToContactGridSettings literal35;
    literal35.literalConfidence = true;
    bool outside = false;
    for (int seed = 1; seed <= 5 && !outside; ++seed) {
      std::vector<double> conf;
      wallErrors(literal35, 2.4, seed, &conf);
      for (double c : conf) outside |= c < 0.0 || c > 1.0;
    }
    QVERIFY(outside);
  }

  void emptyFlowGivesZeroNotNaN() {
    const auto k = frontal();
    const vision::TimeToContactGrid grid;
    for (const auto& flow :
         {vision::FlowField{}, vision::FlowField{{{{10, 10}, {10, 10}}}, 0.0, 1}}) {
      const auto f = grid.compute(flow, k);
      QCOMPARE(int(f.cells.size()), 50);
      for (const auto& c : f.cells) QVERIFY(c.ttc == 0.0 && c.confidence == 0.0);
      QVERIFY(f.turnAround && f.headingColumn == -1 && allFinite(f));
    }
  }

  void sideWallRuleExcludesColumns() {
    // Texture only on the right half: the left half is a textureless side wall.
    std::mt19937 rng(5);
    const auto k = frontal();
    const auto pts = scene(k, 400, rng, [&](double u) { return u > k.cx ? 2.0 : -1.0; });
    const auto flow =
        testing::projectedFlow(pts, k, testing::forwardAndYaw(kV * kDt, 0), kDt, 0.1, rng);
    const auto f = vision::TimeToContactGrid().compute(flow, k);
    QVERIFY(allFinite(f));
    QVERIFY(f.sideWallLeft && !f.sideWallRight && !f.turnAround);
    for (int c = 0; c <= 5; ++c)
      QVERIFY2(f.excluded[std::size_t(c)], qPrintable(QString::number(c)));
    QVERIFY(f.headingColumn >= 6);
  }

  void headingAvoidsTheObstacle() {
    const auto k = frontal();
    for (bool obstacleLeft : {true, false}) {
      int toFreeSide = 0;
      for (int seed = 1; seed <= 10; ++seed) {
        std::mt19937 rng(seed);
        const auto pts = scene(k, 500, rng, [&](double u) {
          const bool left = u < k.cx;
          return left == obstacleLeft ? 1.0
                                      : 4.0;  // near obstacle on one side, far wall on the other
        });
        const auto flow =
            testing::projectedFlow(pts, k, testing::forwardAndYaw(kV * kDt, 0), kDt, 0.1, rng);
        const auto f = vision::TimeToContactGrid().compute(flow, k);
        QVERIFY(allFinite(f));
        toFreeSide += obstacleLeft ? f.headingRad < 0 : f.headingRad > 0;
      }
      QVERIFY2(toFreeSide >= 9, qPrintable(QString::number(toFreeSide)));
    }
  }

  void recedingCellsHaveNoTimeToContact() {
    // A near obstacle (1 m) on u in [70, 100) before a far wall (4 m): pairs across its outer
    // edge (away from the focus of expansion) diverge negatively. Such a cell has no ttc value
    // (ttc 0, confidence 0); clamped to maxTtc (session 1) it looked perfectly consistent.
    const auto k = frontal();
    vision::TimeToContactGridSettings clamped;
    clamped.recedingAsMaxTtc = true;
    int receding = 0, clampedConfident = 0;
    for (int seed = 1; seed <= 5; ++seed) {
      std::mt19937 rng(seed);
      const auto pts = scene(k, 500, rng, [](double u) { return u >= 70 && u < 100 ? 1.0 : 4.0; });
      const auto flow =
          testing::projectedFlow(pts, k, testing::forwardAndYaw(kV * kDt, 0), kDt, 0.1, rng);
      const auto f = vision::TimeToContactGrid().compute(flow, k);
      const auto g = vision::TimeToContactGrid(clamped).compute(flow, k);
      QVERIFY(allFinite(f) && allFinite(g));
      for (int r = 0; r < f.rows; ++r) {
        const auto& c = f.at(r, 3);  // u in [60, 80): the obstacle's outer edge at u = 70
        if (!c.receding) continue;
        ++receding;
        QVERIFY(c.divergence <= 0 && c.ttc == 0.0 && c.confidence == 0.0 && c.pairs > 0);
        clampedConfident += g.at(r, 3).ttc == clamped.maxTtc && g.at(r, 3).confidence > 0.5;
      }
      for (const auto& c : f.cells) QVERIFY(c.receding ? c.divergence <= 0 : c.ttc >= 0);
    }
    qInfo() << "receding edge cells" << receding << "clamped with confidence > 0.5"
            << clampedConfident;
    QVERIFY(receding >= 5);
    QVERIFY(clampedConfident >= receding / 2);  // negative control
  }

  void literalEq36RewardsOneTurnDirection() {
    // A wall straight ahead: the fixed rule keeps the heading near straight on; the literal
    // argmax(ttc * conf - dTheta) (signed, dTheta in degrees) always turns to one side.
    const auto k = frontal();
    for (int seed = 1; seed <= 5; ++seed) {
      std::mt19937 rng(seed);
      const auto pts = scene(k, 400, rng, [](double) { return 2.0; });
      const auto flow =
          testing::projectedFlow(pts, k, testing::forwardAndYaw(kV * kDt, 0), kDt, 0.1, rng);
      const auto f = vision::TimeToContactGrid().compute(flow, k);
      QVERIFY2(f.headingColumn >= 2 && f.headingColumn <= 7,
               qPrintable(QString::number(f.headingColumn)));
      int literal = 0;
      double best = -1e300;
      for (int c = 0; c < f.cols; ++c) {
        const double s = f.columnTtc[std::size_t(c)] * f.columnConfidence[std::size_t(c)] -
                         f.columnDirectionRad[std::size_t(c)] * 180.0 / std::numbers::pi;
        if (s > best) best = s, literal = c;
      }
      QCOMPARE(literal, f.cols - 1);
    }
  }

  void peripheralTimeToContact() {
    // A pole 2 m to the left at 1.2 m ahead (bearing 59 deg), seen by the left peripheral view
    // (eq. 3.4).
    const geometry::ParabolicOmniModel m;
    const vision::OmniPerspectiveView view(m, vision::leftPeripheralViewSpec());
    const auto& k = view.intrinsics();
    std::mt19937 rng(2);
    std::vector<Eigen::Vector3d> pts;  // in the view camera frame
    for (int i = 0; i < 60; ++i)
      pts.push_back(view.oRv().transpose() * Eigen::Vector3d(2.0, -0.4 + i * 0.013, 1.2));
    // Robot moves forward along O's z by kV*kDt: in V coordinates points move by -oRv^T z.
    Eigen::Isometry3d newMold = Eigen::Isometry3d::Identity();
    newMold.translation() = -view.oRv().transpose() * Eigen::Vector3d(0, 0, kV * kDt);
    const auto flow = testing::projectedFlow(pts, k, newMold, kDt, 0.05, rng);
    const auto p = vision::peripheralTimeToContact(flow, k, view.oRv());
    const double truth = (1.2 - 0.5 * kV * kDt) / kV;
    QVERIFY(p.estimates > 20);
    QVERIFY2(std::abs(p.ttc - truth) / truth < 0.1, qPrintable(QString::number(p.ttc)));
    QVERIFY(p.confidence > 0.0 && p.confidence <= 1.0);
    QCOMPARE(vision::peripheralTimeToContact({}, k, view.oRv()).ttc, 0.0);
  }
};

QObject* makeTimeToContactTests() {
  return new TimeToContactTests;
}

#include "test_ttc.moc"
