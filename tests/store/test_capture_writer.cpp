// core/store CaptureWriter: whole waypoints committed quickly from raw pixels or PNG bytes, a
// full queue refusing at once, failures (invalid, disk full, read-only) writing nothing, and
// crash safety under SIGKILL of a teaching child process. Run from test_map_store's main.

#include <signal.h>
#include <sys/wait.h>

#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <memory>
#include <set>
#include <thread>

#include "map_fixtures.h"

using namespace visnav::store;
using fixtures::Counts;
using fixtures::median;
using fixtures::rows;
using fixtures::storeErrorOf;
namespace fs = std::filesystem;

namespace {
// In a sanitizer tree (cmake/VisNavSanitize.cmake) the instrumentation makes a commit several
// times slower: the commit-time target is a performance check and is reported but not asserted
// there, and the teaching child is given proportionally longer before its SIGKILL so it still
// commits waypoints to check. Every functional check runs in every tree (docs/safety.md).
#ifdef VISNAV_SANITIZER_TREE
constexpr bool kSanitizerTree = true;
#else
constexpr bool kSanitizerTree = false;
#endif
constexpr int kSlowdown = kSanitizerTree ? 4 : 1;
}  // namespace

class TestCaptureWriter : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir tmp_;
  QString file(const QString& name) const { return tmp_.filePath(name); }
  static fs::path p(const QString& f) { return fs::path(f.toStdString()); }

 private slots:
  void initTestCase() { QVERIFY(tmp_.isValid()); }

  void captureWriterCommitsWholeWaypointsQuickly() {
    const QString path = file("capture.db");
    std::int64_t map = 0;
    {
      auto db = Database::open(p(path));
      map = MapRepository(db).createMap("taught");
    }
    auto reader = Database::open(p(path), OpenMode::MustExist);  // the UI's connection
    CaptureWriter writer(Database::open(p(path), OpenMode::MustExist));

    // Raw pixels: encoded to PNG on the writer thread.
    WaypointCapture raw = fixtures::waypoint(map, 0, {}, {}, 500, 128, false);
    raw.views[0].image = fixtures::texturedImage(640, 640, 1);
    raw.views[1].image = fixtures::texturedImage(640, 480, 2);
    const CaptureResult first = writer.submit(std::move(raw)).get();
    QVERIFY2(first.ok(), first.error.c_str());
    QCOMPARE(first.viewIds.size(), std::size_t(2));
    ViewRepository views(reader);
    const auto omni = views.image(first.viewIds[0]);
    const auto mono = views.image(first.viewIds[1]);
    const auto be32 = [](const std::vector<std::byte>& b, int at) {
      return (std::to_integer<int>(b[at]) << 24) | (std::to_integer<int>(b[at + 1]) << 16) |
             (std::to_integer<int>(b[at + 2]) << 8) | std::to_integer<int>(b[at + 3]);
    };
    QCOMPARE(be32(mono, 16), 640);  // PNG IHDR width, height
    QCOMPARE(be32(mono, 20), 480);
    qInfo("PNG encoding on the writer thread: %.1f ms for both views; omni %zu KB, mono %zu KB",
          first.encodeMs, omni.size() / 1024, mono.size() / 1024);

    // A realistic waypoint: both images as PNG bytes, 500 features x 128 bytes per view.
    std::vector<double> commit, latency;
    std::vector<std::int64_t> ids{first.nodeId};
    for (int i = 1; i <= 15; ++i) {
      auto c = fixtures::waypoint(map, i, {ImageFormat::Png, omni}, {ImageFormat::Png, mono});
      const auto t0 = std::chrono::steady_clock::now();
      auto future = writer.submit(std::move(c));
      const double submitMs =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      QVERIFY2(submitMs < 50, "submit() waited");
      const CaptureResult r = future.get();
      QVERIFY2(r.ok(), r.error.c_str());
      latency.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      commit.push_back(r.commitMs);
      ids.push_back(r.nodeId);
    }
    qInfo(
        "capture commit: median %.2f ms (submit -> resolved %.2f ms), %zu KB of images per "
        "waypoint",
        median(commit), median(latency), (omni.size() + mono.size()) / 1024);
    if (kSanitizerTree)
      qInfo("sanitizer tree: the commit-time target (median < 100 ms) is not asserted");
    else
      QVERIFY2(median(commit) < 100, "capture commit far above the 20 ms target");

    // Rows: 16 nodes, 32 views with features, 15 edges chaining them in order.
    QCOMPARE(rows(reader, "nodes"), 16);
    QCOMPARE(rows(reader, "views"), 32);
    QCOMPARE(rows(reader, "features"), 32);
    const auto g = MapRepository(reader).graph(map);
    QCOMPARE(g.edges.size(), std::size_t(15));
    for (std::size_t i = 0; i < g.edges.size(); ++i) {
      QCOMPARE(g.edges[i].fromNode, ids[i]);
      QCOMPARE(g.edges[i].toNode, ids[i + 1]);
    }
  }

  void fullQueueRefusesAtOnce() {
    const QString path = file("queue.db");
    std::int64_t map = 0;
    {
      auto db = Database::open(p(path));
      map = MapRepository(db).createMap("q");
    }
    CaptureWriter writer(Database::open(p(path), OpenMode::MustExist), 1);
    // The captures are made first and submitted back to back: made inside the loop, under
    // ASan each image took about as long as the writer needs for one, the queue drained between
    // submits and nothing was refused (a CI rehearsal failed so).
    std::vector<WaypointCapture> captures;
    for (int i = 0; i < 8; ++i) {
      captures.push_back(fixtures::waypoint(map, i, {}, {}, 100, 32, false));
      captures.back().views[0].image =
          fixtures::texturedImage(640, 640, static_cast<std::uint32_t>(i));
    }
    std::vector<std::future<CaptureResult>> futures;
    int refusedAtOnce = 0;
    for (auto& c : captures) {
      auto f = writer.submit(std::move(c));
      if (f.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        const auto r = f.get();
        QCOMPARE(r.status, CaptureStatus::QueueFull);
        QVERIFY(QString::fromStdString(r.error).contains("capture it again"));
        ++refusedAtOnce;
      } else {
        futures.push_back(std::move(f));
      }
    }
    QVERIFY(refusedAtOnce > 0);
    for (auto& f : futures) QVERIFY(f.get().ok());
    writer.stop();
    QCOMPARE(writer.submit(fixtures::waypoint(map, 9, {}, {})).get().status,
             CaptureStatus::WriterStopped);
  }

  void failedCapturesWriteNothing() {
    const QString path = file("failing.db");
    std::int64_t map = 0;
    {
      auto db = Database::open(p(path));
      map = fixtures::buildMap(db, "f");
    }
    auto reader = Database::open(p(path), OpenMode::MustExist);
    const Counts before = Counts::of(reader);
    const auto big = [&](int i) {
      return fixtures::waypoint(map, i, fixtures::fakePng(300'000, 1),
                                fixtures::fakePng(200'000, 2));
    };
    {
      CaptureWriter writer(Database::open(p(path), OpenMode::MustExist));
      auto bad = big(1);
      bad.views[1].features->keypoints.resize(10);
      auto r = writer.submit(std::move(bad)).get();
      QCOMPARE(r.status, CaptureStatus::InvalidCapture);
      QVERIFY2(QString::fromStdString(r.error).contains("view 2: features: keypoints"),
               r.error.c_str());
      r = writer.submit(big(2)).get();  // no previous capture for its edge
      QCOMPARE(r.status, CaptureStatus::InvalidCapture);
      auto unknownMap = big(3);
      unknownMap.mapId = 4242;
      unknownMap.edgeFromPrevious.reset();
      QCOMPARE(writer.submit(std::move(unknownMap)).get().status, CaptureStatus::InvalidCapture);
    }
    {
      // Disk full: the connection may not grow the file by more than 10 pages.
      auto db = Database::open(p(path), OpenMode::MustExist);
      const auto pages = rows(db, "pragma_page_count");
      db.exec("PRAGMA max_page_count = " + std::to_string(pages + 10));
      CaptureWriter writer(std::move(db));
      auto c = big(4);
      c.edgeFromPrevious.reset();
      const auto r = writer.submit(std::move(c)).get();
      QCOMPARE(r.status, CaptureStatus::DiskFull);
      QVERIFY2(QString::fromStdString(r.error).contains("is full") &&
                   QString::fromStdString(r.error).contains("failing.db"),
               r.error.c_str());
    }
    {
      // Read-only database (here: the connection may not write).
      auto db = Database::open(p(path), OpenMode::MustExist);
      db.exec("PRAGMA query_only = 1");
      CaptureWriter writer(std::move(db));
      auto c = big(5);
      c.edgeFromPrevious.reset();
      const auto r = writer.submit(std::move(c)).get();
      QCOMPARE(r.status, CaptureStatus::ReadOnly);
      QVERIFY2(QString::fromStdString(r.error).contains("cannot be written"), r.error.c_str());
    }
    QVERIFY(Counts::of(reader) == before);
    QCOMPARE(rows(reader, "pragma_integrity_check WHERE integrity_check <> 'ok'"), 0);
  }

  void crashSafetyUnderSigkill() {
    const QString path = file("crash.db");
    std::int64_t map = 0;
    {
      auto db = Database::open(p(path));
      map = MapRepository(db).createMap("crash");
    }
    std::mt19937 rng(2024);
    std::set<std::int64_t> returned;
    for (int kill = 0; kill < 4; ++kill) {
      int fds[2];
      QCOMPARE(::pipe(fds), 0);
      const pid_t child = ::fork();
      QVERIFY(child >= 0);
      if (child == 0) {
        ::close(fds[0]);
        fixtures::teachUntilKilled(path.toStdString(), map, fds[1], rng());
      }
      ::close(fds[1]);
      std::this_thread::sleep_for(std::chrono::milliseconds((150 + rng() % 350) * kSlowdown));
      ::kill(child, SIGKILL);
      int status = 0;
      ::waitpid(child, &status, 0);
      QVERIFY2(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL, "the child ended on its own");
      std::int64_t id = 0;
      while (::read(fds[0], &id, sizeof id) == sizeof id) returned.insert(id);
      ::close(fds[0]);

      auto db = Database::open(p(path), OpenMode::MustExist);  // quick_check at open
      QCOMPARE(rows(db, "pragma_integrity_check WHERE integrity_check <> 'ok'"), 0);
      for (const auto n : returned) {
        const auto views = ViewRepository(db).viewsOfNode(n);  // blobs checked
        QVERIFY2(views.size() == 2 && views[0].features && views[1].features,
                 qPrintable(QString("returned waypoint %1 is not complete").arg(n)));
      }
      const auto partial =
          rows(db,
               "nodes n WHERE (SELECT count(*) FROM views v JOIN features f ON f.view_id = v.id "
               "WHERE v.node_id = n.id) <> 2");
      QCOMPARE(partial, 0);
    }
    QVERIFY2(returned.size() >= 4, "the child committed too few waypoints to test anything");
    qInfo("crash safety: 4 SIGKILLs, %zu waypoints returned, all present, none partial",
          returned.size());
  }
};

std::unique_ptr<QObject> makeCaptureWriterTests() {
  return std::make_unique<TestCaptureWriter>();
}

#include "test_capture_writer.moc"
