// Teach mode in the simulator (sim-osg plugin, rendered, lock-step): a scripted operator drives
// and captures waypoints; the rows (nodes, views with images and features, edges with the
// default and an edited type) are checked in the database. A view facing a textureless wall
// gives the weak-waypoint warnings; the same place facing the corridor does not.

#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "session.h"
#include "visnav/store/feature_codec.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/view_repository.h"
#include "visnav/teach/edge_rules.h"
#include "visnav/teach/teach_session.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace std::chrono_literals;
using store::EdgeType;
using store::NodeType;

namespace {

const std::string kWorld = visnav::build_paths::sourcePath("/resources/worlds/default.json");

/// A scripted operator: one step per engine cycle, in clock time, on the engine thread.
struct Script {
  engine::Engine* engine = nullptr;
  teach::TeachSession* teach = nullptr;
  int phase = 0;
  hardware::Time phaseStart{0};
  std::string failure;

  void next(const engine::CycleContext& c) {
    ++phase;
    phaseStart = c.now;
  }
  double inPhase(const engine::CycleContext& c) const {
    return hardware::toSeconds(c.now - phaseStart);
  }
  /// Hold a twist for `seconds` of clock time, then zero; true once done (and 0.5 s settled).
  bool drive(const engine::CycleContext& c, double v, double omega, double seconds) {
    const double t = inPhase(c);
    if (t < seconds) {
      engine->post(engine::TeleopTwist{{v, omega}});
      return false;
    }
    engine->post(engine::TeleopTwist{});
    return t >= seconds + 0.5;
  }
  /// True once `n` waypoints are captured; a refused capture ends the script.
  bool captured(std::size_t n) {
    const auto s = teach->status();
    if (s.lastCapture && !s.lastCapture->ok && failure.empty()) {
      failure = s.lastCapture->error;
      engine->post(engine::Shutdown{});
    }
    return s.captured.size() >= n && s.capturesPending == 0;
  }
};

struct Run {
  QTemporaryDir tmp;
  std::filesystem::path db;
  app::SimSession session;
  std::int64_t mapId = 0;

