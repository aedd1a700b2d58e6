// The map view and its editor, offscreen, on a temporary database built through the store API:
// the map chooser, a node's views and features in the details pane, and every edit through the
// panel's widgets, the mouse and the undo stack (rename, node type, edge type, move, delete a
// node, add an edge), each checked in the database's rows, undone back to the rows as they
// were, and redone. Negative controls: a deleted node's edges' rows are gone until undo brings
// them back with the same content; an undo the database refuses clears the history and changes
// nothing; the activation bars and the current-node ring are checked in the pixels.

#include <sqlite3.h>

#include <QAction>
#include <QComboBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <cmath>

#include "image_view.h"
#include "map_document.h"
#include "map_node_details.h"
#include "map_panel.h"
#include "map_test_fixtures.h"
#include "map_view.h"
#include "visnav/engine/telemetry.h"
#include "visnav/navigation/localization_status.h"
#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/row_snapshot.h"

using namespace visnav;
using store::Database;
using store::MapRepository;

namespace {

/// One table's rows (blobs as hex) ordered by rowid.
QString dumpTable(const Database& db, const char* table, const QString& where = "1") {
  sqlite3_stmt* st = nullptr;
  const QByteArray sql =
      QStringLiteral("SELECT * FROM %1 WHERE %2 ORDER BY rowid").arg(table, where).toUtf8();
  if (sqlite3_prepare_v2(db.handle(), sql.constData(), -1, &st, nullptr) != SQLITE_OK)
    return "bad query";
  QString out;
  while (sqlite3_step(st) == SQLITE_ROW) {
    for (int c = 0; c < sqlite3_column_count(st); ++c) {
      if (sqlite3_column_type(st, c) == SQLITE_BLOB)
        out += QByteArray(static_cast<const char*>(sqlite3_column_blob(st, c)),
                          sqlite3_column_bytes(st, c))
                   .toHex();
      else
        out += QString::fromUtf8(reinterpret_cast<const char*>(sqlite3_column_text(st, c)));
      out += '|';
    }
    out += '\n';
  }
  sqlite3_finalize(st);
  return out;
}

QString dumpAll(const Database& db) {
  QString out;
  for (const char* t : {"nodes", "views", "features", "edges"}) out += t + dumpTable(db, t);
  return out;
}

QString text(const Database& db, const QString& sql) {
  auto st = db.prepare(sql.toStdString());
  return st.step() ? QString::fromStdString(st.columnText(0)) : QStringLiteral("<no row>");
}

std::int64_t count(const Database& db, const QString& sql) {
  auto st = db.prepare(sql.toStdString());
  st.step();
  return st.columnInt64(0);
}

/// Pixels of `colour` (within 12 per channel) inside `area` of `image`.
int pixelsLike(const QImage& image, const QRect& area, const QColor& colour) {
  int n = 0;
  for (int y = std::max(area.top(), 0); y <= std::min(area.bottom(), image.height() - 1); ++y)
    for (int x = std::max(area.left(), 0); x <= std::min(area.right(), image.width() - 1); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) < 12 && std::abs(c.green() - colour.green()) < 12 &&
          std::abs(c.blue() - colour.blue()) < 12)
        ++n;
    }
  return n;
}

}  // namespace

