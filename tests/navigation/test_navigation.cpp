// core/navigation without rendering: the recognition rule of sec. 3.1, the topological
// neighbourhood, continuing vs global localization and LOST on synthetic SIFT-like places,
// loading places from the store, route planning, and the engine task's product.

#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <chrono>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "localization_task.h"
#include "synthetic_places.h"
#include "visnav/navigation/localizer.h"
#include "visnav/navigation/navigation_error.h"
#include "visnav/navigation/place_features.h"
#include "visnav/navigation/place_loader.h"
#include "visnav/navigation/route_planner.h"
#include "visnav/store/capture_writer.h"
#include "visnav/store/database.h"
#include "visnav/store/feature_codec.h"
#include "visnav/store/map_repository.h"

using namespace visnav;
using namespace visnav::navigation;

class TestNavigation : public QObject {
  Q_OBJECT
 private slots:
  void recognitionRule();
  void neighbourhoodByHops();
  void globalThenContinuing();
  void continuingIgnoresFarNodes();
  void edgeProgressAndLost();
  void relocalizeActions();
  void indexIsNotBruteForce();
  void placesFromStore();
  void planCheapestRoute();
  void unreachableGoalNamesBothNodes();
  void taskPublishesStatus();
  void taskLocalizesOffTheEngineThread();
};

void TestNavigation::recognitionRule() {
  QCOMPARE(recognise({{1, 0.25}, {2, 0.22}}).value_or(0), 1);  // >= 20 %: the most similar
  QCOMPARE(recognise({{1, 0.20}, {2, 0.19}}).value_or(0), 1);
  QCOMPARE(recognise({{1, 0.15}, {2, 0.07}}).value_or(0), 1);  // 10-20 %, twice the second
  QVERIFY(!recognise({{1, 0.15}, {2, 0.08}}).has_value());     // 10-20 %, not twice
  QCOMPARE(recognise({{1, 0.12}}).value_or(0), 1);             // alone in the band
  QVERIFY(!recognise({{1, 0.099}, {2, 0.0}}).has_value());     // below 10 %
  QVERIFY(!recognise({}).has_value());
  QCOMPARE(recognise({{7, 0.3}, {3, 0.3}}).value_or(0), 3);  // tie: lower id
}

void TestNavigation::neighbourhoodByHops() {
  auto g = synthetic::chain(30);
  g.edges.push_back({500, 1, 20, 5, store::EdgeType::Door, {}, {}, 1.0, {}});  // a shortcut
  const TopologicalGraph graph(g);
  const auto n = graph.neighbourhood(10, 10);
  QCOMPARE(n.size(), std::size_t(10));
  // hop 1: 9, 11; hop 2: 8, 12; ... hop 5: 5, 15 — all within five hops, none farther
  for (const auto id : n) QVERIFY2(std::abs(id - 10) <= 5, qPrintable(QString::number(id)));
  const auto m = graph.neighbourhood(5, 10);  // 5's neighbours include 20 over the shortcut
  QVERIFY(std::find(m.begin(), m.end(), 20) != m.end());
  QVERIFY(graph.neighbourhood(999, 10).empty());
}

void TestNavigation::globalThenContinuing() {
  cv::RNG rng(1);
  const auto places = synthetic::places(40, 300, rng);
  Localizer loc(TopologicalGraph(synthetic::chain(40)), places);
  const auto s = loc.localize(synthetic::seenAgain(places[16].views[0].features, 0.5, 300, rng));
  QVERIFY(s.mode == LocalizationMode::Global);
  QVERIFY(s.state == LocalizationState::AtNode);
  QCOMPARE(s.node, std::int64_t(17));
  QVERIFY(s.similarity > 0.4 && s.similarity <= 0.55);
  QVERIFY(s.candidates.size() <= 10);  // the index shortlist, not all 40
  QCOMPARE(s.describe(), std::string("at node 17"));
  const auto t = loc.localize(synthetic::seenAgain(places[17].views[0].features, 0.3, 300, rng));
  QVERIFY(t.mode == LocalizationMode::Continuing);
  QCOMPARE(t.node, std::int64_t(18));
  QCOMPARE(t.candidates.size(), std::size_t(11));  // the last node and ten neighbours
  // 10-20 % with a clear winner is recognised; without one it is not
  const auto u = loc.localize(synthetic::seenAgain(places[18].views[0].features, 0.15, 300, rng));
  QVERIFY(u.state == LocalizationState::AtNode);
  QCOMPARE(u.node, std::int64_t(19));
}

