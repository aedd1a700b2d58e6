// core/store for the map editor: display positions (schema 3, migrated from 2 with a backup),
// snapshots of a node / an edge restored with the same ids (undo of delete), a node's views
// listed also when their features are damaged, and what must fail: restoring over a taken id,
// a non-finite position, an unknown node.

#include <sqlite3.h>

#include <QTemporaryDir>
#include <QtTest>

#include "map_fixtures.h"
#include "visnav/store/map_exchange.h"
#include "visnav/store/node_views.h"
#include "visnav/store/row_snapshot.h"

using namespace visnav::store;
using fixtures::rows;
using fixtures::storeErrorOf;
namespace fs = std::filesystem;

namespace {

/// Every row of the map tables as text (blobs as hex), by table and rowid: equal dumps mean
/// equal contents, byte for byte.
QString dump(const Database& db) {
  QString out;
  for (const char* table : {"maps", "nodes", "views", "features", "edges", "missions"}) {
    sqlite3_stmt* st = nullptr;
    const std::string sql = std::string("SELECT * FROM ") + table + " ORDER BY rowid";
    if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &st, nullptr) != SQLITE_OK) return {};
    out += table;
    while (sqlite3_step(st) == SQLITE_ROW) {
      out += "\n ";
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        const int type = sqlite3_column_type(st, c);
        if (type == SQLITE_NULL) {
          out += "NULL|";
        } else if (type == SQLITE_BLOB) {
          out += QByteArray(static_cast<const char*>(sqlite3_column_blob(st, c)),
                            sqlite3_column_bytes(st, c))
                     .toHex() +
                 "|";
        } else {
          out += QString::fromUtf8(reinterpret_cast<const char*>(sqlite3_column_text(st, c))) +
                 QString::number(type) + "|";
        }
      }
    }
    sqlite3_finalize(st);
    out += "\n";
  }
  return out;
}

std::vector<std::int64_t> nodeIds(Database& db, std::int64_t map) {
  std::vector<std::int64_t> ids;
  for (const auto& n : MapRepository(db).nodes(map)) ids.push_back(n.id);
  return ids;
}

}  // namespace

