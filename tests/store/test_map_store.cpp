// core/store schema 2: migration from 1, the map/view/mission repositories, damaged blobs, a
// read-only file, export/import. The capture writer's tests: test_capture_writer.cpp (same
// executable).

#include <fcntl.h>
#include <linux/fs.h>
#include <sqlite3.h>
#include <sys/ioctl.h>

#include <QTemporaryDir>
#include <QtTest>

#include <limits>
#include <memory>

#include "map_fixtures.h"
#include "visnav/store/map_exchange.h"
#include "visnav/store/view_graph_repository.h"
#include "visnav_build_paths.h"

using namespace visnav::store;
using fixtures::Counts;
using fixtures::median;
using fixtures::rows;
using fixtures::storeErrorOf;
namespace fs = std::filesystem;
using fixtures::buildMap;

std::unique_ptr<QObject> makeCaptureWriterTests();

namespace {

/// Set or clear the immutable attribute (chattr +i): read-only even for root.
bool setImmutable(const QString& path, bool on) {
  const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY);
  if (fd < 0) return false;
  int flags = 0;
  bool ok = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
  flags = on ? (flags | FS_IMMUTABLE_FL) : (flags & ~FS_IMMUTABLE_FL);
  ok = ok && ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

class TestMapStore : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir tmp_;
  QString file(const QString& name) const { return tmp_.filePath(name); }
  static fs::path p(const QString& f) { return fs::path(f.toStdString()); }

 private slots:
  void initTestCase() { QVERIFY(tmp_.isValid()); }

  void migrationFromSchema1KeepsDataWithBackup() {
    const QString path = file("v1.db");
    auto v1 = schemaMigrations();
    v1.resize(1);
    Database::open(p(path), OpenMode::CreateIfMissing, v1)
        .appendEvent(42, EventLevel::Warning, "engine", "taught before maps existed");
    auto db = Database::open(p(path), OpenMode::MustExist);
    QCOMPARE(db.schemaVersion(), currentSchemaVersion());
    QVERIFY(QFile::exists(path + ".v1.bak"));
    QCOMPARE(Database::open(p(path + ".v1.bak"), OpenMode::MustExist, v1).schemaVersion(), 1);
    const auto events = db.events(10);
    QCOMPARE(events.size(), std::size_t(1));
    QCOMPARE(events[0].message, std::string("taught before maps existed"));
    // The migrated schema equals a new database's.
    auto fresh = Database::open(p(file("fresh.db")));
    const auto schema = [](const Database& d) {
      auto st = d.prepare(
          "SELECT group_concat(name || sql, ';') FROM "
          "(SELECT name, sql FROM sqlite_master ORDER BY name)");
      st.step();
      return st.columnText(0);
    };
    QCOMPARE(schema(db), schema(fresh));
    QVERIFY(MapRepository(db).createMap("after migration") > 0);
  }

