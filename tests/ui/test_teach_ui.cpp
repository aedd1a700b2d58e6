// The Teach panel end to end, offscreen, against the simulator on the wall clock: create a map,
// start teaching, drive with the keys and capture three waypoints by pressing C; the rows
// (nodes, views with features, edges with the default and an edited type) are checked in the
// database. C typed into the name field is text, not a capture; a weak waypoint takes a second
// press. The map view shows the taught waypoints at once; one is renamed there and the edit
// undone, rows checked (issue 6's GUI acceptance). With VISNAV_TEACH_SCREENSHOT=FILE the window is
// saved after teaching (docs/screenshots).

#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QtTest>

#include "engine_bridge.h"
#include "main_window.h"
#include "map_document.h"
#include "map_panel.h"
#include "map_view.h"
#include "session.h"
#include "teach_panel.h"
#include "teach_thresholds_page.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/view_repository.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace std::chrono_literals;
using store::EdgeType;
using store::NodeType;

namespace {
const QString kWorld =
    QString::fromStdString(visnav::build_paths::sourcePath("/resources/worlds/default.json"));
}

class TestTeachUi : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  std::filesystem::path db_;
  app::SimSession session_;
  std::unique_ptr<ui::EngineBridge> bridge_;
  std::unique_ptr<QSettings> settings_;
  std::unique_ptr<ui::MainWindow> window_;

  ui::TeachPanel* panel() const { return window_->teachPanel(); }
  std::size_t nodeCount(std::int64_t map) {
    auto db = store::Database::open(db_, store::OpenMode::MustExist);
    return store::MapRepository(db).nodes(map).size();
  }
  void selectData(QComboBox* box, int value) {
    const int at = box->findData(value);
    QVERIFY(at >= 0);
    box->setCurrentIndex(at);
  }
  /// Hold the Up key until odometry has advanced `metres` (a loaded machine runs the wall-clock
  /// engine slower, so a fixed key time would not say how far it drove).
  void driveForward(double metres) {
    const double z0 = bridge_->snapshot()->odometry.pose.z;
    QTest::keyPress(window_.get(), Qt::Key_Up);
    QTRY_VERIFY_WITH_TIMEOUT(bridge_->snapshot()->odometry.pose.z - z0 > metres, 15000);
    QTest::keyRelease(window_.get(), Qt::Key_Up);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(bridge_->snapshot()->groundTruth->twist.v) < 1e-3, 3000);
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    qputenv("XDG_DATA_HOME", tmp_.filePath("data").toUtf8());
    qputenv("XDG_CONFIG_HOME", tmp_.filePath("config").toUtf8());
    settings_ = std::make_unique<QSettings>(tmp_.filePath("visnav.conf"), QSettings::IniFormat);
    db_ = std::filesystem::path(tmp_.filePath("operator.db").toStdString());
    store::Database::open(db_);  // as visnav does before the session
    app::SimSessionOptions o;
    o.world = kWorld.toStdString();
    o.realtime = true;
    o.teachDatabase = db_;
    // The shared test machine can stall a render longer than 250 ms; not what is tested here.
    o.engine.deviceDeadline = 2s;
    session_ = app::openSimSession(o);
    QVERIFY(session_.teach);
    bridge_ = std::make_unique<ui::EngineBridge>(std::move(session_.engine));
    bridge_->setTeachSession(session_.teach);
    ui::SessionInfo info;
    info.worldFile = kWorld;
    info.databasePath = QString::fromStdString(db_.string());
    window_ = std::make_unique<ui::MainWindow>(*bridge_, session_.renderer, info, *settings_);
    window_->show();
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->warmUpRendering();
    bridge_->start();
    QTRY_VERIFY_WITH_TIMEOUT(bridge_->snapshot()->cycle > 30, 30000);  // running (loaded machine)
    QVERIFY(panel());
    window_->dock("teachDock")->raise();
  }

  void cleanupTestCase() {
    window_.reset();
    session_.renderer.reset();
    bridge_.reset();
  }

  void teachThreeWaypointsByKeys() {
    bridge_->setTeachThresholds({0, 0.0, 0});  // nothing is weak: each C captures at once
    auto* p = panel();
    p->newMapName()->setText("gui map");
    QTest::mouseClick(p->createMapButton(), Qt::LeftButton);
    QCOMPARE(p->mapBox()->currentText(), QString("gui map"));
    const std::int64_t map = p->mapBox()->currentData().toLongLong();
    QVERIFY(map > 0);
    QTest::mouseClick(p->startButton(), Qt::LeftButton);
    QCOMPARE(p->teachingMap(), map);

    // C typed into the name field is text, not a capture.
    p->nameEdit()->setFocus();
    p->nameEdit()->setText("lab ");
    QTest::keyClick(p->nameEdit(), Qt::Key_C);
    QCOMPARE(p->nameEdit()->text(), QString("lab c"));
    QTest::qWait(1500);
    QCOMPARE(nodeCount(map), std::size_t(0));
    window_->setFocus();

    struct Step {
      NodeType type;
      QString name;
      int edge;  ///< -1: automatic
    };
    const Step steps[] = {{NodeType::Corridor, "start", -1},
                          {NodeType::Door, "lab door", -1},
                          {NodeType::Room, "lab", int(EdgeType::OpenSpace)}};
    for (int i = 0; i < 3; ++i) {
      if (i > 0) driveForward(0.3);
      selectData(p->nodeTypeBox(), int(steps[i].type));
      selectData(p->edgeTypeBox(), steps[i].edge);
      p->nameEdit()->setText(steps[i].name);
      window_->setFocus();
      QTest::keyClick(window_.get(), Qt::Key_C);
      QCOMPARE(p->edgeTypeBox()->currentData().toInt(), -1);  // a choice is for one edge only
      QTRY_COMPARE_WITH_TIMEOUT(p->waypointList()->count(), i + 1, 30000);
      // The list may show the row before the label's status arrives: wait for both.
      QTRY_VERIFY2_WITH_TIMEOUT(p->resultLabel()->text().startsWith("Captured"),
                                qPrintable(p->resultLabel()->text()), 30000);
    }

    auto db = store::Database::open(db_, store::OpenMode::MustExist);
    const auto graph = store::MapRepository(db).graph(map);
    QCOMPARE(graph.nodes.size(), std::size_t(3));
    for (int i = 0; i < 3; ++i) {
      QCOMPARE(QString::fromStdString(graph.nodes[i].name), steps[i].name);
      QCOMPARE(graph.nodes[i].type, steps[i].type);
    }
    // Driven forward between the captures (odometry, m).
    QVERIFY(graph.nodes[1].pose.z - graph.nodes[0].pose.z > 0.1);
    QVERIFY(graph.nodes[2].pose.z - graph.nodes[1].pose.z > 0.1);
    QCOMPARE(graph.edges.size(), std::size_t(2));
    QCOMPARE(graph.edges[0].fromNode, graph.nodes[0].id);
    QCOMPARE(graph.edges[0].toNode, graph.nodes[1].id);
    QCOMPARE(graph.edges[0].type, EdgeType::Door);  // automatic: corridor -> door
    QCOMPARE(graph.edges[1].fromNode, graph.nodes[1].id);
    QCOMPARE(graph.edges[1].type, EdgeType::OpenSpace);  // chosen; automatic would be door
    store::ViewRepository views(db);
    for (const auto& n : graph.nodes) {
      const auto vs = views.viewsOfNode(n.id);
      QCOMPARE(vs.size(), std::size_t(2));
      for (const auto& v : vs) QVERIFY(v.features && v.features->count > 0);
    }
    // The list shows the rows: "id · type · name ← edge".
    QVERIFY(p->waypointList()->item(1)->text().contains("lab door"));
    QVERIFY(p->waypointList()->item(2)->text().contains("open space"));

    const QByteArray shot = qgetenv("VISNAV_TEACH_SCREENSHOT");
    if (!shot.isEmpty()) {
      bridge_->setTeachThresholds({});  // the default verdict: E_v of the corridor view is low
      QTRY_VERIFY_WITH_TIMEOUT(p->warningLabel()->text().contains("Weak waypoint"), 20000);
      QVERIFY(window_->grab().save(QString::fromLocal8Bit(shot), "PNG"));
    }
  }

  void editAndUndoTaughtWaypoint() {
    // The GUI acceptance continued: the three waypoints just taught by key presses are
    // in the map view without a manual reload; one is renamed there, the edit undone, and the
    // rows checked after each step.
    auto* map = window_->mapPanel();
    const std::int64_t mapId = panel()->teachingMap();
    QTRY_COMPARE_WITH_TIMEOUT(map->document().mapId(), mapId, 5000);
    QTRY_COMPARE_WITH_TIMEOUT(map->document().graph().nodes.size(), std::size_t(3), 10000);
    auto db = store::Database::open(db_, store::OpenMode::MustExist);
    const auto before = store::MapRepository(db).graph(mapId);
    const auto door = before.nodes[1].id;
    QCOMPARE(QString::fromStdString(before.nodes[1].name), QString("lab door"));
    auto nameOf = [&] {
      auto d = store::Database::open(db_, store::OpenMode::MustExist);
      for (const auto& n : store::MapRepository(d).nodes(mapId))
        if (n.id == door) return QString::fromStdString(n.name);
      return QString();
    };
    map->view()->selectNode(door);
    QCOMPARE(map->nameEdit()->text(), QString("lab door"));
    map->nameEdit()->setFocus();
    map->nameEdit()->setText("lab door A");  // typed Space would latch the e-stop, by design
    QTest::keyClick(map->nameEdit(), Qt::Key_Return);
    QCOMPARE(nameOf(), QString("lab door A"));  // persisted at once
    QVERIFY(map->undoAction()->isEnabled());
    map->undoAction()->trigger();
    QCOMPARE(nameOf(), QString("lab door"));
    map->redoAction()->trigger();
    QCOMPARE(nameOf(), QString("lab door A"));
    map->undoAction()->trigger();
    QCOMPARE(nameOf(), QString("lab door"));
    // Nothing else changed: same nodes, edges and types as taught.
    const auto after = store::MapRepository(db).graph(mapId);
    QCOMPARE(after.nodes.size(), before.nodes.size());
    QCOMPARE(after.edges.size(), before.edges.size());
    for (std::size_t i = 0; i < after.nodes.size(); ++i) {
      QCOMPARE(after.nodes[i].name, before.nodes[i].name);
      QCOMPARE(after.nodes[i].type, before.nodes[i].type);
    }
  }

  void weakWaypointNeedsSecondPress() {
    auto* p = panel();
    QVERIFY(p->teachingMap() > 0);
    const std::int64_t map = p->teachingMap();
    const std::size_t before = nodeCount(map);
    // The operator raises the feature threshold on the thresholds page: no view has 5000
    // features (the extractor keeps 1000), so the live verdict turns weak, naming the value.
    auto* page = p->thresholdsPage();
    page->minEntropyBox()->setValue(0.0);
    page->minSharedBox()->setValue(0);
    page->minFeaturesBox()->setValue(5000);
    QCOMPARE(settings_->value("teach/v1/minFeatures").toInt(), 5000);  // saved at once
    QTRY_VERIFY_WITH_TIMEOUT(p->warningLabel()->text().contains("Weak waypoint"), 10000);
    QVERIFY2(p->warningLabel()->text().contains("5000"), qPrintable(p->warningLabel()->text()));
    p->nameEdit()->setText("weak one");
    window_->setFocus();
    QTest::keyClick(window_.get(), Qt::Key_C);
    QVERIFY(p->awaitingConfirmation());
    QVERIFY(p->warningLabel()->text().contains("press C"));
    QTest::qWait(2000);
    QCOMPARE(nodeCount(map), before);  // nothing captured on the first press
    QTest::keyClick(window_.get(), Qt::Key_C);
    QVERIFY(!p->awaitingConfirmation());
    QTRY_COMPARE_WITH_TIMEOUT(nodeCount(map), before + 1, 30000);
    // Back to the defaults through the page; an unusable saved entry loads as its
    // default, the others as saved.
    page->setValue({});
    page->minFeaturesBox()->setValue(81);
    page->minFeaturesBox()->setValue(80);
    QCOMPARE(settings_->value("teach/v1/minShared").toInt(), 5);
    settings_->setValue("teach/v1/minEntropy", "lots");
    settings_->setValue("teach/v1/minFeatures", 120);
    const auto loaded = ui::TeachThresholdsPage::load(*settings_);
    QCOMPARE(loaded.minEntropy, 0.6);
    QCOMPARE(loaded.minFeatures, std::size_t(120));
    settings_->remove("teach/v1");
  }
};

QTEST_MAIN(TestTeachUi)
#include "test_teach_ui.moc"
