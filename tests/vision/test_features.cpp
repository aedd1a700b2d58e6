// core/vision primitives without rendering: extractors, matcher, orientation statistics,
// reference-feature selection, camera models, omni geometry and the flow's rotation purge.
// Calibration files are in test_calibration.cpp, the ttc grid in test_ttc.cpp.

#include <QtTest>

#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "projected_feature_camera.h"
#include "visnav/geometry/omni_projection.h"
#include "visnav/vision/feature_extractor.h"
#include "visnav/vision/matcher.h"
#include "visnav/vision/omni_perspective_view.h"
#include "visnav/vision/orientation_change.h"
#include "visnav/vision/pinhole_camera.h"
#include "visnav/vision/reference_feature_selection.h"
#include "visnav/vision/vision_error.h"
#include "visnav_build_paths.h"

QObject* makeCalibrationTests();
QObject* makeTimeToContactTests();

using namespace visnav;

namespace {

cv::Mat poster() {
  const cv::Mat img =
      cv::imread(visnav::build_paths::sourcePath("/resources/textures/poster_astronaut.jpg"));
  if (img.empty()) qFatal("cannot read poster_astronaut.jpg");
  return img;
}

/// The image rotated by `deg` about its centre (positive = counter-clockwise as displayed).
cv::Mat rotated(const cv::Mat& img, double deg) {
  cv::Mat out;
  const cv::Mat R =
      cv::getRotationMatrix2D(cv::Point2f(0.5f * (img.cols - 1), 0.5f * (img.rows - 1)), deg, 1.0);
  cv::warpAffine(img, out, R, img.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar::all(128));
  return out;
}

vision::FeatureSet randomSet(int n, std::mt19937& rng) {
  vision::FeatureSet s;
  s.kind = vision::ExtractorKind::Sift;
  s.descriptors.create(n, 128, CV_32F);
  cv::RNG cvrng(rng());
  cvrng.fill(s.descriptors, cv::RNG::UNIFORM, 0, 100);
  std::uniform_real_distribution<float> ang(0, 360);
  for (int i = 0; i < n; ++i) s.features.push_back({0, 0, ang(rng), 2.f});
  return s;
}

}  // namespace

class FeatureTests : public QObject {
  Q_OBJECT
 private slots:
  void extractorKinds() {
    QVERIFY(vision::parseExtractorKind("SIFT") == vision::ExtractorKind::Sift);
    QVERIFY(vision::parseExtractorKind("orb") == vision::ExtractorKind::Orb);
    QVERIFY(vision::parseExtractorKind("Akaze") == vision::ExtractorKind::Akaze);
    try {
      vision::parseExtractorKind("surf");
      QFAIL("surf accepted");
    } catch (const vision::VisionError& e) {
      QVERIFY(QString(e.what()).contains("surf") && QString(e.what()).contains("akaze"));
    }
  }

  void extractorsFindAugmentedFeatures() {
    const cv::Mat img = poster();
    for (auto kind :
         {vision::ExtractorKind::Sift, vision::ExtractorKind::Orb, vision::ExtractorKind::Akaze}) {
      const vision::FeatureExtractor ex({kind, 300});
      const auto set = ex.extract(img);
      QVERIFY2(set.size() > 50 && set.size() <= 300,
               qPrintable(QString::fromStdString(toString(kind))));
      QCOMPARE(set.descriptors.rows, int(set.size()));
      QCOMPARE(set.descriptors.type(), kind == vision::ExtractorKind::Sift ? CV_32F : CV_8U);
      for (const auto& f : set.features) {
        QVERIFY(f.phi >= 0.f && f.phi < 360.f);
        QVERIFY(f.sigma > 0.f);
      }
    }
  }