  void mapNodeEdgeCrud() {
    auto db = Database::open(p(file("crud.db")));
    MapRepository maps(db);
    const auto map = maps.createMap("ground floor", "lab wing");
    const auto other = maps.createMap("first floor");
    QVERIFY(storeErrorOf([&] { maps.createMap("ground floor"); }).contains("already exists"));
    QCOMPARE(rows(db, "maps"), 2);
    maps.renameMap(other, "level 1");
    QCOMPARE(maps.listMaps().front().name, std::string("ground floor"));
    QCOMPARE(maps.findMapByName("level 1")->id, other);
    QCOMPARE(maps.freeMapName("level 1"), std::string("level 1 (2)"));

    std::vector<std::int64_t> n;
    for (int i = 0; i < 4; ++i)
      n.push_back(
          maps.addNode({0, map, NodeType::Corridor, "c" + std::to_string(i), {1.0 * i, 0, 0}}));
    const auto stranger = maps.addNode({0, other, NodeType::Room, "elsewhere", {}});
    QCOMPARE(rows(db, "nodes"), 5);
    QVERIFY(storeErrorOf([&] {
              maps.addNode({0, 999, NodeType::Room, "x", {}});
            }).contains("map 999"));
    maps.setNodeType(n[1], NodeType::Door);
    maps.renameNode(n[1], "lab door");
    maps.moveNode(n[1], {1.5, -0.5, 0.25});
    const auto moved = maps.findNode(n[1]).value();
    QCOMPARE(moved.type, NodeType::Door);
    QCOMPARE(moved.name, std::string("lab door"));
    QCOMPARE(moved.pose, (OdometryPose{1.5, -0.5, 0.25}));
    QVERIFY(storeErrorOf([&] { maps.renameNode(12345, "ghost"); }).contains("no node 12345"));

    const auto e01 =
        maps.addEdge({0, map, n[0], n[1], EdgeType::Corridor, {"follow_corridor"}, {}, 1, {}});
    maps.addEdge({0, map, n[1], n[0], EdgeType::Corridor, {}, {}, 1, {}});  // the other direction
    maps.addEdge(
        {0, map, n[1], n[2], EdgeType::Door, {}, {FailurePolicy::Kind::Retry, 3, 0}, 1, {}});
    QCOMPARE(rows(db, "edges"), 3);
    QVERIFY(storeErrorOf([&] {
              maps.addEdge({0, map, n[0], n[1], EdgeType::Door, {}, {}, 1, {}});
            }).contains("exists already"));
    QVERIFY(storeErrorOf([&] {
              maps.addEdge({0, map, n[0], stranger, EdgeType::Door, {}, {}, 1, {}});
            }).contains("belong to map"));
    QVERIFY(storeErrorOf([&] {
              maps.addEdge({0, map, n[2], n[2], EdgeType::Door, {}, {}, 1, {}});
            }).contains("two different nodes"));
    QVERIFY(storeErrorOf([&] { maps.setEdgeCost(e01, -1); }).contains("cost"));
    QCOMPARE(rows(db, "edges"), 3);
    maps.setEdgeType(e01, EdgeType::OpenSpace);
    maps.setEdgeCost(e01, 4.5);
    maps.setEdgeBehaviours(e01, {"wander", "avoid"});
    maps.setFailurePolicy(e01, {FailurePolicy::Kind::Wait, 0, 2.5});
    const auto edge = maps.findEdge(e01).value();
    QCOMPARE(edge.type, EdgeType::OpenSpace);
    QCOMPARE(edge.cost, 4.5);
    QCOMPARE(edge.behaviours, (std::vector<std::string>{"wander", "avoid"}));
    QCOMPARE(edge.failurePolicy, (FailurePolicy{FailurePolicy::Kind::Wait, 0, 2.5}));

    const auto g = maps.graph(map);
    QCOMPARE(g.nodes.size(), std::size_t(4));
    QCOMPARE(g.edges.size(), std::size_t(3));
    QCOMPARE(g.edges[2].failurePolicy.retries, 3);
    maps.removeEdge(e01);
    QCOMPARE(rows(db, "edges"), 2);

    // Several edits as one transaction: a failing one undoes only itself (savepoint).
    {
      auto tx = db.beginTransaction();
      maps.renameNode(n[3], "end");
      QVERIFY(!storeErrorOf([&] { maps.renameNode(777, "x"); }).isEmpty());
      tx.commit();
    }
    QCOMPARE(maps.findNode(n[3])->name, std::string("end"));

    maps.deleteMap(other);
    QCOMPARE(rows(db, "maps"), 1);
    QCOMPARE(rows(db, "nodes"), 4);  // its node went with it
  }

  void deleteNodeCascadesEdgesViewsAndFeatures() {
    auto db = Database::open(p(file("cascade.db")));
    const auto map = buildMap(db, "cascade");
    MapRepository maps(db);
    const auto nodes = maps.nodes(map);
    QCOMPARE(rows(db, "views"), 7);  // 3 nodes x 2 + 1 object view
    QCOMPARE(rows(db, "features"), 7);
    QCOMPARE(rows(db, "edges"), 3);
    maps.deleteNode(nodes[2].id);  // edges 2->3 and 3->1 touch it; the mission's goal
    QCOMPARE(rows(db, "nodes"), 2);
    QCOMPARE(rows(db, "edges"), 1);
    QCOMPARE(rows(db, "views"), 5);
    QCOMPARE(rows(db, "features"), 5);
    QCOMPARE(MissionRepository(db).missions(map).front().goalNode, 0);
    QCOMPARE(rows(db, "mission_runs"), 1);
    maps.deleteMap(map);
    for (const char* t : {"nodes", "edges", "views", "features", "object_sets", "missions"})
      QCOMPARE(rows(db, t), 0);
  }

