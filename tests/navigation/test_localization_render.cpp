// The rendered acceptance cases at test size (the full set: `visnav-cli bench map`).
// Corridor replay (fig. 3.3) on omni views of resources/worlds/default.json, and global
// localization on a 500-node map built from rendered views. Camera poses are the scenarios'
// ground truth and only score the localizer, which sees images.

#include <QtTest>

#include "map_localization.h"
#include "visnav_build_paths.h"

using namespace visnav;

namespace {
std::filesystem::path worldFile() {
  return std::filesystem::path(visnav::build_paths::sourceDir()) / "resources" / "worlds" /
         "default.json";
}
std::string describe(const bench::ReplayRun& r) {
  std::string s = bench::toString(r.variant) + ": recognised " + std::to_string(r.recognised) +
                  ", false " + std::to_string(r.falseActivations) + ", early " +
                  std::to_string(r.earlyActivations) + ", sequence";
  for (const auto i : r.sequence) s += " " + std::to_string(i);
  return s;
}
}  // namespace

class TestLocalizationRender : public QObject {
  Q_OBJECT
 private slots:
  void corridorReplay();
  void corridorReplayWithoutRatioTestFails();
  void globalIndexAtScale();
};

void TestLocalizationRender::corridorReplay() {
  // The hardest drive of fig. 3.3 (changed lighting, every door closed) at 0.5 m steps; the
  // benchmark drives all three at 0.25 m.
  bench::CorridorReplayOptions o;
  o.worldFile = worldFile();
  o.step = 0.5;
  const auto r = bench::corridorReplay(o, {bench::ReplayVariant::Lighting});
  QCOMPARE(r.runs.size(), std::size_t(1));
  for (const auto n : r.taughtFeatures) QVERIFY(n >= 150);
  const auto& run = r.runs.front();
  qInfo("%s", describe(run).c_str());
  QVERIFY2(run.recognised == 10, describe(run).c_str());
  QVERIFY2(run.inOrder, describe(run).c_str());
  QVERIFY2(run.falseActivations == 0, describe(run).c_str());
}

void TestLocalizationRender::corridorReplayWithoutRatioTestFails() {
  // Negative control: without Lowe's ratio test every feature "matches" every node, so the
  // similarity says nothing and the replay must fail the acceptance.
  bench::CorridorReplayOptions o;
  o.worldFile = worldFile();
  o.step = 1.0;
  o.localizer.ratio = 1.0;
  const auto r = bench::corridorReplay(o, {bench::ReplayVariant::Unchanged});
  const auto& run = r.runs.front();
  qInfo("%s", describe(run).c_str());
  QVERIFY2(run.recognised < 10 || !run.inOrder || run.falseActivations > 0, describe(run).c_str());
}

void TestLocalizationRender::globalIndexAtScale() {
  bench::ScaleOptions o;
  o.worldFile = worldFile();
  o.nodeCounts = {500};
  // 20 rendered base views, 25 nodes drawn from each (the bench: 200). Rendering and describing
  // them is most of the check's time (about 1.6 s per view here); the fewer base views, the more
  // nodes the shortlist must tell apart that share one view's features (40 views: recall 1.000,
  // 20: 1.000 on 2026-12-16).
  o.baseViews = 20;
  o.queries = 30;
  o.recallNodes = 500;
  o.recallQueries = 15;
  const auto r = bench::globalScale(o);
  qInfo("500 nodes: global %.1f ms (p95 %.1f), exhaustive %.1f ms, recall %.3f", r.queryMs.at(500),
        r.queryP95Ms.at(500), r.exhaustiveMs.at(500), r.recall);
  QVERIFY(r.minDescriptors >= 300);
  QVERIFY2(r.recall >= 14.0 / 15.0, qPrintable(QString::number(r.recall)));
  // the index is not brute force: far cheaper than comparing with every node
  QVERIFY(r.queryMs.at(500) * 5 < r.exhaustiveMs.at(500));
}

QTEST_GUILESS_MAIN(TestLocalizationRender)
#include "test_localization_render.moc"