  void siftFirstOctaveZeroKeepsGeometry() {
    // First octave 0 (default) against OpenCV's x2-upsampled first octave (-1) on the same
    // image: features matched between the two sets lie at the same place, with the same scale
    // and orientation (the mapping u = 2u' + 0.5, size x2 is right); a wrong mapping (no +0.5,
    // no x2) is visibly off. -1 finds more, finer features.
    const cv::Mat img = poster();
    vision::FeatureExtractorSettings fine{vision::ExtractorKind::Sift, 1000};
    fine.siftFirstOctave = -1;
    const auto a = vision::FeatureExtractor({vision::ExtractorKind::Sift, 1000}).extract(img);
    const auto b = vision::FeatureExtractor(fine).extract(img);
    QVERIFY2(a.size() > 100 && b.size() > a.size(), qPrintable(QString::number(a.size())));
    const auto m = vision::Matcher().match(a, b);
    QVERIFY(m.size() > 50);
    std::vector<double> dist, scale, angle, distUnmapped;
    for (const auto& mm : m) {
      const auto& fa = a.features[std::size_t(mm.query)];
      const auto& fb = b.features[std::size_t(mm.train)];
      dist.push_back(std::hypot(fa.u - fb.u, fa.v - fb.v));
      distUnmapped.push_back(std::hypot((fa.u - 0.5) / 2 - fb.u, (fa.v - 0.5) / 2 - fb.v));
      scale.push_back(std::abs(fa.sigma / fb.sigma - 1.0));
      angle.push_back(std::abs(vision::wrapDegrees(fa.phi - fb.phi)));
    }
    auto med = [](std::vector<double> v) {
      std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    qInfo() << "first octave 0:" << a.size() << "features, -1:" << b.size() << "; matched"
            << m.size() << "median |du| px" << med(dist) << "|scale-1|" << med(scale)
            << "|dphi| deg" << med(angle);
    QVERIFY(med(dist) < 0.5 && med(scale) < 0.05 && med(angle) < 2.0);
    QVERIFY(med(distUnmapped) > 20.0);  // negative control: unmapped keypoints are far off
    vision::FeatureExtractorSettings bad;
    bad.siftFirstOctave = 1;
    QVERIFY_THROWS_EXCEPTION(vision::VisionError, vision::FeatureExtractor{bad});
  }

  void badImagesAreRefused() {
    const vision::FeatureExtractor ex({vision::ExtractorKind::Orb, 100, {640, 480}});
    auto expectError = [&](const cv::Mat& m, const char* text) {
      try {
        ex.extract(m);
        QFAIL("accepted");
      } catch (const vision::ImageError& e) {
        QVERIFY2(QString(e.what()).contains(text), e.what());
      }
    };
    expectError(cv::Mat(), "empty");
    expectError(cv::Mat(480, 640, CV_32FC1, cv::Scalar(0)), "CV_32F");
    expectError(cv::Mat(240, 320, CV_8UC3, cv::Scalar(0)), "expected 640x480");
  }

  void zeroFeaturesNeverGiveNaN() {
    const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar::all(90));
    for (auto kind :
         {vision::ExtractorKind::Sift, vision::ExtractorKind::Orb, vision::ExtractorKind::Akaze}) {
      const auto set = vision::FeatureExtractor({kind, 500}).extract(blank);
      QVERIFY(set.empty());
      const auto m = vision::Matcher({0.8, true}).match(set, set);
      QVERIFY(m.empty());
      QVERIFY(!vision::circularMeanDegrees(vision::orientationChanges(set, set, m)));
      QVERIFY(!vision::circularMedianDegrees({}));
      const vision::ReferenceFeatureSelection sel;
      const auto r = sel.selectOffline(set, {set, set, set, set});
      QCOMPARE(r.counts.afterMultiView, 0);
      const auto online = sel.selectOnline(set, r.features);
      QCOMPARE(online.survivors, 0);
      QVERIFY(!online.medianChangeDeg);
    }
  }