  void viewsFeaturesAndObjectSets() {
    auto db = Database::open(p(file("views.db")));
    MapRepository maps(db);
    ViewRepository views(db);
    const auto map = maps.createMap("views");
    const auto node = maps.addNode({0, map, NodeType::Room, "kitchen", {}});
    ViewRecord v;
    v.nodeId = node;
    v.camera = CameraKind::Mono;
    v.pan = 0.4;
    v.intrinsics = fixtures::intrinsics(640, 480);
    auto png = fixtures::fakePng(2000, 5);
    v.imageFormat = ImageFormat::Png;
    v.image = png.bytes;
    v.features = fixtures::features(300, 128, 3);
    const auto id = views.addView(v);
    const auto back = views.viewsOfNode(node, WithImages::Yes);
    QCOMPARE(back.size(), std::size_t(1));
    QCOMPARE(back[0].intrinsics, v.intrinsics);
    QCOMPARE(back[0].pan, 0.4);
    QVERIFY(back[0].image == png.bytes);
    QVERIFY(back[0].features == v.features);
    QVERIFY(views.viewsOfNode(node).front().image.empty());  // images only when asked
    QCOMPARE(unpackKeypoints(back[0].features->keypoints).size(), std::size_t(300));
    QVERIFY(views.image(id) == png.bytes);

    ViewRecord bad = v;
    bad.image[1] = std::byte{'X'};
    QVERIFY(storeErrorOf([&] { views.addView(bad); }).contains("PNG"));
    bad = v;
    bad.features->descriptors.pop_back();
    QVERIFY(storeErrorOf([&] { views.addView(bad); }).contains("descriptors"));
    bad = v;
    bad.objectSetId = 1;
    QVERIFY(storeErrorOf([&] { views.addView(bad); }).contains("exactly one"));
    QCOMPARE(rows(db, "views"), 1);

    const auto set = views.createObjectSet(map, "mug");
    const auto shared = views.createObjectSet(0, "charger");
    ViewRecord ov;
    ov.objectSetId = set;
    ov.intrinsics = fixtures::intrinsics(320, 240);
    views.addView(ov);
    QCOMPARE(views.viewsOfObjectSet(set).size(), std::size_t(1));
    QVERIFY(!views.viewsOfObjectSet(set)[0].features);
    QCOMPARE(views.objectSets(map).size(), std::size_t(1));
    QCOMPARE(views.objectSets(0).front().id, shared);
    views.deleteObjectSet(set);
    QCOMPARE(rows(db, "views"), 1);
  }

