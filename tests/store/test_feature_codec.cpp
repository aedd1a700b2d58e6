// FeatureSet <-> FeatureBlob: exact round trip for float (SIFT) and binary (ORB) descriptors, and
// mismatched blobs refused with the field named.
#include <QtTest>
#include <opencv2/core.hpp>

#include "visnav/store/feature_codec.h"
#include "visnav/store/store_error.h"

using namespace visnav;

namespace {
vision::FeatureSet makeSet(vision::ExtractorKind kind, int n, int cols, int type) {
  vision::FeatureSet s;
  s.kind = kind;
  cv::RNG rng(7);
  for (int i = 0; i < n; ++i) {
    vision::AugmentedFeature f;
    f.u = rng.uniform(0.f, 640.f);
    f.v = rng.uniform(0.f, 480.f);
    f.phi = rng.uniform(0.f, 360.f);
    f.sigma = rng.uniform(1.f, 20.f);
    s.features.push_back(f);
  }
  s.descriptors.create(n, cols, type);
  rng.fill(s.descriptors, cv::RNG::UNIFORM, 0, 255);
  return s;
}
}  // namespace

class TestFeatureCodec : public QObject {
  Q_OBJECT
 private slots:
  void roundTripIsExact_data() {
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("cols");
    QTest::addColumn<int>("type");
    QTest::newRow("sift") << int(vision::ExtractorKind::Sift) << 128 << CV_32F;
    QTest::newRow("orb") << int(vision::ExtractorKind::Orb) << 32 << CV_8U;
  }
  void roundTripIsExact() {
    QFETCH(int, kind);
    QFETCH(int, cols);
    QFETCH(int, type);
    const auto in = makeSet(static_cast<vision::ExtractorKind>(kind), 300, cols, type);
    const auto blob = store::toFeatureBlob(in);
    QCOMPARE(blob.count, 300);
    QVERIFY(!blob.lengthProblem());
    const auto out = store::toFeatureSet(blob);
    QVERIFY(out.kind == in.kind);
    QCOMPARE(out.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      QCOMPARE(out.features[i].u, in.features[i].u);
      QCOMPARE(out.features[i].phi, in.features[i].phi);
      QCOMPARE(out.features[i].sigma, in.features[i].sigma);
    }
    QCOMPARE(cv::norm(out.descriptors, in.descriptors, cv::NORM_INF), 0.0);
  }
  void emptySetRoundTrips() {
    vision::FeatureSet empty;
    empty.kind = vision::ExtractorKind::Orb;
    const auto out = store::toFeatureSet(store::toFeatureBlob(empty));
    QVERIFY(out.empty());
    QVERIFY(out.kind == vision::ExtractorKind::Orb);
  }
  void mismatchedBlobsAreRefusedNamingTheField() {
    auto blob = store::toFeatureBlob(makeSet(vision::ExtractorKind::Sift, 10, 128, CV_32F));
    auto shortBlob = blob;
    shortBlob.descriptors.resize(100);
    QVERIFY_THROWS_EXCEPTION(store::StoreError, store::toFeatureSet(shortBlob));
    auto wrongType = blob;
    wrongType.descriptorType = store::DescriptorType::U8;
    wrongType.descriptors.resize(10 * 128);
    try {
      store::toFeatureSet(wrongType);
      QFAIL("u8 descriptors for sift accepted");
    } catch (const store::StoreError& e) {
      QVERIFY2(QString(e.what()).contains("descriptor_type"), e.what());
    }
    auto unknown = blob;
    unknown.extractor = "surf";
    try {
      store::toFeatureSet(unknown);
      QFAIL("unknown extractor accepted");
    } catch (const store::StoreError& e) {
      QVERIFY2(QString(e.what()).contains("extractor"), e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestFeatureCodec)
#include "test_feature_codec.moc"