  void circularStatisticsWrap() {
    QCOMPARE(vision::wrapDegrees(190.0), -170.0);
    QCOMPARE(vision::wrapDegrees(-180.0), 180.0);
    const std::vector<double> nearHalfTurn{179.0, -179.0, 178.0, -178.0};
    QVERIFY(std::abs(std::abs(*vision::circularMeanDegrees(nearHalfTurn)) - 180.0) < 1e-9);
    QVERIFY(std::abs(std::abs(*vision::circularMedianDegrees(nearHalfTurn)) - 180.0) < 1e-9);
    // Negative control: the plain mean of eq. 5.1 read literally averages to 0.
    double plain = 0;
    for (double a : nearHalfTurn) plain += a / nearHalfTurn.size();
    QVERIFY(std::abs(plain) < 1e-9);
    // The median ignores outliers the mean does not.
    const std::vector<double> withOutliers{10, 11, 9, 10.5, 9.5, 100, 120};
    QVERIFY(std::abs(*vision::circularMedianDegrees(withOutliers) - 10.5) < 1e-9);
    QVERIFY(std::abs(*vision::circularMeanDegrees(withOutliers) - 10.0) > 5.0);
    QVERIFY(!vision::circularMeanDegrees({0.0, 180.0}));  // cancel: undefined, not NaN
    // The resultant length: 1 for equal angles, cos(45 deg) for two a quarter turn apart, and
    // across the wrap as for angles that do not wrap.
    QCOMPARE(vision::circularMean({30.0, 30.0, 390.0})->resultantLength, 1.0);
    const auto quarter = *vision::circularMean({170.0, -100.0});
    QVERIFY(std::abs(quarter.resultantLength - std::sqrt(0.5)) < 1e-12);
    QVERIFY(std::abs(quarter.deg - -145.0) < 1e-9);
  }

  void rotationFromOrientationChanges() {
    // Image content turned by +deg (counter-clockwise as displayed) = camera rotated by -deg
    // about its optical axis; OpenCV's clockwise-positive phi changes by -deg.
    const cv::Mat img = poster();
    const vision::FeatureExtractor ex({vision::ExtractorKind::Sift, 500});
    const auto ref = ex.extract(img);
    const vision::Matcher matcher;
    for (double deg : {30.0, 170.0, -175.0}) {
      const auto cur = ex.extract(rotated(img, deg));
      const auto m = matcher.match(cur, ref);
      QVERIFY(m.size() > 30);
      const auto changes = vision::orientationChanges(cur, ref, m);
      const double est = *vision::circularMedianDegrees(changes);
      QVERIFY2(std::abs(vision::wrapDegrees(est + deg)) < 1.0, qPrintable(QString::number(est)));
      // Negative control: the unwrapped plain mean is far off near +-180 deg.
      if (std::abs(deg) > 150) {
        double plain = 0;
        for (const auto& mm : m)
          plain +=
              (cur.features[std::size_t(mm.query)].phi - ref.features[std::size_t(mm.train)].phi) /
              m.size();
        QVERIFY(std::abs(vision::wrapDegrees(plain + deg)) > 10.0);
      }
    }
  }

  void matcherRatioAndCrossCheck() {
    const cv::Mat img = poster();
    for (auto kind : {vision::ExtractorKind::Sift, vision::ExtractorKind::Orb}) {
      const vision::FeatureExtractor ex({kind, 500});
      const auto a = ex.extract(img), b = ex.extract(rotated(img, 20));
      const auto loose = vision::Matcher({1.0, false}).match(a, b);
      const auto ratio = vision::Matcher({0.8, false}).match(a, b);
      const auto both = vision::Matcher({0.8, true}).match(a, b);
      QCOMPARE(loose.size(), a.size());
      QVERIFY(ratio.size() < loose.size());
      QVERIFY(both.size() <= ratio.size() && both.size() > 20);
      for (const auto& m : ratio) QVERIFY(m.distance < 0.8f * m.secondDistance);
    }
    const auto s = vision::FeatureExtractor({vision::ExtractorKind::Sift, 50}).extract(img);
    const auto o = vision::FeatureExtractor({vision::ExtractorKind::Orb, 50}).extract(img);
    QVERIFY_THROWS_EXCEPTION(vision::VisionError, vision::Matcher().match(s, o));
  }