  void viewGraphOfAnObjectSetIsStoredWithTheMap() {
    auto db = Database::open(p(file("viewgraph.db")));
    const auto map = MapRepository(db).createMap("bench");
    ViewRepository views(db);
    ViewGraphRepository graphs(db);
    const auto set = views.createObjectSet(map, "globe");
    const auto other = views.createObjectSet(map, "cuboid");
    std::vector<std::int64_t> ids;
    for (int i = 0; i < 3; ++i) {
      ViewRecord v;
      v.objectSetId = set;
      v.camera = CameraKind::Mono;
      v.intrinsics = fixtures::intrinsics(640, 480);
      ids.push_back(views.addView(v));
    }
    ViewRecord stranger;
    stranger.objectSetId = other;
    stranger.camera = CameraKind::Mono;
    stranger.intrinsics = fixtures::intrinsics(640, 480);
    const auto strangerId = views.addView(stranger);
    QVERIFY(!graphs.load(set));  // nothing saved yet

    ViewGraphRecord g;
    g.objectSetId = set;
    for (int i = 0; i < 3; ++i) {
      ObjectViewRecord v;
      v.viewId = ids[std::size_t(i)];
      v.pose = {1, 0, 0, 0.1 * i, 0, 1, 0, 0, 0, 0, 1, 0.45};
      v.labels = {i, i + 7, 1000 + i};
      v.name = "view " + std::to_string(i);
      g.views.push_back(v);
    }
    g.edges = {{ids[0], ids[1], 40, 12.5}, {ids[1], ids[0], 40, 11.0}, {ids[1], ids[2], 9, 30.25}};
    g.costModel = "%YAML:1.0\nmodel: text";
    g.goalView = ids[2];
    graphs.save(g);
    const auto back = graphs.load(set).value();
    QCOMPARE(back.views.size(), std::size_t(3));
    QCOMPARE(back.views[1].pose, g.views[1].pose);
    QCOMPARE(back.views[2].labels, g.views[2].labels);
    QCOMPARE(back.views[1].name, std::string("view 1"));
    QVERIFY(back.edges == g.edges);
    QCOMPARE(back.costModel, g.costModel);
    QCOMPARE(back.goalView, g.goalView);
    QVERIFY(!back.workcell);  // none given: none stored
    g.workcell = WorkcellPlacement{1.25, -3.5, 0.75};
    graphs.save(g);
    QVERIFY(graphs.load(set)->workcell == g.workcell);

    // Saving replaces the whole graph; bad input names the field and writes nothing.
    g.edges.pop_back();
    graphs.save(g);
    QCOMPARE(rows(db, "view_graph_edges"), 2);
    auto bad = g;
    bad.edges.push_back({ids[0], strangerId, 5, 1.0});
    QVERIFY(storeErrorOf([&] { graphs.save(bad); }).contains("outside the set"));
    bad = g;
    bad.edges[0].cost = -1.0;
    QVERIFY(storeErrorOf([&] { graphs.save(bad); }).contains("cost must be finite"));
    bad = g;
    bad.views[0].pose[3] = std::nan("");
    QVERIFY(storeErrorOf([&] { graphs.save(bad); }).contains("pose is not finite"));
    bad = g;
    bad.goalView = strangerId;
    QVERIFY(storeErrorOf([&] { graphs.save(bad); }).contains("goal view"));
    bad = g;
    bad.workcell->theta = std::numeric_limits<double>::infinity();
    QVERIFY(storeErrorOf([&] { graphs.save(bad); }).contains("workcell placement"));
    QVERIFY(graphs.load(set)->workcell == g.workcell);
    bad = g;
    bad.objectSetId = 999;
    QVERIFY(storeErrorOf([&] { graphs.save(bad); }).contains("object set 999"));
    QCOMPARE(rows(db, "view_graph_edges"), 2);
    QCOMPARE(rows(db, "object_views"), 3);
    QCOMPARE(graphs.load(set)->costModel, g.costModel);

    // A damaged pose is refused on loading, naming the view.
    db.prepare(
          "UPDATE object_views SET pose = '[1,2,3,4,5,6,7,8,9,10,11,\"x\"]' WHERE view_id = ?1")
        .bind(1, ids[0])
        .run();
    QVERIFY(storeErrorOf([&] {
              graphs.load(set);
            }).contains(QString("view %1: object_views.pose").arg(ids[0])));

    // Deleting the set deletes its graph.
    views.deleteObjectSet(set);
    QCOMPARE(rows(db, "object_views"), 0);
    QCOMPARE(rows(db, "view_graph_edges"), 0);
    QCOMPARE(rows(db, "cost_models"), 0);
    QCOMPARE(rows(db, "workcell_placements"), 0);
  }