  explicit Run(const std::string& world = kWorld,
               std::function<store::Database(const std::filesystem::path&)> openTeach = {}) {
    db = std::filesystem::path(tmp.filePath("teach.db").toStdString());
    {
      auto conn = store::Database::open(db);
      mapId = store::MapRepository(conn).createMap("corridor");
    }
    app::SimSessionOptions o;
    o.world = world;
    o.seed = 3;
    o.realtime = false;         // lock-step
    o.engine.stopAfter = 200s;  // safety net; the scripts shut the engine down long before
    // Lock-step: a wall-clock deadline only measures the shared test machine's load (the teach
    // worker's SIFT competes with the renderer on 2 cores), not the simulated devices.
    o.engine.deviceDeadline = 5s;
    o.engine.cameraPeriod = 100ms;  // 10 Hz is plenty for teaching; a third of the rendering
    o.teachDatabase = db;
    o.openTeachDatabase = std::move(openTeach);
    session = app::openSimSession(o);
  }
  void runScript(std::function<void(const engine::CycleContext&)> step) {
    session.engine->addTask("operator", 0ns, std::move(step));
    session.engine->start();
    session.engine->waitUntilStopped();
    const auto t = session.engine->telemetry();
    qInfo("engine: %llu cycles, %.1f s clock, stop reason '%s'", (unsigned long long)t->cycle,
          hardware::toSeconds(t->time), t->stopReason.c_str());
  }
};

const teach::ViewQuality* viewOf(const teach::WaypointQuality& q, const std::string& camera) {
  for (const auto& v : q.views)
    if (v.camera == camera) return &v;
  return nullptr;
}

bool anyContains(const std::vector<std::string>& all, const std::string& part) {
  for (const auto& s : all)
    if (s.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

class TestTeach : public QObject {
  Q_OBJECT
 private slots:
  void teachingWritesWaypointRows() {
    Run run;
    auto& teach = *run.session.teach;
    Script s{run.session.engine.get(), &teach};
    std::uint64_t refusedId = 0;
    teach::TeachStatus published;
    run.runScript([&](const engine::CycleContext& c) {
      switch (s.phase) {
        case 0:  // not teaching yet: a capture is refused and writes nothing
          if (c.cycle < 3) return;
          refusedId = teach.requestCapture({NodeType::Corridor, "too early", {}});
          s.next(c);
          return;
        case 1:
          if (auto st = teach.status(); st.lastCapture && st.lastCapture->requestId == refusedId) {
            teach.startTeaching({run.mapId, "corridor", std::nullopt});
            teach.requestCapture({NodeType::Corridor, "corridor start", {}});
            s.next(c);
          }
          return;
        case 2:
          if (s.captured(1)) s.next(c);
          return;
        case 3:  // 0.3 m/s for 3 s up the corridor, then capture with the default edge type
          if (s.drive(c, 0.3, 0.0, 3.0)) {
            teach.requestCapture({NodeType::Corridor, "corridor 1 m", {}});
            s.next(c);
          }
          return;
        case 4:
          if (s.captured(2)) s.next(c);
          return;
        case 5:  // turn left ~90 deg; the operator edits the proposed edge type (open space ->
                 // door)
          if (s.drive(c, 0.0, 0.8, 1.9)) {
            teach.requestCapture({NodeType::Room, "office", EdgeType::Door});
            s.next(c);
          }
          return;
        case 6:
          if (s.captured(3)) s.next(c);
          return;
        case 7:  // one more cycle so the teach task publishes the final status
          if (auto p = c.products.get<teach::TeachStatus>(teach::kTeachProductKey)) published = *p;
          run.session.engine->post(engine::Shutdown{});
          s.next(c);
          return;
        default:
          return;
      }
    });
    QVERIFY2(s.failure.empty(), s.failure.c_str());
    QCOMPARE(s.phase, 8);

    const auto status = teach.status();
    QCOMPARE(status.captured.size(), std::size_t(3));
    QVERIFY(status.lastCapture && status.lastCapture->ok);
    QVERIFY(status.lastCapture->extractMs > 0.0);
    // The engine published the same status under products "teach".
    QCOMPARE(published.captured.size(), std::size_t(3));
    QCOMPARE(published.mapId, run.mapId);
    QCOMPARE(published.lastNodeId, status.captured.back().nodeId);

    auto db = store::Database::open(run.db, store::OpenMode::MustExist);
    store::MapRepository maps(db);
    const auto graph = maps.graph(run.mapId);
    QCOMPARE(graph.nodes.size(), std::size_t(3));  // "too early" wrote nothing
    const auto& a = graph.nodes[0];
    const auto& b = graph.nodes[1];
    const auto& r = graph.nodes[2];
    QCOMPARE(QString::fromStdString(a.name), QString("corridor start"));
    QCOMPARE(QString::fromStdString(r.name), QString("office"));
    QCOMPARE(a.type, NodeType::Corridor);
    QCOMPARE(b.type, NodeType::Corridor);
    QCOMPARE(r.type, NodeType::Room);
    // Odometry poses: 0.9 m up the corridor (z), then a quarter turn to the left.
    QVERIFY2(std::abs(b.pose.z - a.pose.z - 0.9) < 0.1, qPrintable(QString::number(b.pose.z)));
    QVERIFY(std::abs(b.pose.x - a.pose.x) < 0.05);
    QVERIFY2(std::abs(r.pose.theta - b.pose.theta - 1.52) < 0.25,
             qPrintable(QString::number(r.pose.theta)));

    QCOMPARE(graph.edges.size(), std::size_t(2));
    const auto& e1 = graph.edges[0];
    const auto& e2 = graph.edges[1];
    QCOMPARE(e1.fromNode, a.id);
    QCOMPARE(e1.toNode, b.id);
    QCOMPARE(e1.type, EdgeType::Corridor);  // default: corridor -> corridor
    QVERIFY(anyContains(e1.behaviours, "corridor_centering"));
    QCOMPARE(e2.fromNode, b.id);
    QCOMPARE(e2.toNode, r.id);
    QCOMPARE(e2.type, EdgeType::Door);  // edited; the default would be open space
    QCOMPARE(teach::defaultEdgeType(b.type, r.type), EdgeType::OpenSpace);
    QVERIFY(anyContains(e2.behaviours, "door_passing"));

    // The office faces the bare side wall: its capture reported the weak pan-tilt view, with the
    // feature count that is in the database.
    const auto& officeWarnings = status.captured[2].warnings;
    QVERIFY(anyContains(officeWarnings, "pantilt: "));
    QVERIFY(!anyContains(status.captured[0].warnings, "features (<"));

    store::ViewRepository views(db);
    for (const auto& node : graph.nodes) {
      const auto vs = views.viewsOfNode(node.id, store::WithImages::Yes);
      QCOMPARE(vs.size(), std::size_t(2));
      const auto& omni = vs[0].camera == store::CameraKind::Omni ? vs[0] : vs[1];
      const auto& mono = vs[0].camera == store::CameraKind::Omni ? vs[1] : vs[0];
      QCOMPARE(omni.camera, store::CameraKind::Omni);
      QCOMPARE(mono.camera, store::CameraKind::Mono);
      for (const auto& v : vs) {
        QCOMPARE(v.imageFormat, store::ImageFormat::Png);
        const cv::Mat image = cv::imdecode(
            cv::Mat(1, int(v.image.size()), CV_8U, const_cast<std::byte*>(v.image.data())),
            cv::IMREAD_UNCHANGED);
        QCOMPARE(image.cols, v.intrinsics.width);
        QCOMPARE(image.rows, v.intrinsics.height);
        QVERIFY(v.features.has_value());
        const auto f = store::toFeatureSet(*v.features);
        QCOMPARE(int(f.size()), v.features->count);
        if (v.camera == store::CameraKind::Omni)  // the omni view sees the whole corridor
          QVERIFY2(f.size() >= 80, qPrintable(QString("%1 features").arg(f.size())));
        QVERIFY(f.kind == vision::ExtractorKind::Sift);
      }
      QCOMPARE(omni.intrinsics.width, omni.intrinsics.height);  // the square omni image
      QCOMPARE(omni.intrinsics.distortion.size(), std::size_t(3));
      QVERIFY(std::abs(mono.pan) < 0.01 && std::abs(mono.tilt) < 0.01);
      QVERIFY(mono.intrinsics.fx > 100.0);
      const int monoCount = mono.features->count;
      const bool fewReported =
          anyContains(status.captured[std::size_t(&node - graph.nodes.data())].warnings,
                      "pantilt: " + std::to_string(monoCount) + " features (< 80)");
      QCOMPARE(fewReported, monoCount < 80);
    }
  }

  void fullDiskStopsTheRobotAndWritesNothing_data() {
    QTest::addColumn<bool>("full");
    QTest::newRow("disk full (max_page_count)") << true;
    QTest::newRow("control: writable") << false;
  }

  // The operator drives at 0.25 m/s and captures a waypoint the database cannot take: the
  // capture is reported with the database's name, nothing of it is written, the engine keeps
  // cycling, and the robot stops (a safe stop) although the operator keeps driving; it moves
  // again only after a Resume. Control: the same drive on a writable database stores the
  // waypoint and never stops.
  void fullDiskStopsTheRobotAndWritesNothing() {
    QFETCH(bool, full);
    std::function<store::Database(const std::filesystem::path&)> open;
    if (full)
      open = [](const std::filesystem::path& file) {
        auto db = store::Database::open(file);
        auto st = db.prepare("PRAGMA page_count");
        st.step();
        db.exec("PRAGMA max_page_count = " + std::to_string(st.columnInt64(0)));
        return db;
      };
    Run run(kWorld, open);
    auto& teach = *run.session.teach;
    Script s{run.session.engine.get(), &teach};
    std::uint64_t id = 0;
    std::optional<teach::CaptureOutcome> outcome;
    double zAtOutcome = 0, zAtResume = 0, zEnd = 0;
    std::uint64_t cycleAtOutcome = 0, cycleEnd = 0;
    std::string stopReason;  // before the Resume
    run.runScript([&](const engine::CycleContext& c) {
      const double z = c.odometry.pose.z;
      switch (s.phase) {
        case 0:
          if (c.cycle < 3) return;
          teach.startTeaching({run.mapId, "corridor", std::nullopt});
          s.next(c);
          return;
        case 1:  // drive; capture after 1 s; keep driving 2 s past the outcome
          run.session.engine->post(engine::TeleopTwist{{0.25, 0.0}});
          if (!id && s.inPhase(c) >= 1.0) id = teach.requestCapture({NodeType::Corridor, "a", {}});
          if (!outcome)
            if (auto st = teach.status(); st.lastCapture && st.lastCapture->requestId == id) {
              outcome = st.lastCapture;
              zAtOutcome = z;
              cycleAtOutcome = c.cycle;
              s.next(c);
            }
          if (s.inPhase(c) > 60.0) {
            s.failure = "no capture outcome in 60 s";
            run.session.engine->post(engine::Shutdown{});
          }
          return;
        case 2:
          run.session.engine->post(engine::TeleopTwist{{0.25, 0.0}});
          if (s.inPhase(c) >= 2.0) {
            zAtResume = z;
            stopReason = run.session.engine->telemetry()->stopReason;
            run.session.engine->post(engine::Resume{});  // the operator has seen the message
            s.next(c);
          }
          return;
        case 3:  // after the resume the operator's (fresh) commands move it again
          run.session.engine->post(engine::TeleopTwist{{0.25, 0.0}});
          if (s.inPhase(c) >= 1.0) {
            zEnd = z;
            cycleEnd = c.cycle;
            run.session.engine->post(engine::Shutdown{});
            s.next(c);
          }
          return;
        default:
          return;
      }
    });
    QVERIFY2(s.failure.empty(), s.failure.c_str());
    QVERIFY(outcome);
    const double driftAfter = zAtResume - zAtOutcome, afterResume = zEnd - zAtResume;
    qInfo(
        "%s: capture '%s'; moved %.3f m in the 2 s after it, %.3f m in 1 s after Resume; "
        "%llu cycles after it; stop reason '%s'",
        full ? "full" : "writable", outcome->ok ? "stored" : outcome->error.c_str(), driftAfter,
        afterResume, (unsigned long long)(cycleEnd - cycleAtOutcome), stopReason.c_str());
    QVERIFY(cycleEnd - cycleAtOutcome >= 60);  // the engine kept its loop (30 Hz, 3 s)
    auto db = store::Database::open(run.db, store::OpenMode::MustExist);
    const auto graph = store::MapRepository(db).graph(run.mapId);
    auto integrity = db.prepare("PRAGMA integrity_check");
    QVERIFY(integrity.step());
    QCOMPARE(QString::fromStdString(integrity.columnText(0)), QString("ok"));
    if (full) {
      QVERIFY(!outcome->ok);
      QVERIFY(outcome->status == store::CaptureStatus::DiskFull);
      QVERIFY2(outcome->error.find("disk full") != std::string::npos, outcome->error.c_str());
      QCOMPARE(graph.nodes.size(), std::size_t(0));  // nothing of the waypoint
      // The stop names what happened and the file; the robot stood while the operator drove.
      QVERIFY2(stopReason.find("waypoint not stored: disk full") != std::string::npos &&
                   stopReason.find(run.db.filename().string()) != std::string::npos,
               stopReason.c_str());
      // Stopped from the next cycle on (the fault is posted in the cycle the outcome is seen);
      // the simulated base coasts a few centimetres.
      QVERIFY2(driftAfter < 0.05, qPrintable(QString::number(driftAfter)));
      QVERIFY2(afterResume > 0.1, qPrintable(QString::number(afterResume)));
    } else {
      QVERIFY2(outcome->ok, outcome->error.c_str());
      QCOMPARE(graph.nodes.size(), std::size_t(1));
      QVERIFY2(stopReason.empty(), stopReason.c_str());
      QVERIFY2(driftAfter > 0.4, qPrintable(QString::number(driftAfter)));  // 0.25 m/s x 2 s
    }
  }

  void textureLessWallGivesWarnings() {
    Run run;
    auto& teach = *run.session.teach;
    Script s{run.session.engine.get(), &teach};
    teach::TeachStatus facingCorridor, facingWall;
    hardware::Time turned{0};
    teach.startTeaching({run.mapId, "corridor", std::nullopt});
    run.runScript([&](const engine::CycleContext& c) {
      const auto st = teach.status();
      switch (s.phase) {
        case 0:
          if (c.cycle < 3) return;
          teach.requestCapture({NodeType::Corridor, "here", {}});
          s.next(c);
          return;
        case 1:  // the live quality after the capture compares with "here"
          if (s.captured(1) && st.live && st.live->views.size() == 2 &&
              viewOf(*st.live, "pantilt")->sharedWithPrevious) {
            facingCorridor = st;
            s.next(c);
          }
          return;
        case 2:  // turn on the spot to face the bare wall behind the start
          if (s.drive(c, 0.0, 1.0, M_PI)) {
            turned = c.now;
            s.next(c);
          }
          return;
        case 3:
          if (st.live && st.liveTime >= turned) {
            facingWall = st;
            run.session.engine->post(engine::Shutdown{});
            s.next(c);
          }
          return;
        default:
          return;
      }
    });
    QVERIFY2(s.failure.empty(), s.failure.c_str());
    QCOMPARE(s.phase, 4);

    // Facing the corridor: a rich pan-tilt view sharing many features with the waypoint just taken.
    const auto* good = viewOf(*facingCorridor.live, "pantilt");
    QVERIFY(good);
    qInfo("facing the corridor: pantilt %zu features, E_u %.2f, E_v %.2f, shared %zu",
          good->criteria.count, good->criteria.entropyU, good->criteria.entropyV,
          *good->sharedWithPrevious);
    QVERIFY(good->criteria.count >= 80);
    QVERIFY(*good->sharedWithPrevious >= 5);
    QVERIFY(!anyContains(good->warnings, "features (<"));
    QVERIFY(!anyContains(good->warnings, "shared with the previous"));

    // Facing the textureless wall: too few features, nothing shared; the warnings say so.
    const auto* weak = viewOf(*facingWall.live, "pantilt");
    QVERIFY(weak);
    qInfo("facing the wall: pantilt %zu features, E_u %.2f, E_v %.2f, shared %zu",
          weak->criteria.count, weak->criteria.entropyU, weak->criteria.entropyV,
          *weak->sharedWithPrevious);
    QVERIFY(weak->criteria.count < 80);
    QVERIFY(*weak->sharedWithPrevious < 5);
    QVERIFY(anyContains(weak->warnings, "features (< 80)"));
    QVERIFY(anyContains(weak->warnings, "shared with the previous waypoint (< 5)"));
    QVERIFY(anyContains(facingWall.warnings, "pantilt: "));
    QVERIFY(facingWall.live->weak());
    // The omni camera still sees the room around it.
    const auto* omni = viewOf(*facingWall.live, "omni");
    QVERIFY(omni && omni->criteria.count >= 80 && *omni->sharedWithPrevious >= 5);
  }

  // A lock-step driver waits for its capture with awaitCapture: not at all while the request
  // still waits for a cycle (the wait would hold that very cycle), and in the next cycle until
  // the worker has extracted and committed, so no simulated time passes meanwhile and the
  // waypoint carries the odometry of the cycle that took it.
  void awaitCaptureHoldsTheClockForTheWorker() {
    Run run;
    auto& teach = *run.session.teach;
    std::uint64_t id = 0;
    double immediateMs = -1.0, heldMs = -1.0;
    std::optional<teach::CaptureOutcome> outcome;
    hardware::Time requested{0}, finished{0}, after{0};
    store::OdometryPose takenAt;
    teach.startTeaching({run.mapId, "corridor", std::nullopt});
    int phase = 0;
    run.runScript([&](const engine::CycleContext& c) {
      if (phase == 0 && c.cycle >= 3) {
        id = teach.requestCapture({NodeType::Corridor, "here", {}});
        const auto t0 = std::chrono::steady_clock::now();
        const auto none = teach.awaitCapture(id, 5s);  // still queued: returns at once
        immediateMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        QVERIFY(!none);
        requested = c.now;
        phase = 1;
      } else if (phase == 1) {
        takenAt = {c.odometry.pose.x, c.odometry.pose.z, c.odometry.pose.theta};
        const auto t0 = std::chrono::steady_clock::now();
        outcome = teach.awaitCapture(id, 30s);
        heldMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                     .count();
        finished = c.now;
        phase = 2;
      } else if (phase == 2) {
        after = c.now;
        run.session.engine->post(engine::Shutdown{});
        phase = 3;
      }
    });
    qInfo("awaitCapture: %.2f ms while queued, %.1f ms held for the worker", immediateMs, heldMs);
    QCOMPARE(phase, 3);
    QVERIFY2(immediateMs >= 0.0 && immediateMs < 50.0, qPrintable(QString::number(immediateMs)));
    QVERIFY(outcome.has_value());
    QVERIFY2(outcome->ok, outcome->error.c_str());
    QCOMPARE(outcome->requestId, id);
    QVERIFY(outcome->extractMs > 0.0);  // the worker really ran while the cycle waited
    QVERIFY(heldMs >= outcome->extractMs);
    // One cycle from request to outcome, one more to the next cycle: the clock did not run on.
    const auto period = run.session.engine->config().period;
    QCOMPARE((finished - requested).count(), period.count());
    QCOMPARE((after - finished).count(), period.count());
    // The node is stored with the odometry of the cycle that took the request.
    auto db = store::Database::open(run.db);
    const auto graph = store::MapRepository(db).graph(run.mapId);
    QCOMPARE(graph.nodes.size(), std::size_t(1));
    QCOMPARE(graph.nodes[0].pose.x, takenAt.x);
    QCOMPARE(graph.nodes[0].pose.z, takenAt.z);
    QCOMPARE(graph.nodes[0].pose.theta, takenAt.theta);
  }
};

QTEST_GUILESS_MAIN(TestTeach)
#include "test_teach.moc"
