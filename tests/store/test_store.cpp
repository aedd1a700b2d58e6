// core/store: opening, refusing foreign/newer/corrupt files unmodified, migrations with backup,
// the event log and the default database location.

#include <sqlite3.h>

#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <functional>
#include <optional>

#include "visnav/store/database.h"

using namespace visnav::store;
namespace fs = std::filesystem;

namespace {

/// The message of the StoreError `f` throws, or an empty string if it throws none.
QString storeErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const StoreError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

/// Run SQL on a file with the raw C API (to build foreign, newer or damaged files).
void rawExec(const QString& file, const char* sql) {
  sqlite3* db = nullptr;
  QCOMPARE(sqlite3_open(file.toUtf8().constData(), &db), SQLITE_OK);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &error);
  const QByteArray message = error ? error : "";
  sqlite3_free(error);
  QCOMPARE(sqlite3_close(db), SQLITE_OK);
  QVERIFY2(rc == SQLITE_OK, message.constData());
}

/// First column of the first row of `sql`, read without modifying the file (immutable=1).
std::int64_t rawQueryInt(const QString& file, const char* sql) {
  sqlite3* db = nullptr;
  const QByteArray uri = "file://" + QFile::encodeName(file) + "?mode=ro&immutable=1";
  std::int64_t value = -1;
  if (sqlite3_open_v2(uri.constData(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr) ==
      SQLITE_OK) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) == SQLITE_OK &&
        sqlite3_step(st) == SQLITE_ROW)
      value = sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return value;
}

/// Contents, mtime and the folder's listing, to prove a refused file was not touched.
struct Snapshot {
  QByteArray bytes;
  fs::file_time_type mtime;
  QStringList folder;

  static Snapshot of(const QString& file) {
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return {f.readAll(), fs::last_write_time(fs::path(file.toStdString())),
            QFileInfo(file).dir().entryList(QDir::Files | QDir::Hidden, QDir::Name)};
  }
  bool operator==(const Snapshot&) const = default;
};

QString schemaOf(const Database& db) {
  auto st = db.prepare(
      "SELECT type || ' ' || name || ': ' || ifnull(sql, '') FROM sqlite_master "
      "ORDER BY name");
  QStringList lines;
  while (st.step()) lines << QString::fromStdString(st.columnText(0));
  return lines.join('\n');
}

std::string pragmaText(const Database& db, const char* pragma) {
  auto st = db.prepare(pragma);
  return st.step() ? st.columnText(0) : std::string();
}

/// Schema 1 of this build alone: the migration tests below run on top of it.
std::vector<Migration> schemaV1() {
  auto steps = schemaMigrations();
  steps.resize(1);
  return steps;
}

std::vector<Migration> withSteps(std::vector<Migration> extra) {
  auto steps = schemaV1();
  for (auto& m : extra) steps.push_back(std::move(m));
  return steps;
}

/// Restores one environment variable when it goes out of scope.
class EnvGuard {
 public:
  explicit EnvGuard(const char* name) : name_(name) {
    if (qEnvironmentVariableIsSet(name)) value_ = qgetenv(name);
  }
  ~EnvGuard() {
    if (value_)
      qputenv(name_, *value_);
    else
      qunsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<QByteArray> value_;
};

}  // namespace