  void corruptFeatureBlobIsReportedAndNodeMarkedDamaged() {
    auto db = Database::open(p(file("damaged.db")));
    const auto map = buildMap(db, "damaged");
    MapRepository maps(db);
    ViewRepository views(db);
    const auto nodes = maps.nodes(map);
    const auto victim = views.viewsOfNode(nodes[1].id)[0].id;
    const auto flipped = views.viewsOfNode(nodes[2].id)[1].id;
    // Truncate one view's descriptors (length check); zero another's keypoints (CRC check).
    db.prepare("UPDATE features SET descriptors = substr(descriptors, 1, 100) WHERE view_id = ?1")
        .bind(1, victim)
        .run();
    db.prepare("UPDATE features SET keypoints = zeroblob(length(keypoints)) WHERE view_id = ?1")
        .bind(1, flipped)
        .run();
    try {
      views.viewsOfNode(nodes[1].id);
      QFAIL("a truncated blob was not reported");
    } catch (const FeatureBlobError& e) {
      QCOMPARE(e.viewId(), victim);
      QCOMPARE(e.nodeId(), nodes[1].id);
      QCOMPARE(e.field(), std::string("descriptors"));
      const QString m = e.what();
      QVERIFY2(m.contains("damaged.db") && m.contains(QString("node %1").arg(nodes[1].id)),
               qPrintable(m));
    }
    QVERIFY(storeErrorOf([&] { views.features(flipped); }).contains("keypoints: CRC-32 mismatch"));

    const auto loaded = views.loadMapFeatures(map);
    QCOMPARE(loaded.views.size(), std::size_t(4));
    QCOMPARE(loaded.damaged.size(), std::size_t(2));
    for (const auto& e : loaded.damaged) maps.markDamaged(e.nodeId(), e.what());
    QVERIFY(!maps.findNode(nodes[0].id)->damaged);
    QVERIFY(maps.findNode(nodes[1].id)->damaged);
    QVERIFY(QString::fromStdString(maps.findNode(nodes[2].id)->damageReason).contains("CRC-32"));
    maps.clearDamaged(nodes[2].id);
    QVERIFY(!maps.findNode(nodes[2].id)->damaged);
  }

  void missionsAndRuns() {
    auto db = Database::open(p(file("missions.db")));
    MapRepository maps(db);
    MissionRepository missions(db);
    const auto map = maps.createMap("m");
    const auto a = maps.addNode({0, map, NodeType::Room, "a", {}});
    const auto elsewhere = maps.addNode({0, maps.createMap("other"), NodeType::Room, "b", {}});
    const auto mission = missions.createMission(map, "fetch", a);
    QVERIFY(storeErrorOf([&] { missions.createMission(map, "fetch", a); }).contains("already"));
    QVERIFY(storeErrorOf([&] {
              missions.createMission(map, "far", elsewhere);
            }).contains("not a node"));
    QVERIFY(storeErrorOf([&] { missions.setGoal(mission, elsewhere); }).contains("not a node"));
    missions.renameMission(mission, "fetch the mug");
    const auto run = missions.startRun(mission);
    missions.appendLog(run, "left a");
    missions.appendLog(run, "arrived");
    QVERIFY(!missions.runs(mission)[0].endedAt);
    missions.finishRun(run, MissionOutcome::Aborted);
    const auto runs = missions.runs(mission);
    QCOMPARE(runs.size(), std::size_t(1));
    QCOMPARE(runs[0].outcome, std::optional(MissionOutcome::Aborted));
    QVERIFY(runs[0].endedAt.has_value());
    QCOMPARE(runs[0].log, std::string("left a\narrived\n"));
    QCOMPARE(missions.missions(map).front().name, std::string("fetch the mug"));
    missions.deleteMission(mission);
    QCOMPARE(rows(db, "mission_runs"), 0);
  }

  void readOnlyFileIsRefusedUnchanged() {
    const QString path = file("readonly.db");
    {
      auto db = Database::open(p(path));
      buildMap(db, "ro");
    }
    const QByteArray hash = fixtures::fileHash(path);
    if (!setImmutable(path, true)) {
      if (geteuid() == 0) QSKIP("cannot make a file read-only for root here (chattr +i refused)");
      QVERIFY(QFile::setPermissions(path, QFileDevice::ReadOwner));
    }
    const QString message = storeErrorOf([&] { Database::open(p(path), OpenMode::MustExist); });
    setImmutable(path, false);
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    QVERIFY2(message.contains("readonly.db") && message.contains("read-only"), qPrintable(message));
    QCOMPARE(fixtures::fileHash(path), hash);
    QVERIFY(!QFile::exists(path + "-wal"));
  }

