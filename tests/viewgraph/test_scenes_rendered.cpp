// The rendered semi-cylinder and product box of global servoing (bench/viewgraph_rendered.h).
// The panorama of the texture photos between a sky band and a ground band, seen from the axis:
// every view is textured, row neighbours 10 deg apart share many verified matches, and views
// 140 deg apart share none (the negative control: the panorama repeats no photo). The box: a
// photo a face, so the start beside it and the top view share nothing while ring neighbours do.
#include <QtTest>
#include <filesystem>

#include "viewgraph_rendered.h"
#include "visnav_build_paths.h"

using namespace visnav;

class TestScenesRendered : public QObject {
  Q_OBJECT

 private slots:
  void panoramaViewsMatchTheirNeighboursOnly() {
    const auto s = bench::renderedCylinderScenario(
        std::filesystem::path(visnav::build_paths::sourceDir()) / "resources" / "textures");
    QCOMPARE(int(s.views.size()), 90);
    QVERIFY(s.scene.features.empty());
    std::size_t fewest = 100000;
    for (const auto& v : s.views) fewest = std::min(fewest, v.image.features.size());
    QVERIFY2(fewest >= 300, qPrintable(QString::number(fewest)));
    const auto shared = [&s](const char* a, const char* b) {
      const int i = bench::viewNamed(s, a), j = bench::viewNamed(s, b);
      if (i < 0 || j < 0) return std::size_t(0);
      return s.matcher(s.views[std::size_t(i)].image, s.views[std::size_t(j)].image).size();
    };
    const std::size_t left = shared("-70deg/25cm", "-60deg/25cm"),
                      middle = shared("0deg/0cm", "10deg/0cm"),
                      far = shared("-70deg/25cm", "70deg/25cm");
    const std::size_t start =
        s.matcher(bench::viewCamera(s, 1).view(s.start),
                  s.views[std::size_t(bench::viewNamed(s, "-70deg/25cm"))].image)
            .size();
    qInfo(
        "fewest features %zu; -70/25 vs -60/25: %zu, 0/0 vs 10/0: %zu, -70/25 vs 70/25: %zu, "
        "start vs -70/25: %zu",
        fewest, left, middle, far, start);
    QVERIFY(left >= 100 && middle >= 100 && start >= 100);
    QCOMPARE(far, std::size_t(0));
  }

  void productBoxFacesAreDistinct() {
    const auto s = bench::renderedCuboidScenario(
        std::filesystem::path(visnav::build_paths::sourceDir()) / "resources" / "textures");
    QCOMPARE(int(s.views.size()), 49);
    const auto start = bench::viewCamera(s, 1).view(s.start);
    const auto& top = s.views[std::size_t(s.goal)].image;
    const std::size_t side = s.matcher(start, s.views[0].image).size(),
                      startTop = s.matcher(start, top).size();
    std::size_t ring = 0;  // the most matches between the top view and the 68 deg ring
    for (const auto& v : s.views)
      if (v.name.size() > 3 && v.name.substr(v.name.size() - 3) == "/68")
        ring = std::max(ring, s.matcher(v.image, top).size());
    qInfo("start %zu features; start vs %s: %zu, start vs top: %zu; top vs the 68 deg ring: %zu",
          start.features.size(), s.views[0].name.c_str(), side, startTop, ring);
    QVERIFY(start.features.size() >= 200 && top.features.size() >= 200);
    QVERIFY(side >= 50 && ring >= 50);
    QCOMPARE(startTop, std::size_t(0));
  }
};

QTEST_APPLESS_MAIN(TestScenesRendered)
#include "test_scenes_rendered.moc"