void TestNavigation::continuingIgnoresFarNodes() {
  cv::RNG rng(2);
  const auto places = synthetic::places(40, 300, rng);
  Localizer loc(TopologicalGraph(synthetic::chain(40)), places);
  loc.relocalizeAt(5);
  // node 30 is far from 5 (25 hops): continuing localization does not look at it
  const auto s = loc.localize(synthetic::seenAgain(places[29].views[0].features, 0.6, 300, rng));
  QVERIFY(s.mode == LocalizationMode::Continuing);
  QVERIFY(s.state != LocalizationState::AtNode);
  QCOMPARE(s.activation(30), 0.0);
  // negative control: the same view localized globally finds it
  loc.relocalizeHere();
  const auto g = loc.localize(synthetic::seenAgain(places[29].views[0].features, 0.6, 300, rng));
  QCOMPARE(g.node, std::int64_t(30));
}

void TestNavigation::edgeProgressAndLost() {
  cv::RNG rng(3);
  const auto places = synthetic::places(10, 300, rng);
  LocalizerSettings settings;
  settings.lostAfter = 3;
  Localizer loc(TopologicalGraph(synthetic::chain(10)), places, settings);
  loc.relocalizeAt(4);
  // between 4 and 5: 6 % of node 4 and 4 % of node 5, neither recognised
  auto mix = synthetic::seenAgain(places[3].views[0].features, 0.06, 300, rng);
  const auto five = synthetic::seenAgain(places[4].views[0].features, 1.0, 12, rng);
  mix.features.resize(288);
  mix.descriptors = mix.descriptors.rowRange(0, 288).clone();
  mix.features.insert(mix.features.end(), five.features.begin(), five.features.end());
  cv::vconcat(mix.descriptors, five.descriptors, mix.descriptors);
  const auto s = loc.localize(mix);
  QVERIFY(s.state == LocalizationState::OnEdge);
  QCOMPARE(s.edgeFrom, std::int64_t(4));
  QCOMPARE(s.edgeTo, std::int64_t(5));
  QVERIFY(s.progress.has_value());
  QVERIFY2(*s.progress > 0.25 && *s.progress < 0.55, qPrintable(QString::number(*s.progress)));
  QVERIFY(s.describe().rfind("on edge 4->5 (", 0) == 0);
  // nothing familiar for lostAfter steps: LOST, then global again
  LocalizationStatus last;
  for (int i = 0; i < 3; ++i) last = loc.localize(synthetic::randomFeatures(300, rng));
  QVERIFY(last.state == LocalizationState::Lost);
  QCOMPARE(last.describe(), std::string("LOST"));
  QVERIFY(!loc.lastNode().has_value());
  const auto again = loc.localize(synthetic::randomFeatures(300, rng));
  QVERIFY(again.mode == LocalizationMode::Global);
}

void TestNavigation::relocalizeActions() {
  cv::RNG rng(4);
  const auto places = synthetic::places(5, 100, rng);
  Localizer loc(TopologicalGraph(synthetic::chain(5)), places);
  QVERIFY_EXCEPTION_THROWN(loc.relocalizeAt(42), NavigationError);
  loc.relocalizeAt(3);
  QCOMPARE(loc.lastNode().value_or(0), std::int64_t(3));
  loc.relocalizeHere();
  QVERIFY(!loc.lastNode().has_value());
  // a place that names a node the map lacks is refused, naming it
  auto bad = places;
  bad.push_back({77, {}});
  try {
    Localizer l(TopologicalGraph(synthetic::chain(5)), bad);
    QFAIL("a place of an unknown node was accepted");
  } catch (const NavigationError& e) {
    QVERIFY(std::string(e.what()).find("node 77") != std::string::npos);
  }
}

