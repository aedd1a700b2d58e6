// The rendered semi-cylinder of global servoing (bench/viewgraph_rendered.h): the panorama of
// the texture photos between a sky band and a ground band, seen from the axis. Every view is
// textured, row neighbours 10 deg apart share many verified matches, and views 140 deg apart
// share none (the negative control: the panorama repeats no photo).
#include <QtTest>
#include <filesystem>

#include "viewgraph_rendered.h"

using namespace visnav;

class TestCylinderRendered : public QObject {
  Q_OBJECT

 private slots:
  void panoramaViewsMatchTheirNeighboursOnly() {
    const auto s = bench::renderedCylinderScenario(std::filesystem::path(VISNAV_SOURCE_DIR) /
                                                   "resources" / "textures");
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
};

QTEST_APPLESS_MAIN(TestCylinderRendered)
#include "test_cylinder_rendered.moc"
