// Look-then-move pose estimation on rendered images (issue 8 item 6, bench/pose_rendered.h): the
// can of `bench viewgraph --parts pose_rendered` with its 576 rendered reference views and real
// ORB features matched by descriptor, on 24 rendered off-grid test views (two per test radius;
// the bench runs 672). Interpolation must beat the nearest reference view, which can be no
// better than the grid's spacing allows: SNN is the negative control.
#include <QtTest>
#include <nlohmann/json.hpp>

#include "pose_rendered.h"
#include "visnav_build_paths.h"

using namespace visnav;

class TestPoseRendered : public QObject {
  Q_OBJECT

 private slots:
  void interpolationBeatsTheNearestRenderedView() {
    bench::RenderedPoseSettings s;
    s.viewsPerRadius = 2;
    const auto out = bench::runRenderedPoseBench(
        std::filesystem::path(visnav::build_paths::sourceDir()) / "resources" / "textures", s);
    QVERIFY2(!out.contains("error"), out.dump().c_str());
    const auto& scene = out.at("scene");
    QCOMPARE(scene.at("reference_views").get<int>(), 576);
    QCOMPARE(scene.at("test_views").get<int>(), 24);
    // Real images with texture: the extractor finds its pinned count in every view.
    QVERIFY(scene.at("mean_features_reference").get<double>() >= 0.9 * s.maxFeatures);
    const auto& snn = out.at("snn");
    const auto& fsi = out.at("fsi");
    qInfo(
        "24 rendered views: SNN %.2f / %.2f deg / %.1f mm (great circle %.2f deg), FSI %.2f / "
        "%.2f deg / %.1f mm (%.2f deg, %d interpolated), SII %.2f / %.2f deg / %.1f mm",
        snn.at("azimuth_deg").get<double>(), snn.at("elevation_deg").get<double>(),
        snn.at("radius_mm").get<double>(), snn.at("great_circle_deg").get<double>(),
        fsi.at("azimuth_deg").get<double>(), fsi.at("elevation_deg").get<double>(),
        fsi.at("radius_mm").get<double>(), fsi.at("great_circle_deg").get<double>(),
        fsi.at("interpolated").get<int>(), out.at("sii").at("azimuth_deg").get<double>(),
        out.at("sii").at("elevation_deg").get<double>(),
        out.at("sii").at("radius_mm").get<double>());
    QVERIFY(fsi.at("interpolated").get<int>() >= 20);
    QVERIFY(fsi.at("great_circle_deg").get<double>() <
            0.7 * snn.at("great_circle_deg").get<double>());
    // The bench's bar (1.3 deg / 1.0 deg on 672 views) with the slack of 24 views. The azimuth
    // is left to the bench: near the pole one view's azimuth can be off by tens of degrees (7.4
    // deg mean here) while its direction is off by a few (the great circle above).
    QVERIFY(fsi.at("elevation_deg").get<double>() <= 2.0);
    QVERIFY(fsi.at("radius_mm").get<double>() <= 39.0);
  }
};

QTEST_APPLESS_MAIN(TestPoseRendered)
#include "test_pose_rendered.moc"