class TestMapEditing : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  QString file(const QString& name) const { return tmp_.filePath(name); }
  static fs::path p(const QString& f) { return fs::path(f.toStdString()); }

 private slots:
  void initTestCase() { QVERIFY(tmp_.isValid()); }

  void displayPositionKeepsOdometry() {
    auto db = Database::open(p(file("display.db")));
    MapRepository maps(db);
    const auto map = maps.createMap("m");
    const auto n = maps.addNode({0, map, NodeType::Door, "d", {1.5, -2.0, 0.3}});
    QVERIFY(!maps.findNode(n)->display);  // drawn at its odometry until moved
    maps.setDisplayPosition(n, DisplayPosition{4.25, 7.5});
    const auto moved = maps.findNode(n).value();
    QCOMPARE(moved.display.value(), (DisplayPosition{4.25, 7.5}));
    QCOMPARE(moved.pose, (OdometryPose{1.5, -2.0, 0.3}));  // the taught pose stays
    QCOMPARE(maps.graph(map).nodes.at(0).display.value(), (DisplayPosition{4.25, 7.5}));
    maps.setDisplayPosition(n, std::nullopt);
    QVERIFY(!maps.findNode(n)->display);
    // Refused, nothing changed.
    QVERIFY(storeErrorOf([&] {
              maps.setDisplayPosition(n, DisplayPosition{std::nan(""), 0});
            }).contains("not finite"));
    QVERIFY(storeErrorOf([&] {
              maps.setDisplayPosition(n + 100, DisplayPosition{1, 1});
            }).contains("no node " + QString::number(n + 100)));
    QVERIFY(!maps.findNode(n)->display);
    // Half a position is refused by the schema itself.
    QVERIFY(storeErrorOf([&] {
              db.exec("UPDATE nodes SET display_x = 1 WHERE id = " + std::to_string(n));
            }).contains("CHECK"));
  }

  void migrationFromSchema2() {
    const QString path = file("v2.db");
    auto v2 = schemaMigrations();
    v2.resize(2);
    {
      auto old = Database::open(p(path), OpenMode::CreateIfMissing, v2);
      MapRepository(old).createMap("old");
      old.exec(
          "INSERT INTO nodes(map_id, type, name, odom_x, odom_z, odom_theta) "
          "VALUES (1, 'room', 'lab', 1, 2, 3)");
    }
    auto db = Database::open(p(path), OpenMode::MustExist);
    QCOMPARE(db.schemaVersion(), currentSchemaVersion());
    QVERIFY(QFile::exists(path + ".v2.bak"));
    const auto node = MapRepository(db).nodes(1).at(0);
    QCOMPARE(node.name, std::string("lab"));
    QVERIFY(!node.display);
    auto fresh = Database::open(p(file("fresh3.db")));
    const auto schema = [](const Database& d) {
      auto st = d.prepare(
          "SELECT group_concat(name || sql, ';') FROM "
          "(SELECT name, sql FROM sqlite_master ORDER BY name)");
      st.step();
      return st.columnText(0);
    };
    QCOMPARE(schema(db), schema(fresh));
  }

  void deletedNodeIsRestoredExactly() {
    auto db = Database::open(p(file("snapshot.db")));
    const auto map = fixtures::buildMap(db, "corridor");
    const auto ids = nodeIds(db, map);
    const auto victim = ids[2];  // the goal of mission "to n2", in edges 2->3 and 3->1
    MapRepository(db).setDisplayPosition(victim, DisplayPosition{-1, 9});
    // A damaged blob must come back damaged, byte for byte (the snapshot does not check).
    db.exec(
        "UPDATE features SET keypoints_crc32 = keypoints_crc32 + 1 WHERE view_id = "
        "(SELECT min(id) FROM views WHERE node_id = " +
        std::to_string(victim) + ")");
    const QString before = dump(db);
    const auto snap = snapshotNode(db, victim);
    QCOMPARE(snap.rowCount("nodes"), std::size_t(1));
    QCOMPARE(snap.rowCount("views"), std::size_t(2));
    QCOMPARE(snap.rowCount("features"), std::size_t(2));
    QCOMPARE(snap.rowCount("edges"), std::size_t(2));
    QCOMPARE(snap.missionsWithGoal.size(), std::size_t(1));

    MapRepository(db).deleteNode(victim);
    QCOMPARE(rows(db, "nodes"), 2);
    QCOMPARE(rows(db, "edges"), 1);
    QCOMPARE(rows(db, "views"), 4 + 1);  // + the object set's view
    QCOMPARE(MissionRepository(db).missions(map).at(0).goalNode, std::int64_t(0));
    QVERIFY(dump(db) != before);  // negative control: the dump sees the delete

    restoreRows(db, snap);
    QCOMPARE(dump(db), before);
    QCOMPARE(MissionRepository(db).missions(map).at(0).goalNode, victim);
    QCOMPARE(ViewRepository(db).loadMapFeatures(map).damaged.size(), std::size_t(1));
  }

  void restoreRefusesTakenIdAndChangesNothing() {
    auto db = Database::open(p(file("taken.db")));
    const auto map = fixtures::buildMap(db, "corridor");
    const auto ids = nodeIds(db, map);
    MapRepository maps(db);
    const auto snap = snapshotNode(db, ids[2]);
    maps.deleteNode(ids[2]);
    // SQLite hands the largest id out again: a node added since takes the deleted one's id.
    const auto newcomer = maps.addNode({0, map, NodeType::Room, "newcomer", {0, 0, 0}});
    QCOMPARE(newcomer, ids[2]);
    const QString before = dump(db);
    const QString error = storeErrorOf([&] { restoreRows(db, snap); });
    QVERIFY2(error.contains("cannot restore node " + QString::number(ids[2])), qPrintable(error));
    QCOMPARE(dump(db), before);
    // An edge whose other node is gone cannot come back either.
    const auto edgeSnap = snapshotEdge(db, maps.edges(map).at(0).id);
    const auto from = maps.edges(map).at(0).fromNode;
    maps.deleteNode(from);
    const QString before2 = dump(db);
    QVERIFY(storeErrorOf([&] { restoreRows(db, edgeSnap); }).contains("cannot restore edge"));
    QCOMPARE(dump(db), before2);
  }

  void removedEdgeIsRestoredWithItsId() {
    auto db = Database::open(p(file("edge.db")));
    const auto map = fixtures::buildMap(db, "corridor");
    MapRepository maps(db);
    const auto edge = maps.edges(map).at(1);
    maps.setFailurePolicy(edge.id, {FailurePolicy::Kind::Retry, 3, 0.0});
    const QString before = dump(db);
    const auto snap = snapshotEdge(db, edge.id);
    maps.removeEdge(edge.id);
    QVERIFY(!maps.findEdge(edge.id));
    restoreRows(db, snap);
    QCOMPARE(dump(db), before);
    QCOMPARE(maps.findEdge(edge.id)->failurePolicy.retries, 3);
    QVERIFY(storeErrorOf([&] { snapshotEdge(db, 999); }).contains("no edge 999"));
    QVERIFY(storeErrorOf([&] { snapshotNode(db, 999); }).contains("no node 999"));
  }

  void damagedViewsAreListedWithTheirProblem() {
    auto db = Database::open(p(file("display-views.db")));
    const auto map = fixtures::buildMap(db, "corridor");
    const auto node = nodeIds(db, map)[1];
    auto views = viewsOfNodeForDisplay(db, node);
    QCOMPARE(views.size(), std::size_t(2));
    QVERIFY(views[0].featureProblem.empty() && views[0].view.features);
    QCOMPARE(views[0].view.features->count, 50);
    QVERIFY(views[0].view.image.empty());  // images are read one at a time when shown
    db.exec("UPDATE features SET descriptors_crc32 = 0 WHERE view_id = " +
            std::to_string(views[1].view.id));
    QVERIFY(storeErrorOf([&] { ViewRepository(db).viewsOfNode(node); }).contains("damaged"));
    views = viewsOfNodeForDisplay(db, node);  // both still listed
    QCOMPARE(views.size(), std::size_t(2));
    QVERIFY(views[0].featureProblem.empty());
    QVERIFY(!views[1].view.features);
    QVERIFY2(QString::fromStdString(views[1].featureProblem).contains("descriptors"),
             views[1].featureProblem.c_str());
    QVERIFY(viewsOfNodeForDisplay(db, 12345).empty());
  }

  void exportImportKeepsDisplayPosition() {
    auto db = Database::open(p(file("exp.db")));
    const auto map = fixtures::buildMap(db, "corridor");
    const auto ids = nodeIds(db, map);
    MapRepository(db).setDisplayPosition(ids[1], DisplayPosition{3, -4});
    exportMap(db, map, p(file("corridor.vnmap")));
    auto other = Database::open(p(file("other.db")));
    const auto imported = importMap(other, p(file("corridor.vnmap")));
    const auto nodes = MapRepository(other).nodes(imported.mapId);
    QCOMPARE(nodes.size(), std::size_t(3));
    QVERIFY(!nodes[0].display);
    QCOMPARE(nodes[1].display.value(), (DisplayPosition{3, -4}));
  }
};

QTEST_GUILESS_MAIN(TestMapEditing)
#include "test_map_editing.moc"