class TestStore : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir tmp_;
  QString file(const QString& name) const { return tmp_.filePath(name); }
  static fs::path p(const QString& file) { return fs::path(file.toStdString()); }

  /// Check that opening `path` is refused with a message naming it, and leaves it untouched.
  QString refusedUnmodified(const QString& path, OpenMode mode = OpenMode::CreateIfMissing) {
    const Snapshot before = Snapshot::of(path);
    const QString message = storeErrorOf([&] { Database::open(p(path), mode); });
    [&] {
      QVERIFY2(!message.isEmpty(), "open() did not refuse the file");
      QVERIFY2(message.contains(QFileInfo(path).fileName()), qPrintable(message));
      QVERIFY(!QFile::exists(path + "-wal"));
      QVERIFY(!QFile::exists(path + "-shm"));
      QVERIFY(!QFile::exists(path + "-journal"));
      QVERIFY2(Snapshot::of(path) == before, "the refused file or its folder changed");
    }();
    return message;
  }

 private slots:
  void initTestCase() { QVERIFY(tmp_.isValid()); }

  void newDatabaseHasWalFullIdsAndMeta() {
    const QString path = file("new/sub/dir/visnav.db");  // folders are created
    auto db = Database::open(p(path));
    QVERIFY(db.path().is_absolute());
    QCOMPARE(QString::fromStdString(db.path().string()), QFileInfo(path).absoluteFilePath());
    QCOMPARE(pragmaText(db, "PRAGMA journal_mode"), std::string("wal"));
    QCOMPARE(pragmaText(db, "PRAGMA synchronous"), std::string("2"));  // FULL
    QCOMPARE(pragmaText(db, "PRAGMA foreign_keys"), std::string("1"));
    QCOMPARE(std::stoll(pragmaText(db, "PRAGMA application_id")),
             static_cast<long long>(Database::kApplicationId));
    QCOMPARE(Database::kApplicationId, 0x56534E56);  // 'VSNV'
    QCOMPARE(db.schemaVersion(), currentSchemaVersion());
    QCOMPARE(currentSchemaVersion(), 7);
    QVERIFY(db.meta("created_by").value_or("").starts_with("VisNav "));
    const QString createdAt = QString::fromStdString(db.meta("created_at").value_or(""));
    QVERIFY2(QRegularExpression(R"(^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z$)")
                 .match(createdAt)
                 .hasMatch(),
             qPrintable(createdAt));
    QVERIFY(!db.meta("no such key"));
    db.setMeta("k", "v1");
    db.setMeta("k", "v2");
    QCOMPARE(db.meta("k").value_or(""), std::string("v2"));
  }

  void emptyFileBecomesDatabase() {
    const QString path = file("empty.db");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.close();
    QVERIFY(!storeErrorOf([&] { Database::open(p(path), OpenMode::MustExist); }).isEmpty());
    QCOMPARE(Database::open(p(path)).schemaVersion(), currentSchemaVersion());
  }

  void mustExistRefusesMissingFile() {
    const QString path = file("missing/none.db");
    const QString message = storeErrorOf([&] { Database::open(p(path), OpenMode::MustExist); });
    QVERIFY2(message.contains("none.db") && message.contains("does not exist"),
             qPrintable(message));
    QVERIFY(!QFile::exists(path));
    QVERIFY(!QDir(file("missing")).exists());
  }

  void reopenKeepsEvents() {
    const QString path = file("events.db");
    {
      auto db = Database::open(p(path));
      QCOMPARE(db.appendEvent(1'000, EventLevel::Info, "engine", "started"), 1);
      db.appendEvent(2'000, EventLevel::Warning, "plugin:sim-osg", "slow frame");
      db.appendEvent(3'000, EventLevel::Fault, "engine", "e-stop");
    }
    QVERIFY(!QFile::exists(path + "-wal"));  // checkpointed and removed on close
    auto db = Database::open(p(path), OpenMode::MustExist);
    const auto all = db.events(100);
    QCOMPARE(all.size(), std::size_t(3));
    QCOMPARE(all[0].timeNs, 1'000);
    QCOMPARE(all[0].message, std::string("started"));
    QCOMPARE(all[1].level, EventLevel::Warning);
    QCOMPARE(all[1].source, std::string("plugin:sim-osg"));
    QCOMPARE(all[2].level, EventLevel::Fault);
    const auto last2 = db.events(2);  // the latest two, oldest first
    QCOMPARE(last2.size(), std::size_t(2));
    QCOMPARE(last2[0].id, 2);
    QCOMPARE(last2[1].id, 3);
    QVERIFY(db.events(0).empty());
    // The CHECK constraint holds for SQL written by hand too.
    QVERIFY(!storeErrorOf([&] {
               db.exec(
                   "INSERT INTO events(time_ns, level, source, message) "
                   "VALUES (1, 'bogus', 's', 'm')");
             }).isEmpty());
    QCOMPARE(db.events(100).size(), std::size_t(3));
  }

  void twoConnectionsShareTheFile() {
    const QString path = file("shared.db");
    auto writer = Database::open(p(path));
    auto reader = Database::open(p(path), OpenMode::MustExist);  // -wal exists: probe reads it
    writer.appendEvent(5, EventLevel::Info, "engine", "hello");
    const auto seen = reader.events(10);
    QCOMPARE(seen.size(), std::size_t(1));
    QCOMPARE(seen[0].message, std::string("hello"));
  }

  void foreignSqliteFileIsRefusedUnmodified() {
    const QString path = file("foreign.db");
    rawExec(path,
            "PRAGMA journal_mode = WAL; PRAGMA application_id = 305419896;"
            "CREATE TABLE songs(title TEXT); INSERT INTO songs VALUES ('a'), ('b');");
    QVERIFY(!QFile::exists(path + "-wal"));
    QString message = refusedUnmodified(path);
    QVERIFY2(message.contains("another application") && message.contains("0x12345678"),
             qPrintable(message));
    refusedUnmodified(path, OpenMode::MustExist);
    QCOMPARE(rawQueryInt(path, "SELECT count(*) FROM songs"), 2);

    // No application_id at all but content (the sqlite3 shell's default) is not ours either.
    const QString plain = file("plain.db");
    rawExec(plain, "CREATE TABLE t(x); INSERT INTO t VALUES (1);");
    message = refusedUnmodified(plain);
    QVERIFY2(message.contains("another application"), qPrintable(message));
  }

  void nonSqliteFilesAreRefusedUnmodified_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::newRow("text") << QByteArray("mission: go to the kitchen\nspeed: 0.3\n");
    QByteArray random(64 * 1024, '\0');
    QRandomGenerator rng(42);
    for (char& c : random) c = static_cast<char>(rng.bounded(256));
    QTest::newRow("random bytes") << random;
    QTest::newRow("short") << QByteArray("SQLite");
    QByteArray fakeHeader = QByteArray("SQLite format 3", 16) + random;
    QTest::newRow("SQLite magic, garbage after") << fakeHeader;
  }
  void nonSqliteFilesAreRefusedUnmodified() {
    QFETCH(QByteArray, content);
    const QString path = file("not-a-db-" + QString::number(qHash(content)) + ".db");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
    f.close();
    const QString message = refusedUnmodified(path);
    QVERIFY2(message.contains("not a VisNav database") || message.contains("damaged"),
             qPrintable(message));
  }

  void newerDatabaseIsRefusedUnmodified() {
    const QString path = file("newer.db");
    Database::open(p(path)).appendEvent(1, EventLevel::Info, "engine", "from the future");
    rawExec(path, "PRAGMA user_version = 8");
    QVERIFY(!QFile::exists(path + "-wal"));
    const QString message = refusedUnmodified(path);
    QVERIFY2(message.contains("newer VisNav") && message.contains("schema 8") &&
                 message.contains(QString("knows %1").arg(currentSchemaVersion())) &&
                 message.contains("upgrade", Qt::CaseInsensitive),
             qPrintable(message));
    QCOMPARE(rawQueryInt(path, "PRAGMA user_version"), 8);
  }

  void corruptDatabaseIsRefused() {
    const QString path = file("corrupt.db");
    {
      auto db = Database::open(p(path));
      auto tx = db.beginTransaction();
      for (int i = 0; i < 2000; ++i)
        db.appendEvent(i, EventLevel::Info, "engine", std::string(100, 'a' + i % 26));
      tx.commit();
    }
    const auto pageSize = rawQueryInt(path, "PRAGMA page_size");
    const auto root = rawQueryInt(path, "SELECT rootpage FROM sqlite_master WHERE name='events'");
    QVERIFY(pageSize > 0 && root > 1);
    QVERIFY(rawQueryInt(path, "PRAGMA page_count") > root + 10);
    {
      // Overwrite the second half of the events table's root (interior) page: child pointers.
      QFile f(path);
      QVERIFY(f.open(QIODevice::ReadWrite));
      QVERIFY(f.seek((root - 1) * pageSize + pageSize / 2));
      f.write(QByteArray(static_cast<int>(pageSize / 2), '\xff'));
    }
    const QString message = refusedUnmodified(path);
    QVERIFY2(message.contains("damaged") && message.contains("backup"), qPrintable(message));
  }

  void migrationBacksUpThenMigrates() {
    const QString path = file("old.db");
    {
      auto db = Database::open(p(path), OpenMode::CreateIfMissing, schemaV1());
      db.appendEvent(7, EventLevel::Info, "engine", "before the upgrade");
    }
    const auto steps = withSteps({
        {2, "extra table", "CREATE TABLE extra(id INTEGER PRIMARY KEY, note TEXT NOT NULL);"},
        {3, "event tags", "ALTER TABLE events ADD COLUMN tag TEXT; UPDATE events SET tag = 'x';"},
        {4, "notes", "CREATE TABLE notes(id INTEGER PRIMARY KEY);"},
        {5, "tags", "CREATE TABLE tags(id INTEGER PRIMARY KEY);"},
        {6, "labels", "CREATE TABLE labels(id INTEGER PRIMARY KEY);"},
        {7, "marks", "CREATE TABLE marks(id INTEGER PRIMARY KEY);"},
        {8, "flags", "CREATE TABLE flags(id INTEGER PRIMARY KEY);"},
    });
    QString migratedSchema;
    {
      auto db = Database::open(p(path), OpenMode::MustExist, steps);
      QCOMPARE(db.schemaVersion(), 8);
      QCOMPARE(db.events(10).size(), std::size_t(1));
      auto st = db.prepare("SELECT tag FROM events");
      QVERIFY(st.step());
      QCOMPARE(st.columnText(0), std::string("x"));
      db.exec("INSERT INTO extra(note) VALUES ('new')");
      QCOMPARE(pragmaText(db, "PRAGMA foreign_keys"), std::string("1"));
      migratedSchema = schemaOf(db);
    }
    const QString backup = path + ".v1.bak";
    QVERIFY(QFile::exists(backup));
    QVERIFY(!QFile::exists(backup + ".tmp"));
    QCOMPARE(rawQueryInt(backup, "PRAGMA user_version"), 1);
    QCOMPARE(rawQueryInt(backup, "PRAGMA application_id"), Database::kApplicationId);
    QCOMPARE(rawQueryInt(backup, "SELECT count(*) FROM events"), 1);
    QCOMPARE(rawQueryInt(backup, "SELECT count(*) FROM sqlite_master WHERE name = 'extra'"), 0);

    // Current version: no second backup. A new database gets the same schema as a migrated one.
    QCOMPARE(Database::open(p(path), OpenMode::MustExist, steps).schemaVersion(), 8);
    QVERIFY(!QFile::exists(path + ".v8.bak"));
    QCOMPARE(schemaOf(Database::open(p(file("fresh3.db")), OpenMode::CreateIfMissing, steps)),
             migratedSchema);
    // This build (schema 7) refuses the migrated file.
    QVERIFY(refusedUnmodified(path).contains("schema 8"));

    // Migrating from v1 again never overwrites the first backup.
    QVERIFY(QFile::remove(path));
    QVERIFY(QFile::copy(backup, path));
    QCOMPARE(Database::open(p(path), OpenMode::MustExist, steps).schemaVersion(), 8);
    QVERIFY(QFile::exists(path + ".v1-2.bak"));
  }

  void failingMigrationLeavesOldVersion() {
    const QString path = file("fail.db");
    {
      auto db = Database::open(p(path), OpenMode::CreateIfMissing, schemaV1());
      db.appendEvent(1, EventLevel::Info, "engine", "precious");
    }
    const auto steps = withSteps({
        {2, "broken step", "CREATE TABLE extra(x); INSERT INTO no_such_table VALUES (1);"},
    });
    const QString message =
        storeErrorOf([&] { Database::open(p(path), OpenMode::MustExist, steps); });
    QVERIFY2(message.contains("fail.db") && message.contains("schema 1 -> 2") &&
                 message.contains("no_such_table") && message.contains("left at schema 1"),
             qPrintable(message));
    QVERIFY(QFile::exists(path + ".v1.bak"));
    auto db = Database::open(p(path), OpenMode::MustExist, schemaV1());
    QCOMPARE(db.schemaVersion(), 1);
    const auto events = db.events(10);
    QCOMPARE(events.size(), std::size_t(1));
    QCOMPARE(events[0].message, std::string("precious"));
    auto st = db.prepare("SELECT count(*) FROM sqlite_master WHERE name = 'extra'");
    QVERIFY(st.step());
    QCOMPARE(st.columnInt64(0), 0);
  }

  void failingCreationLeavesNoFile() {
    const QString path = file("never.db");
    const auto steps = withSteps({{2, "broken", "CREATE TABLE oops(;"}});
    QVERIFY(!storeErrorOf([&] {
               Database::open(p(path), OpenMode::CreateIfMissing, steps);
             }).isEmpty());
    QVERIFY(!QFile::exists(path));
    QVERIFY(!QFile::exists(path + "-wal"));
    // A malformed migration list is a programming error, reported before touching anything.
    std::vector<Migration> gap = schemaV1();
    gap.push_back({3, "skips 2", "SELECT 1"});
    QVERIFY(storeErrorOf([&] {
              Database::open(p(path), OpenMode::CreateIfMissing, gap);
            }).contains("toVersion"));
    QVERIFY(!QFile::exists(path));
  }

  void directoryIsRefused() {
    QVERIFY(QDir(tmp_.path()).mkpath("adir.db"));
    QVERIFY(storeErrorOf([&] { Database::open(p(file("adir.db"))); }).contains("adir.db"));
  }

  void statementHelpers() {
    auto db = Database::open(p(file("statements.db")));
    db.exec("CREATE TABLE t(id INTEGER PRIMARY KEY, r REAL, s TEXT, b BLOB)");
    const std::vector<std::byte> blob{std::byte{0}, std::byte{1}, std::byte{255}};
    auto insert = db.prepare("INSERT INTO t(r, s, b) VALUES (?1, ?2, ?3)");
    insert.bind(1, 2.5).bind(2, std::string_view("a\0b", 3)).bindBlob(3, blob).run();
    insert.reset();
    insert.bind(1, std::optional<double>{}).bind(2, "x").bindBlob(3, {}).run();

    auto q = db.prepare("SELECT r, s, b FROM t ORDER BY id");
    QVERIFY(q.step());
    QCOMPARE(q.columnCount(), 3);
    QCOMPARE(q.columnDouble(0), 2.5);
    QCOMPARE(q.columnText(1), std::string("a\0b", 3));
    QVERIFY(q.columnBlob(2) == blob);
    QVERIFY(q.step());
    QVERIFY(q.columnIsNull(0));
    QVERIFY(!q.columnIsNull(2));  // an empty blob is not NULL
    QVERIFY(q.columnBlob(2).empty());
    QVERIFY(!q.step());

    {
      auto tx = db.beginTransaction();
      db.exec("DELETE FROM t");
    }  // rolled back
    auto count = db.prepare("SELECT count(*) FROM t");
    QVERIFY(count.step());
    QCOMPARE(count.columnInt64(0), 2);

    const QString bad = storeErrorOf([&] { db.prepare("SELEC nonsense"); });
    QVERIFY2(bad.contains("statements.db") && bad.contains("syntax error"), qPrintable(bad));
    QVERIFY(storeErrorOf([&] { db.prepare("SELECT 1; SELECT 2"); }).contains("exactly one"));
    QVERIFY(storeErrorOf([&] { db.exec("INSERT INTO t(id) VALUES (1)"); }).contains("UNIQUE"));
    auto sum = db.prepare("SELECT ?1 + ?2");
    sum.bind(1, std::size_t{40}).bind(2, short{2});
    QVERIFY(sum.step());
    QCOMPARE(sum.columnInt64(0), 42);

    Database moved = std::move(db);
    QVERIFY(storeErrorOf([&] { db.prepare("SELECT 1"); }).contains("moved"));  // NOLINT
    QVERIFY(moved.prepare("SELECT 1").step());
  }

  void defaultPathFollowsXdgAndHome() {
    EnvGuard xdg("XDG_DATA_HOME");
    EnvGuard home("HOME");
    QCoreApplication::setOrganizationName("VisNav");
    QCoreApplication::setApplicationName("visnav");
    const auto qtPath = [] {
      return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/visnav.db";
    };
    const auto ours = [] { return QString::fromStdString(defaultDatabasePath().string()); };

    const QString data = tmp_.filePath("xdg-data");
    qputenv("XDG_DATA_HOME", QFile::encodeName(data));
    QCOMPARE(ours(), data + "/VisNav/visnav/visnav.db");
    QCOMPARE(ours(), qtPath());

    const QString homeDir = tmp_.filePath("home");
    qputenv("HOME", QFile::encodeName(homeDir));
    qunsetenv("XDG_DATA_HOME");
    QCOMPARE(ours(), homeDir + "/.local/share/VisNav/visnav/visnav.db");
    QCOMPARE(ours(), qtPath());
    qputenv("XDG_DATA_HOME", "");
    QCOMPARE(ours(), homeDir + "/.local/share/VisNav/visnav/visnav.db");
    qputenv("XDG_DATA_HOME", "relative/data");  // invalid per the XDG spec: ignored
    QCOMPARE(ours(), homeDir + "/.local/share/VisNav/visnav/visnav.db");

    // Opening the default path creates its folders.
    qputenv("XDG_DATA_HOME", QFile::encodeName(data));
    QCOMPARE(Database::open(defaultDatabasePath()).schemaVersion(), currentSchemaVersion());
    QVERIFY(QFile::exists(data + "/VisNav/visnav/visnav.db"));

    qunsetenv("XDG_DATA_HOME");
    qunsetenv("HOME");
    QVERIFY(storeErrorOf([] { defaultDatabasePath(); }).contains("HOME"));
  }
};

QTEST_GUILESS_MAIN(TestStore)
#include "test_store.moc"