  void selectionStagesOnSyntheticViews() {
    // Non-planar points seen from a reference pose and four auxiliary poses +-10 deg around it.
    std::mt19937 rng(7);
    geometry::CameraIntrinsics k;
    const vision::PinholeCamera cam(k);
    std::uniform_real_distribution<double> xy(-0.6, 0.6), z(1.6, 2.4);
    const int n = 200;
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < n; ++i) pts.emplace_back(xy(rng), 0.7 * xy(rng), z(rng));
    auto ref = randomSet(n, rng);
    for (int i = 0; i < 10; ++i)
      ref.descriptors.row(2 * i).copyTo(ref.descriptors.row(2 * i + 1));  // twins
    for (int i = 0; i < n; ++i) {
      const auto p = cam.project(pts[std::size_t(i)]);
      ref.features[std::size_t(i)].u = float(p->x);
      ref.features[std::size_t(i)].v = float(p->y);
    }
    std::vector<vision::FeatureSet> aux;
    std::normal_distribution<double> px(0, 0.3), ang(0, 2.0);
    for (double yawDeg : {-10.0, -5.0, 5.0, 10.0}) {
      Eigen::Isometry3d auxMref = Eigen::Isometry3d::Identity();
      const Eigen::Vector3d centre(0, 0, 2.0);
      auxMref.linear() =
          Eigen::AngleAxisd(yawDeg * std::numbers::pi / 180, Eigen::Vector3d::UnitY())
              .toRotationMatrix();
      auxMref.translation() = centre - auxMref.linear() * centre;  // orbit about the scene centre
      auto a = ref;
      cv::Mat noise(a.descriptors.size(), CV_32F);
      cv::RNG(rng()).fill(noise, cv::RNG::NORMAL, 0, 3);
      a.descriptors += noise;
      for (int i = 0; i < n; ++i) {
        auto& f = a.features[std::size_t(i)];
        const auto p = cam.project(auxMref * pts[std::size_t(i)]);
        f.u = float(p->x + px(rng));
        f.v = float(p->y + px(rng));
        f.phi = float(std::fmod(f.phi + 3.0 + ang(rng) + 360.0, 360.0));
        if (i >= 150 && i < 165)
          f.v += 25.f;  // epipolar outliers (across the near-horizontal epipolar lines)
        if (i >= 165 && i < 180) f.phi = float(std::fmod(f.phi + 90.0, 360.0));  // angular outliers
      }
      aux.push_back(a);
    }
    const vision::ReferenceFeatureSelection sel;
    const auto r = sel.selectOffline(ref, aux);
    QCOMPARE(r.counts.candidates, n);
    QCOMPARE(r.counts.afterSimilarity, n - 20);  // both features of every twin pair
    QVERIFY2(r.counts.afterMultiView <= n - 20 - 30 && r.counts.afterMultiView >= n - 20 - 30 - 10,
             qPrintable(QString::number(r.counts.afterMultiView)));
    for (int i : r.indices) QVERIFY(i < 150 || i >= 180);
    QVERIFY_THROWS_EXCEPTION(vision::VisionError, sel.selectOffline(ref, {aux[0], aux[1]}));
    // Stage 3: a current view whose features turned by 40 deg, a third of them by 130 deg.
    auto cur = r.features;
    for (std::size_t i = 0; i < cur.size(); ++i)
      cur.features[i].phi =
          float(std::fmod(cur.features[i].phi + (i % 3 == 0 ? 130.0 : 40.0), 360.0));
    const auto online = sel.selectOnline(cur, r.features);
    QVERIFY(std::abs(*online.medianChangeDeg - 40.0) < 1e-3);
    QCOMPARE(online.survivors, online.matched - int((cur.size() + 2) / 3));
  }

  void onlineRatioTestSeesRejectedTwins() {
    // A current feature that resembles a selected feature and its rejected twin equally: the
    // full-reference stage 3 leaves it unmatched, matching only the selected set does not.
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.f, 1.f);
    vision::FeatureSet ref;
    ref.descriptors = cv::Mat(3, 128, CV_32F);
    for (int i = 0; i < 3; ++i) {
      ref.features.push_back({float(100 + 50 * i), 100.f, 30.f, 2.f});
      for (int j = 0; j < 128; ++j) ref.descriptors.at<float>(i, j) = 10.f * noise(rng);
    }
    for (int j = 0; j < 128; ++j)  // feature 1 is a twin of feature 0
      ref.descriptors.at<float>(1, j) = ref.descriptors.at<float>(0, j) + 0.2f * noise(rng);
    vision::SelectedReference selected;
    selected.reference = ref;
    selected.indices = {0, 2};
    selected.features = ref.subset(selected.indices);
    vision::FeatureSet cur = ref.subset({0});
    cur.descriptors = 0.5 * (ref.descriptors.row(0) + ref.descriptors.row(1));  // between both
    const vision::ReferenceFeatureSelection sel;
    QCOMPARE(sel.selectOnline(cur, selected.features).survivors, 1);  // twin unseen: matched
    QCOMPARE(sel.selectOnline(cur, selected).survivors, 0);           // twin seen: ambiguous
  }

  void pinholeRoundTrip() {
    geometry::CameraIntrinsics k;
    k.distortion = {-0.25, 0.08, 0.001, -0.0005, -0.01};
    const vision::PinholeCamera cam(k);
    for (double x : {-0.5, 0.0, 0.3}) {
      for (double y : {-0.35, 0.1}) {
        const Eigen::Vector3d p(x, y, 1.0);
        const auto px = cam.project(p * 2.5);
        QVERIFY(px);
        const auto n = cam.normalise(*px);
        QVERIFY(std::abs(n.x - x) < 1e-6 && std::abs(n.y - y) < 1e-6);
        QVERIFY((cam.unproject(*px) - p.normalized()).norm() < 1e-6);
      }
    }
    QVERIFY(!cam.project({0, 0, -1}));
    const auto und = cam.undistortPoints({cv::Point2f(*cam.project({0.4, 0.3, 1.0}))});
    QVERIFY(std::abs(und[0].x - (k.fx * 0.4 + k.cx)) < 1e-2 &&
            std::abs(und[0].y - (k.fy * 0.3 + k.cy)) < 1e-2);
  }

  void omniProjectionConventions() {
    const geometry::ParabolicOmniModel m;
    const double c = m.centre();
    const auto ahead = geometry::projectOmniUnchecked(m, {0, 0, 1});
    QVERIFY(std::abs(ahead.x() - c) < 1e-9 &&
            std::abs(ahead.y() - (c - m.h)) < 1e-9);  // top, r = h
    const auto left = geometry::projectOmniUnchecked(m, {1, 0, 0});
    QVERIFY(left.x() < c - m.h + 1e-6);                // the robot's left on the image's left
    QVERIFY(!geometry::projectOmni(m, {0, -1, 0.1}));  // nadir: blind spot
    for (double a : {-2.0, -0.3, 0.0, 1.0, 3.0}) {
      for (double e : {-0.5, 0.0, 0.3}) {
        const Eigen::Vector3d ray = geometry::omniRay({a, e});
        const auto px = geometry::projectOmniUnchecked(m, ray);
        QVERIFY((geometry::backProjectOmni(m, px) - ray).norm() < 1e-9);
      }
    }
  }

  void omniPerspectiveViews() {
    const geometry::ParabolicOmniModel m;
    const vision::OmniPerspectiveViews views(m);
    QCOMPARE(views.frontal().spec().size, cv::Size(200, 90));
    QVERIFY(
        std::abs(2 * std::atan(100.0 / views.frontal().intrinsics().fx) * 180 / std::numbers::pi -
                 75.0) < 1e-9);
    QVERIFY((views.frontal().oRv().col(2) - Eigen::Vector3d(0, 0, 1)).norm() < 1e-12);
    QVERIFY(views.left().oRv().col(2).x() > 0.9);  // +75 deg: the robot's left
    QVERIFY(views.right().oRv().col(2).x() < -0.9);
    // An omni image painted by azimuth: left half of the ring bright, right half dark.
    cv::Mat omni(m.size, m.size, CV_8UC1);
    for (int v = 0; v < m.size; ++v)
      for (int u = 0; u < m.size; ++u) omni.at<uchar>(v, u) = u < m.centre() ? 200 : 20;
    const auto img = views.reconstruct(omni);
    QCOMPARE(img.frontal.size(), cv::Size(200, 90));
    QCOMPARE(int(img.left.at<uchar>(45, 100)), 200);
    QCOMPARE(int(img.right.at<uchar>(45, 100)), 20);
    QCOMPARE(int(img.frontal.at<uchar>(45, 20)), 200);  // left part of the frontal view
    QCOMPARE(int(img.frontal.at<uchar>(45, 180)), 20);
    QVERIFY_THROWS_EXCEPTION(vision::ImageError,
                             views.frontal().reconstruct(cv::Mat(480, 640, CV_8UC1)));
  }

  void rotationPurgeLeavesTranslation() {
    // eq. A.3-A.4: after the purge the flow is a pure translation, so every vector lies on a
    // line through the epipole; with the rotation left in (negative control) it does not.
    std::mt19937 rng(3);
    geometry::CameraIntrinsics k;
    const auto pts = testing::wallPoints(k, 3.0, 300, rng);
    const double yaw = 0.04;  // rad between the frames, turning left
    const Eigen::Isometry3d newMold = testing::forwardAndYaw(0.05, yaw);
    auto flow = testing::projectedFlow(pts, k, newMold, 0.1, 0.0, rng);
    QVERIFY(flow.vectors.size() > 200);
    const Eigen::Vector3d t = newMold.translation();
    const cv::Point2d e(k.fx * t.x() / t.z() + k.cx, k.fy * t.y() / t.z() + k.cy);
    auto offLine = [&](const vision::FlowField& f) {
      double worst = 0;
      for (const auto& v : f.vectors) {
        const cv::Point2d a = cv::Point2d(v.from) - e, b = cv::Point2d(v.to) - e;
        const double len = cv::norm(cv::Point2d(v.to - v.from));
        if (len < 1.0) continue;
        worst = std::max(worst, std::abs(a.x * b.y - a.y * b.x) / len);
      }
      return worst;
    };
    const double before = offLine(flow);
    vision::purgeRotation(flow, k, vision::levelCameraYawRotation(yaw));
    QVERIFY(flow.rotationPurged);
    const double after = offLine(flow);
    QVERIFY2(after < 0.05, qPrintable(QString::number(after)));
    QVERIFY2(before > 100 * after, qPrintable(QString::number(before)));
    QVERIFY(vision::levelCameraYawRotation(yaw).isApprox(newMold.linear()));
  }
};

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  int status = 0;
  FeatureTests features;
  status |= QTest::qExec(&features, argc, argv);
  std::unique_ptr<QObject> calibration(makeCalibrationTests());
  status |= QTest::qExec(calibration.get(), argc, argv);
  std::unique_ptr<QObject> ttc(makeTimeToContactTests());
  status |= QTest::qExec(ttc.get(), argc, argv);
  return status;
}

#include "test_features.moc"