  void exportImportRoundTrip() {
    auto source = Database::open(p(file("share-src.db")));
    const auto map = buildMap(source, "corridor A");
    // The object set's view graph and workcell, and the run's numbers, travel with the map.
    ViewRepository sourceViews(source);
    const auto set = sourceViews.objectSets(map).front().id;
    const auto setViews = sourceViews.viewsOfObjectSet(set, WithImages::No);
    ViewGraphRecord graph;
    graph.objectSetId = set;
    graph.views.push_back(
        {setViews.front().id, "pre-grasp", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.3}, {4, 5}});
    graph.costModel = "%YAML:1.0\nmodel: text";
    graph.goalView = setViews.front().id;
    graph.workcell = WorkcellPlacement{2.0, 7.5, -1.5};
    ViewGraphRepository(source).save(graph);
    MissionRepository runsA(source);
    const auto runA = runsA.runs(runsA.missions(map).front().id).front().id;
    MissionRunNumbers numbers;
    numbers.durationSeconds = 41.5;
    numbers.collisions = 0;
    numbers.alignmentObject = "cup";
    numbers.alignmentErrorMm = 0.25;
    runsA.setRunNumbers(runA, numbers);
    const QString out = file("corridor-a.visnavmap");
    const auto counts = exportMap(source, map, p(out));
    QCOMPARE(counts, (MapFileCounts{3, 7, 7, 3, 1, 1}));
    QVERIFY(!QFile::exists(out + "-wal") && !QFile::exists(out + ".tmp"));
    QVERIFY(!storeErrorOf([&] { exportMap(source, map, p(out)); }).isEmpty());

    auto target = Database::open(p(file("share-dst.db")));
    buildMap(target, "other");  // ids in use: the import must renumber
    const auto imported = importMap(target, p(out));
    QCOMPARE(imported.name, std::string("corridor A"));
    QCOMPARE(imported.counts, counts);
    // The same again: the name is taken now.
    QCOMPARE(importMap(target, p(out)).name, std::string("corridor A (2)"));