void TestNavigation::indexIsNotBruteForce() {
  // 1000 places: the index's cost grows with the candidates it ranks, brute force with the map.
  // Each query is timed as the best of three runs, so a loaded machine (CTest runs two tests at
  // once, CI may run more) slows both sides alike instead of failing the ratio.
  cv::RNG rng(5);
  const auto places = synthetic::places(1000, 100, rng);
  Localizer loc(TopologicalGraph(synthetic::chain(1000)), places);
  const auto bestOfThree = [](const auto& run) {
    double best = 1e300;
    for (int r = 0; r < 3; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      run();
      best = std::min(
          best,
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
  };
  int agree = 0;
  double globalMs = 0, exhaustiveMs = 0;
  for (int q = 0; q < 6; ++q) {
    const auto cur =
        synthetic::seenAgain(places[(q * 137) % 1000].views[0].features, 0.3, 100, rng);
    std::vector<Activation> g, e;
    globalMs += bestOfThree([&] { g = loc.global(cur); });
    exhaustiveMs += bestOfThree([&] { e = loc.exhaustive(cur); });
    QCOMPARE(e.size(), std::size_t(1000));
    QVERIFY(g.size() <= 10);
    agree += !g.empty() && g.front().nodeId == e.front().nodeId;
  }
  QCOMPARE(agree, 6);
  qInfo("global %.1f ms vs exhaustive %.1f ms (best of three, six queries)", globalMs,
        exhaustiveMs);
  QVERIFY2(globalMs * 4 < exhaustiveMs,
           qPrintable(QString("global %1 ms vs exhaustive %2 ms").arg(globalMs).arg(exhaustiveMs)));
}

void TestNavigation::placesFromStore() {
  QTemporaryDir dir;
  auto db = store::Database::open(dir.filePath("map.db").toStdString());
  const auto map = store::MapRepository(db).createMap("m");
  cv::RNG rng(6);
  std::vector<vision::FeatureSet> sets;
  std::int64_t previous = 0;
  for (int i = 0; i < 3; ++i) {
    sets.push_back(synthetic::randomFeatures(50, rng));
    store::WaypointCapture c;
    c.mapId = map;
    c.name = "w" + std::to_string(i);
    c.views.push_back({store::CameraKind::Omni,
                       0,
                       0,
                       {1, 1, 1, 1, 10, 10, {}},
                       std::monostate{},
                       store::toFeatureBlob(sets.back())});
    if (previous) c.edgeFromPrevious = store::EdgeFromPrevious{previous};
    const auto r = store::commitWaypoint(db, std::move(c), previous);
    QVERIFY2(r.ok(), r.error.c_str());
    previous = r.nodeId;
  }
  // corrupt the descriptors of the second view: its node is marked damaged, the rest loads
  db.exec("UPDATE features SET descriptors = zeroblob(10) WHERE view_id = 2");
  const auto loaded = loadPlaces(db, map);
  QCOMPARE(loaded.places.size(), std::size_t(2));
  QCOMPARE(loaded.problems.size(), std::size_t(1));
  QVERIFY(store::MapRepository(db).findNode(2)->damaged);
  QVERIFY(cv::norm(loaded.places[1].views[0].features.descriptors, sets[2].descriptors) == 0.0);
  Localizer loc(TopologicalGraph(store::MapRepository(db).graph(map)), loaded.places);
  QCOMPARE(loc.localize(sets[2]).node, std::int64_t(3));
}

void TestNavigation::planCheapestRoute() {
  auto g = synthetic::chain(5);  // 1 -> 2 -> 3 -> 4 -> 5, cost 1 each
  g.edges.push_back({200, 1, 1, 5, store::EdgeType::OpenSpace, {}, {}, 5.0, {}});  // dearer
  g.edges.push_back({201,
                     1,
                     2,
                     4,
                     store::EdgeType::Door,
                     {"door_passing"},
                     {store::FailurePolicy::Kind::Retry, 3, 0.0},
                     1.5,
                     {}});
  const TopologicalGraph graph(g);
  const auto r = planRoute(graph, 1, 5);
  QVERIFY2(r.ok(), r.error.c_str());
  QCOMPARE(r.route->nodes(), (std::vector<std::int64_t>{1, 2, 4, 5}));
  QCOMPARE(r.route->cost, 3.5);
  const auto& door = r.route->legs[1];
  QCOMPARE(door.edgeId, std::int64_t(201));
  QVERIFY(door.type == store::EdgeType::Door);
  QCOMPARE(door.behaviours, std::vector<std::string>{"door_passing"});
  QVERIFY(door.failurePolicy.kind == store::FailurePolicy::Kind::Retry);
  QCOMPARE(door.failurePolicy.retries, 3);
  QCOMPARE(r.route->legs[0].behaviours, defaultBehaviours(store::EdgeType::Corridor));
  // negative control: make the shortcut dear, the chain wins
  g.edges.back().cost = 4.0;
  QCOMPARE(planRoute(TopologicalGraph(g), 1, 5).route->nodes(),
           (std::vector<std::int64_t>{1, 2, 3, 4, 5}));
  QVERIFY(planRoute(graph, 3, 3).route->legs.empty());
}

void TestNavigation::unreachableGoalNamesBothNodes() {
  const TopologicalGraph graph(synthetic::chain(5));
  const auto r = planRoute(graph, 4, 2);  // edges are directed
  QVERIFY(!r.ok());
  QVERIFY2(r.error.find("node 4 'n4'") != std::string::npos &&
               r.error.find("node 2 'n2'") != std::string::npos,
           r.error.c_str());
  const auto u = planRoute(graph, 1, 99);
  QVERIFY(!u.ok());
  QVERIFY2(u.error.find("node 99 is not in map 'chain'") != std::string::npos, u.error.c_str());
}

void TestNavigation::taskPublishesStatus() {
  cv::RNG rng(7);
  // an image with texture; its own features are the single place
  cv::Mat image(240, 320, CV_8UC3);
  rng.fill(image, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(image, image, {5, 5}, 1.5);
  vision::FeatureExtractor ex(placeFeatureSettings());  // what the task extracts with
  std::vector<Place> places{
      {1, {{store::CameraKind::Omni, 0, 0, ex.extract(image)}}},
      {2, {{store::CameraKind::Omni, 0, 0, synthetic::randomFeatures(200, rng)}}}};
  app::LocalizationTask task(Localizer(TopologicalGraph(synthetic::chain(2)), places));
  task.setLockStep(true);  // collect() waits for the job
  hardware::Odometry odo;
  hardware::PanTiltState pt;
  std::vector<engine::NamedFrame> frames{{"pantilt", {image, {}, 1}}};
  engine::TaskProducts products;
  engine::CycleContext c{{}, 1, odo, pt, frames, products};
  task(c);
  QVERIFY(!task.collect(c));
  QVERIFY(!products.contains("localization"));  // no omni frame yet
  frames.push_back({"omni", {image, {}, 5}});
  task(c);                   // starts the job on the omni frame
  QVERIFY(task.collect(c));  // lock-step: waits for it
  auto s = products.get<LocalizationStatus>("localization");
  QVERIFY(s);
  QVERIFY(s->state == LocalizationState::AtNode);
  QCOMPARE(s->node, std::int64_t(1));
  task(c);  // the same frame again: no new step
  QVERIFY(!task.collect(c));
  QCOMPARE(task.steps(), std::uint64_t(1));
  task.requestRelocalizeAt(99);
  task(c);
  task.collect(c);
  QVERIFY(task.lastError().find("node 99") != std::string::npos);
  task.requestRelocalizeHere();
  task(c);
  QVERIFY(task.collect(c));
  QVERIFY(products.get<LocalizationStatus>("localization")->mode == LocalizationMode::Global);
}

// On the wall clock the step only starts the extraction and collect() never waits: the engine's
// cycle does not carry the omni SIFT (87.7 ms p95 inside the cycle on the docking leg, measured
// before this split). The status arrives a few cycles later. Lock-step, the control, waits.
void TestNavigation::taskLocalizesOffTheEngineThread() {
  cv::RNG rng(11);
  cv::Mat image(640, 640, CV_8UC3);  // the omni camera's size
  rng.fill(image, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(image, image, {5, 5}, 1.5);
  vision::FeatureExtractor ex(placeFeatureSettings());
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Place> places{{1, {{store::CameraKind::Omni, 0, 0, ex.extract(image)}}}};
  const double extractMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto run = [&](bool lockStep, double& stepMs, double& collectMs, int& polls) {
    app::LocalizationTask task(Localizer(TopologicalGraph(synthetic::chain(1)), places));
    task.setLockStep(lockStep);
    hardware::Odometry odo;
    hardware::PanTiltState pt;
    std::vector<engine::NamedFrame> frames{{"omni", {image, {}, 1}}};
    engine::TaskProducts products;
    engine::CycleContext c{{}, 1, odo, pt, frames, products};
    auto t = std::chrono::steady_clock::now();
    task(c);
    stepMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    polls = 0;
    t = std::chrono::steady_clock::now();
    bool done = task.collect(c);
    collectMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    for (; !done && polls < 5000; ++polls) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // the engine's next cycles
      done = task.collect(c);
    }
    QVERIFY(done);
    const auto s = products.get<LocalizationStatus>("localization");
    QVERIFY(s && s->state == LocalizationState::AtNode && s->node == 1);
  };
  double stepMs = 0, collectMs = 0, lockStepMs = 0, lockCollectMs = 0;
  int polls = 0, lockPolls = 0;
  run(false, stepMs, collectMs, polls);
  run(true, lockStepMs, lockCollectMs, lockPolls);
  qInfo(
      "extraction %.1f ms; wall clock: step %.2f ms, first collect %.2f ms, %d polls; "
      "lock-step: first collect %.1f ms",
      extractMs, stepMs, collectMs, polls, lockCollectMs);
  QVERIFY2(stepMs < extractMs / 4, qPrintable(QString::number(stepMs)));
  QVERIFY2(collectMs < extractMs / 4, qPrintable(QString::number(collectMs)));
  QVERIFY(polls > 0);  // the status came later, not in the step's cycle
  QCOMPARE(lockPolls, 0);
  QVERIFY2(lockCollectMs > extractMs / 4, qPrintable(QString::number(lockCollectMs)));
}

QTEST_GUILESS_MAIN(TestNavigation)
#include "test_navigation.moc"