class TestMapView : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  QString path_;
  std::unique_ptr<Database> db_;  ///< a second connection: what another process would see
  mapfixtures::SmallMap m_;
  std::int64_t otherMap_ = 0;

  std::unique_ptr<ui::MapPanel> openPanel() {
    auto panel = std::make_unique<ui::MapPanel>();
    panel->resize(1000, 650);
    panel->show();
    [[maybe_unused]] bool exposed = QTest::qWaitForWindowExposed(panel.get());
    QString error;
    if (!panel->openDatabase(path_, &error)) qWarning("%s", qPrintable(error));
    panel->openMap(m_.map);
    panel->view()->fitToMap();
    return panel;
  }

  static void click(ui::MapView* view, QPointF at, Qt::KeyboardModifiers mods = {}) {
    QTest::mouseClick(view, Qt::LeftButton, mods, at.toPoint());
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    path_ = tmp_.filePath("operator.db");
    db_ = std::make_unique<Database>(Database::open(path_.toStdString()));
    m_ = mapfixtures::buildSmallMap(*db_, "ground floor");
    auto& maps = *db_;
    otherMap_ = MapRepository(maps).createMap("basement");
    MapRepository(maps).addNode({0, otherMap_, store::NodeType::Room, "boiler", {5, 5, 0}});
  }

  void localizationFeedsTheView() {
    // The "localization" product of telemetry (a mission's LocalizationTask) marks the current
    // node and the candidates' activations; on an edge or LOST no node is current; a repeated
    // status (same sequence) is not redrawn.
    auto panel = openPanel();
    auto t = std::make_shared<engine::Telemetry>();
    auto status = std::make_shared<navigation::LocalizationStatus>();
    status->state = navigation::LocalizationState::AtNode;
    status->node = m_.b;
    status->candidates = {{m_.b, 0.42}, {m_.a, 0.11}};
    status->sequence = 1;
    t->products.put<navigation::LocalizationStatus>("localization", status);
    panel->showTelemetry(t);
    QCOMPARE(panel->view()->currentNode(), m_.b);
    QCOMPARE(panel->view()->activations().size(), std::size_t(2));
    QCOMPARE(panel->view()->activations().at(m_.a), 0.11);
    auto lost = std::make_shared<navigation::LocalizationStatus>();
    lost->sequence = 2;  // LOST, no candidates
    auto t2 = std::make_shared<engine::Telemetry>();
    t2->products.put<navigation::LocalizationStatus>("localization", lost);
    panel->showTelemetry(t2);
    QCOMPARE(panel->view()->currentNode(), std::int64_t(0));
    QVERIFY(panel->view()->activations().empty());
    panel->showTelemetry(t);  // a different step (sequence 1 after 2) is drawn
    QCOMPARE(panel->view()->currentNode(), m_.b);
    panel->view()->setCurrentNode(0);
    panel->showTelemetry(t);  // the same step again: not redrawn
    QCOMPARE(panel->view()->currentNode(), std::int64_t(0));
  }

  void chooserListsTheMaps() {
    auto panel = openPanel();
    auto* chooser = panel->mapChooser();
    QCOMPARE(chooser->count(), 2);
    QVERIFY(chooser->isEnabled());
    QCOMPARE(chooser->itemText(0), QString("basement"));  // by name
    chooser->setCurrentIndex(0);
    QCOMPARE(panel->document().mapId(), otherMap_);
    QCOMPARE(panel->document().graph().nodes.size(), std::size_t(1));
    chooser->setCurrentIndex(1);
    QCOMPARE(panel->document().mapId(), m_.map);
    QCOMPARE(panel->document().graph().nodes.size(), std::size_t(3));
    QCOMPARE(panel->document().graph().edges.size(), std::size_t(4));
    // A file that is not there: a message naming it, nothing shown.
    ui::MapPanel broken;
    QString error;
    QVERIFY(!broken.openDatabase(tmp_.filePath("missing.db"), &error));
    QVERIFY2(error.contains("missing.db"), qPrintable(error));
    QCOMPARE(broken.mapChooser()->count(), 0);
  }

  void clickShowsViewsAndFeatures() {
    auto panel = openPanel();
    auto* view = panel->view();
    const QPointF b = view->nodeCentre(m_.b);
    QCOMPARE(view->nodeAt(b), m_.b);
    QCOMPARE(view->nodeAt(b + QPointF(40, 40)), std::int64_t(0));
    click(view, b);
    QCOMPARE(view->selectedNode(), m_.b);
    auto* details = panel->details();
    QCOMPARE(details->views().size(), std::size_t(1));
    QCOMPARE(details->currentView(), 0);
    QVERIFY(details->imageView()->hasImage());
    QCOMPARE(details->imageView()->image().size(), QSize(320, 240));  // decoded from the store
    QCOMPARE(details->drawnFeatures(), 25);
    QVERIFY(details->headerText().contains("B"));
    // Nothing under the mouse: selection cleared, no views.
    click(view, b + QPointF(-60, 80));
    QCOMPARE(view->selectedNode(), std::int64_t(0));
    QCOMPARE(details->views().size(), std::size_t(0));
  }

  void editsPersistUndoAndRedo() {
    auto panel = openPanel();
    auto* view = panel->view();
    auto* undo = panel->undoStack();
    const auto& db = *db_;
    const QString initial = dumpAll(db);
    const auto nodeSql = [&](const char* col, std::int64_t id) {
      return text(db, QStringLiteral("SELECT %1 FROM nodes WHERE id = %2").arg(col).arg(id));
    };

    // 1. Rename B through the name field.
    click(view, view->nodeCentre(m_.b));
    panel->nameEdit()->selectAll();
    QTest::keyClicks(panel->nameEdit(), "lab door");
    QTest::keyClick(panel->nameEdit(), Qt::Key_Return);
    QCOMPARE(nodeSql("name", m_.b), QString("lab door"));

    // 2. Make B a room through the type chooser.
    auto* type = panel->typeChooser();
    const int room = type->findText(ui::nodeTypeLabel(store::NodeType::Room));
    QVERIFY(room >= 0);
    type->setCurrentIndex(room);
    emit type->activated(room);
    QCOMPARE(nodeSql("type", m_.b), QString("room"));

    // 3. Click the edge A->C (open space) and make it a door edge.
    const QPointF mid = (view->nodeCentre(m_.a) + view->nodeCentre(m_.c)) / 2;
    QCOMPARE(view->edgeAt(mid), m_.ac);
    click(view, mid);
    QCOMPARE(view->selectedEdge(), m_.ac);
    const int door = type->findText(ui::edgeTypeLabel(store::EdgeType::Door));
    type->setCurrentIndex(door);
    emit type->activated(door);
    QCOMPARE(text(db, QString("SELECT type FROM edges WHERE id = %1").arg(m_.ac)), QString("door"));
    // Its behaviour set follows (it was open space's): door passing, not open space's homing only.
    const auto behaviours = [&] {
      return text(db, QString("SELECT behaviours FROM edges WHERE id = %1").arg(m_.ac));
    };
    QVERIFY2(behaviours().contains("door_passing"), qPrintable(behaviours()));

    // 4. Drag A 60 px right and 40 px up: x decreases (x points left), z increases.
    const double scale = view->pixelsPerMetre();
    const QPoint from = view->nodeCentre(m_.a).toPoint();
    const QPoint to = from + QPoint(60, -40);
    QTest::mousePress(view, Qt::LeftButton, {}, from);
    for (int i = 1; i <= 6; ++i) {
      QMouseEvent move(QEvent::MouseMove, from + (to - from) * i / 6,
                       view->mapToGlobal(from + (to - from) * i / 6), Qt::NoButton, Qt::LeftButton,
                       Qt::NoModifier);
      QApplication::sendEvent(view, &move);
    }
    QTest::mouseRelease(view, Qt::LeftButton, {}, to);
    QVERIFY(std::abs(nodeSql("display_x", m_.a).toDouble() - (0 - 60 / scale)) < 1e-9);
    QVERIFY(std::abs(nodeSql("display_z", m_.a).toDouble() - (0 + 40 / scale)) < 1e-9);
    QCOMPARE(nodeSql("odom_x", m_.a).toDouble(), 0.0);  // the taught pose stays
    QVERIFY((view->nodeCentre(m_.a) - QPointF(to)).manhattanLength() < 1.0);  // drawn there

    // 5. Delete B: its view, features and all three of its edges go; A->C stays.
    const QString bEdges =
        dumpTable(db, "edges", QString("from_node = %1 OR to_node = %1").arg(m_.b));
    const QString bViews = dumpTable(db, "views", QString("node_id = %1").arg(m_.b));
    QCOMPARE(bEdges.count('\n'), 3);
    const std::int64_t features = count(db, "SELECT count(*) FROM features");
    click(view, view->nodeCentre(m_.b));
    panel->deleteAction()->trigger();
    QCOMPARE(count(db, QString("SELECT count(*) FROM nodes WHERE id = %1").arg(m_.b)), 0);
    QCOMPARE(
        count(db,
              QString("SELECT count(*) FROM edges WHERE from_node = %1 OR to_node = %1").arg(m_.b)),
        0);
    QCOMPARE(count(db, "SELECT count(*) FROM edges WHERE map_id = " + QString::number(m_.map)), 1);
    QCOMPARE(count(db, "SELECT count(*) FROM features"), features - 1);
    QVERIFY(!panel->document().node(m_.b));
    QCOMPARE(view->nodeAt(view->nodeCentre(m_.b)), std::int64_t(0));

    // 6. Add an edge C->A: select C, "Add edge", click A. Type from the nodes: room -> open space.
    click(view, view->nodeCentre(m_.c));
    panel->addEdgeAction()->trigger();
    QVERIFY(view->addingEdge());
    click(view, view->nodeCentre(m_.a));
    QVERIFY(!view->addingEdge());
    const QString newEdge = QString("from_node = %1 AND to_node = %2").arg(m_.c).arg(m_.a);
    QCOMPARE(text(db, "SELECT type FROM edges WHERE " + newEdge), QString("open_space"));
    const auto newEdgeId = count(db, "SELECT id FROM edges WHERE " + newEdge);

    // 7. A->C: retry 3 times on failure (its context menu's "On failure"). The same policy again
    // is no edit.
    const auto policyOf = [&](std::int64_t edge) {
      return text(db, QString("SELECT failure_policy FROM edges WHERE id = %1").arg(edge));
    };
    QCOMPARE(policyOf(m_.ac), QString(R"({"kind":"replan"})"));
    store::FailurePolicy retry3;
    retry3.kind = store::FailurePolicy::Kind::Retry;
    retry3.retries = 3;
    panel->document().setFailurePolicy(m_.ac, retry3);
    QCOMPARE(policyOf(m_.ac), QString(R"({"kind":"retry","n":3})"));
    QVERIFY2(undo->text(undo->count() - 1).contains("retry 3 times, then replan"),
             qPrintable(undo->text(undo->count() - 1)));
    panel->document().setFailurePolicy(m_.ac, retry3);
    QCOMPARE(undo->count(), 7);

    // 8. Remove the new edge C->A: select it, Del.
    view->selectEdge(newEdgeId);
    QVERIFY(panel->deleteAction()->isEnabled());
    panel->deleteAction()->trigger();
    QCOMPARE(count(db, "SELECT count(*) FROM edges WHERE " + newEdge), 0);
    QVERIFY(!panel->document().edge(newEdgeId));
    const QString afterAll = dumpAll(db);
    QCOMPARE(undo->count(), 8);

    // Undo, step by step, checking the rows.
    undo->undo();  // remove edge: back with its id
    QCOMPARE(count(db, "SELECT id FROM edges WHERE " + newEdge), newEdgeId);
    QVERIFY(panel->document().edge(newEdgeId));
    undo->undo();  // failure policy
    QCOMPARE(policyOf(m_.ac), QString(R"({"kind":"replan"})"));
    undo->undo();  // add edge
    QCOMPARE(count(db, "SELECT count(*) FROM edges WHERE " + newEdge), 0);
    undo->undo();  // delete B: node, view, features, edges back with the same content
    QCOMPARE(nodeSql("name", m_.b), QString("lab door"));
    QCOMPARE(dumpTable(db, "edges", QString("from_node = %1 OR to_node = %1").arg(m_.b)), bEdges);
    QCOMPARE(dumpTable(db, "views", QString("node_id = %1").arg(m_.b)), bViews);
    QCOMPARE(count(db, "SELECT count(*) FROM features"), features);
    QVERIFY(panel->document().node(m_.b));
    undo->undo();                                     // move
    QCOMPARE(nodeSql("display_x", m_.a), QString());  // NULL again
    undo->undo();                                     // edge type
    QCOMPARE(text(db, QString("SELECT type FROM edges WHERE id = %1").arg(m_.ac)),
             QString("open_space"));
    QVERIFY2(!behaviours().contains("door_passing"), qPrintable(behaviours()));
    undo->undo();  // node type
    QCOMPARE(nodeSql("type", m_.b), QString("door"));
    QVERIFY(dumpAll(db) != initial);  // negative control: the name still differs
    undo->undo();                     // rename
    QCOMPARE(nodeSql("name", m_.b), QString("B"));
    QCOMPARE(dumpAll(db), initial);
    QVERIFY(!undo->canUndo());

    // Redo everything: the same rows as after the edits (the new edge removed again).
    for (int i = 0; i < 8; ++i) undo->redo();
    QCOMPARE(dumpAll(db), afterAll);
    QCOMPARE(policyOf(m_.ac), QString(R"({"kind":"retry","n":3})"));
    // And back, through the Undo action (Ctrl+Z in the window).
    for (int i = 0; i < 8; ++i) panel->undoAction()->trigger();
    QCOMPARE(dumpAll(db), initial);
  }

  void refusedUndoClearsHistoryAndChangesNothing() {
    auto panel = openPanel();
    auto* view = panel->view();
    auto& doc = panel->document();
    QSignalSpy failed(&doc, &ui::MapDocument::editFailed);
    click(view, view->nodeCentre(m_.c));
    doc.renameNode(m_.c, "kitchen");
    QCOMPARE(text(*db_, QString("SELECT name FROM nodes WHERE id = %1").arg(m_.c)),
             QString("kitchen"));
    // Someone else (another connection) deletes C meanwhile; undoing the rename must fail.
    const auto snapshot = store::snapshotNode(*db_, m_.c);
    MapRepository(*db_).deleteNode(m_.c);
    const QString before = dumpAll(*db_);
    panel->undoStack()->undo();
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.at(0).at(0).toString().contains("no node"),
             qPrintable(failed.at(0).at(0).toString()));
    QTRY_COMPARE(panel->undoStack()->count(), 0);
    QCOMPARE(dumpAll(*db_), before);
    QVERIFY(!doc.node(m_.c));  // reloaded from the database
    store::restoreRows(*db_, snapshot);
    MapRepository(*db_).renameNode(m_.c, "C");
    panel->reloadMap();
    QVERIFY(doc.node(m_.c));
  }

  void activationsCurrentNodeAndPathAreDrawn() {
    auto panel = openPanel();
    auto* view = panel->view();
    const QColor green(0x2e, 0x9d, 0x32), ringBlue(0x1e, 0x88, 0xe5);
    const QPoint b = view->nodeCentre(m_.b).toPoint();
    const QRect barArea(b.x() - 40, b.y() - 25, 30, 50);
    const QRect ringArea(b.x() - 20, b.y() - 20, 40, 40);
    QCOMPARE(pixelsLike(view->grab().toImage(), barArea, green), 0);
    QCOMPARE(pixelsLike(view->grab().toImage(), ringArea, ringBlue), 0);
    view->setActivations({{m_.b, 0.35}, {m_.a, 0.05}});
    view->setCurrentNode(m_.b);
    view->setPlannedPath({m_.a, m_.b, m_.c});
    const QImage shown = view->grab().toImage();
    QVERIFY(pixelsLike(shown, barArea, green) > 40);  // recognised: green bar
    QVERIFY(pixelsLike(shown, ringArea, ringBlue) > 40);
    const QPoint a = view->nodeCentre(m_.a).toPoint();
    QCOMPARE(pixelsLike(shown, QRect(a.x() - 40, a.y() - 25, 30, 50), green), 0);  // 5 %: not
    view->setActivations({});
    view->setCurrentNode(0);
    QCOMPARE(pixelsLike(view->grab().toImage(), barArea, green), 0);
    QCOMPARE(view->plannedPath().size(), std::size_t(3));
  }

  void wheelZoomsAboutTheCursor() {
    auto panel = openPanel();
    auto* view = panel->view();
    const QPointF at = view->nodeCentre(m_.c);
    const double before = view->pixelsPerMetre();
    QWheelEvent wheel(at, view->mapToGlobal(at), {}, {0, 240}, Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(view, &wheel);
    QVERIFY(std::abs(view->pixelsPerMetre() / before - 1.44) < 1e-9);
    QVERIFY((view->nodeCentre(m_.c) - at).manhattanLength() < 1e-6);  // C stays under the cursor
    QVERIFY((view->nodeCentre(m_.a) - at).manhattanLength() > 50);
    const int h0 = view->height();
    panel->resize(panel->width(), panel->height() - 200);  // zoomed by hand: kept on resize
    QTRY_VERIFY(view->height() < h0);
    QVERIFY(std::abs(view->pixelsPerMetre() / before - 1.44) < 1e-9);
    panel->fitAction()->trigger();
    QVERIFY(view->pixelsPerMetre() < before);              // the lower view fits a smaller scale
    panel->resize(panel->width(), panel->height() + 200);  // fitted: follows the size
    QTRY_COMPARE(view->height(), h0);
    QCOMPARE(view->pixelsPerMetre(), before);
  }

  /// docs/screenshots/map-view.png: VISNAV_MAP_SCREENSHOT=FILE (under xvfb-run) writes it.
  void docsScreenshot() {
    const QString file = qEnvironmentVariable("VISNAV_MAP_SCREENSHOT");
    if (file.isEmpty()) QSKIP("set VISNAV_MAP_SCREENSHOT=FILE to write the user guide's picture");
    const QString path = tmp_.filePath("corridor.db");
    const auto corridor = [&] {
      auto db = Database::open(path.toStdString());
      return mapfixtures::buildCorridorMap(db);
    }();
    ui::MapPanel panel;
    panel.resize(1400, 860);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(panel.openDatabase(path));
    panel.view()->fitToMap();
    // Localization between door 3 and door 4, heading down the corridor (fig. 3.3 b).
    panel.view()->setRobotPose(geometry::RobotPose{0.12, 14.5, 0.04});
    const auto& d = corridor.doors;
    panel.view()->setActivations({{d[4], 0.27}, {d[3], 0.12}, {d[5], 0.07}, {d[2], 0.03}});
    panel.view()->setCurrentNode(d[4]);
    panel.view()->setPlannedPath({d[4], d[5], d[6], d[7], d[8], d[9], corridor.room9});
    QTest::mouseClick(panel.view(), Qt::LeftButton, {}, panel.view()->nodeCentre(d[3]).toPoint());
    QCOMPARE(panel.view()->selectedNode(), d[3]);
    QVERIFY(panel.details()->drawnFeatures() > 20);
    QTest::qWait(200);
    QVERIFY(panel.grab().save(file, "PNG"));
  }
};

QTEST_MAIN(TestMapView)
#include "test_map_view.moc"