    MapRepository a(source), b(target);
    const auto ga = a.graph(map), gb = b.graph(imported.mapId);
    QCOMPARE(gb.nodes.size(), ga.nodes.size());
    QCOMPARE(gb.edges.size(), ga.edges.size());
    ViewRepository va(source), vb(target);
    for (std::size_t i = 0; i < ga.nodes.size(); ++i) {
      QCOMPARE(gb.nodes[i].name, ga.nodes[i].name);
      const auto x = va.viewsOfNode(ga.nodes[i].id, WithImages::Yes);
      const auto y = vb.viewsOfNode(gb.nodes[i].id, WithImages::Yes);
      QCOMPARE(y.size(), x.size());
      for (std::size_t k = 0; k < x.size(); ++k) {
        QVERIFY(y[k].image == x[k].image);
        QVERIFY(y[k].features == x[k].features);
      }
    }
    for (std::size_t i = 0; i < ga.edges.size(); ++i) {
      QCOMPARE(gb.edges[i].behaviours, ga.edges[i].behaviours);
      QCOMPARE(gb.edges[i].cost, ga.edges[i].cost);
    }
    QCOMPARE(vb.objectSets(imported.mapId).size(), std::size_t(1));
    const auto importedSet = vb.objectSets(imported.mapId).front().id;
    const auto importedView = vb.viewsOfObjectSet(importedSet, WithImages::No).front().id;
    const auto g2 = ViewGraphRepository(target).load(importedSet).value();
    QCOMPARE(g2.views.size(), std::size_t(1));
    QCOMPARE(g2.views.front().viewId, importedView);  // renumbered with the views
    QCOMPARE(g2.views.front().pose, graph.views.front().pose);
    QCOMPARE(g2.views.front().labels, graph.views.front().labels);
    QCOMPARE(g2.costModel, graph.costModel);
    QCOMPARE(g2.goalView, std::optional<std::int64_t>(importedView));
    QVERIFY(g2.workcell == graph.workcell);
    MissionRepository runsB(target);
    const auto missionB = runsB.missions(imported.mapId).front();
    QCOMPARE(missionB.goalNode, gb.nodes[2].id);
    QVERIFY(runsB.runs(missionB.id).front().numbers == numbers);
  }

  // The map-import fuzzer's seed (tests/fuzz/corpus/map_import, written by make_map_seed) must
  // stay a file this build imports, or the fuzzer only explores refusals: regenerate it with
  // build-asan/bin/make_map_seed when the schema changes (docs/safety.md).
  void fuzzSeedStillImports() {
    const fs::path seed =
        fs::path(visnav::build_paths::sourceDir()) / "tests/fuzz/corpus/map_import/seed.visnav-map";
    QVERIFY2(fs::exists(seed), seed.c_str());
    auto target = Database::open(p(file("seed-dst.db")));
    const auto imported = importMap(target, seed);
    QCOMPARE(imported.name, std::string("seed"));
    QCOMPARE(imported.counts, (MapFileCounts{3, 6, 6, 2, 0, 0}));
    // Negative control: the seed cut short is refused.
    QFile in(QString::fromStdString(seed.string()));
    QVERIFY(in.open(QIODevice::ReadOnly));
    QFile cut(file("seed-cut.visnav-map"));
    QVERIFY(cut.open(QIODevice::WriteOnly));
    cut.write(in.readAll().left(int(in.size() / 2)));
    cut.close();
    QVERIFY(!storeErrorOf([&] { importMap(target, p(cut.fileName())); }).isEmpty());
  }

  void brokenImportChangesNothing() {
    auto source = Database::open(p(file("broken-src.db")));
    const auto map = buildMap(source, "to break");
    const QString good = file("good.visnavmap");
    exportMap(source, map, p(good));
    QFile in(good);
    QVERIFY(in.open(QIODevice::ReadOnly));
    const QByteArray bytes = in.readAll();

    const auto write = [&](const QString& name, const QByteArray& content) {
      QFile f(file(name));
      f.open(QIODevice::WriteOnly);
      f.write(content);
      return file(name);
    };
    const QString damagedBlob = file("blob.visnavmap");
    QVERIFY(QFile::copy(good, damagedBlob));
    fixtures::zeroLastFeatureBlob(damagedBlob);
    const QString foreign = file("foreign.visnavmap");
    QVERIFY(QFile::copy(good, foreign));
    {
      sqlite3* raw = nullptr;
      sqlite3_open(QFile::encodeName(foreign).constData(), &raw);
      sqlite3_exec(raw, "PRAGMA application_id = 7", nullptr, nullptr, nullptr);
      sqlite3_close(raw);
    }
    const QString targetPath = file("broken-dst.db");
    auto target = Database::open(p(targetPath));
    buildMap(target, "precious");
    const Counts before = Counts::of(target);
    const QByteArray hash = fixtures::fileHash(targetPath);
    const std::vector<std::pair<QString, QString>> cases = {
        {write("truncated.visnavmap", bytes.left(bytes.size() / 2)), ""},
        {write("garbage.visnavmap", QByteArray(20000, 'x')), "not a VisNav database"},
        {write("empty.visnavmap", {}), ""},
        {damagedBlob, "CRC-32"},
        {foreign, "another application"},
        {file("missing.visnavmap"), "does not exist"},
    };
    for (const auto& [name, expected] : cases) {
      const QString f = name;  // clang 14 cannot capture a structured binding in a lambda
      const QString message = storeErrorOf([&] { importMap(target, p(f)); });
      QVERIFY2(!message.isEmpty(), qPrintable(f + " was imported"));
      QVERIFY2(message.contains(QFileInfo(f).fileName()) && message.contains(expected),
               qPrintable(message));
      QVERIFY(Counts::of(target) == before);
    }
    QCOMPARE(fixtures::fileHash(targetPath), hash);
  }
};

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  TestMapStore repositories;
  const auto capture = makeCaptureWriterTests();
  int failed = QTest::qExec(&repositories, argc, argv);
  failed += QTest::qExec(capture.get(), argc, argv);
  return failed;
}

#include "test_map_store.moc"
