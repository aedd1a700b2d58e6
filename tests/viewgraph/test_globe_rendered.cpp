// The rendered globe of global servoing (bench/viewgraph_rendered.h): sim-osg's sphere with the
// Blue Marble map, ORB features, and the epipolar verification of descriptor matches that real
// images need. Negative control: the ratio test alone lets the start above 80 N share matches
// with a view above 60 S, on the other side of the globe.
#include <QtTest>
#include <filesystem>

#include "viewgraph_rendered.h"

using namespace visnav;

namespace {

int viewNamed(const bench::ViewGraphScenario& s, const std::string& name) {
  for (std::size_t v = 0; v < s.views.size(); ++v)
    if (s.views[v].name == name) return int(v);
  return -1;
}

}  // namespace

class TestGlobeRendered : public QObject {
  Q_OBJECT

 private slots:
  void verifiedMatchesKeepNeighboursAndRefuseTheFarSide() {
    const auto s = bench::renderedGlobeScenario(std::filesystem::path(VISNAV_SOURCE_DIR) /
                                                "resources" / "textures");
    QCOMPARE(int(s.views.size()), 199);
    QVERIFY(s.scene.features.empty());  // nothing of the projected features is left
    const auto start = bench::viewCamera(s, 1).view(s.start);
    QVERIFY2(start.features.size() >= 300, qPrintable(QString::number(start.features.size())));
    const int near = viewNamed(s, "75/-180"), far = viewNamed(s, "-60/0");
    QVERIFY(near >= 0 && far >= 0);
    const auto plain = viewgraph::descriptorMatcher();
    const std::size_t nearVerified = s.matcher(start, s.views[std::size_t(near)].image).size();
    const std::size_t farPlain = plain(start, s.views[std::size_t(far)].image).size();
    const std::size_t farVerified = s.matcher(start, s.views[std::size_t(far)].image).size();
    qInfo("start vs 75/-180: %zu verified; vs -60/0: %zu by the ratio test, %zu verified",
          nearVerified, farPlain, farVerified);
    QVERIFY(nearVerified >= 100);
    QVERIFY(farPlain >= 5);  // the control: enough for a "matchable" view
    QCOMPARE(farVerified, std::size_t(0));
    // Every land view carries features; the goal (Antarctica's ice) the fewest.
    QVERIFY(s.views[std::size_t(viewNamed(s, "30/100"))].image.features.size() >= 300);
  }
};

QTEST_APPLESS_MAIN(TestGlobeRendered)
#include "test_globe_rendered.moc"
