// visnav-cli map list / export / import (issue 6 "Export/import a map as one file to share it
// between machines"), through the executable: a map built in one database is listed, exported,
// and imported into another with the same rows. Negative controls: a damaged file is refused
// naming it, and the target database's bytes do not change; an unknown map is a usage error
// naming the database.
#include <QtTest>

#include "../support/cli_run.h"
#include "map_fixtures.h"
#include "visnav/store/map_repository.h"

using namespace visnav;
using namespace visnav::store;
using visnav::testing::runCli;
using namespace fixtures;

class TestMapCli : public QObject {
  Q_OBJECT
 private slots:
  void exportThenImportIntoAnotherDatabase() {
    const QString src = dir_.filePath("lab.db"), dst = dir_.filePath("other.db");
    std::int64_t map = 0;
    std::size_t nodes = 0, edges = 0;
    {
      auto db = Database::open(src.toStdString());
      map = buildMap(db, "lab floor 2");
      const auto g = MapRepository(db).graph(map);
      nodes = g.nodes.size();
      edges = g.edges.size();
    }
    Database::open(dst.toStdString());  // an operator database of its own, empty

    auto list = runCli({"map", "list", "--database", src});
    QVERIFY2(list.exitCode == 0, qPrintable(list.err));
    QVERIFY2(list.out.contains("lab floor 2"), qPrintable(list.out));

    const QString file = dir_.filePath("lab.visnavmap");
    auto ex = runCli({"map", "export", "lab floor 2", "--out", file, "--database", src});
    QVERIFY2(ex.exitCode == 0, qPrintable(ex.err));
    QVERIFY(QFile::exists(file));
    QVERIFY2(ex.out.contains(QString("%1 nodes, %2 edges").arg(nodes).arg(edges)),
             qPrintable(ex.out));

    auto im = runCli({"map", "import", file, "--database", dst});
    QVERIFY2(im.exitCode == 0, qPrintable(im.err));
    QVERIFY2(im.out.contains("'lab floor 2'"), qPrintable(im.out));
    {
      auto db = Database::open(dst.toStdString(), OpenMode::MustExist);
      const auto maps = MapRepository(db).listMaps();
      QCOMPARE(int(maps.size()), 1);
      const auto g = MapRepository(db).graph(maps[0].id);
      QCOMPARE(g.nodes.size(), nodes);
      QCOMPARE(g.edges.size(), edges);
      QCOMPARE(rows(db, "features"), [&] {
        auto s = Database::open(src.toStdString(), OpenMode::MustExist);
        return rows(s, "features");
      }());
    }
    // The same file again: a second map under a new name, the first untouched.
    auto again = runCli({"map", "import", file, "--database", dst});
    QVERIFY2(again.exitCode == 0 && again.out.contains("'lab floor 2 (2)'"), qPrintable(again.out));

    // Negative control: a damaged copy is refused naming the file; the target is unchanged.
    const QString damaged = dir_.filePath("damaged.visnavmap");
    QVERIFY(QFile::copy(file, damaged));
    zeroLastFeatureBlob(damaged);
    const QByteArray before = fileHash(dst);
    auto bad = runCli({"map", "import", damaged, "--database", dst});
    QCOMPARE(bad.exitCode, 1);
    QVERIFY2(bad.err.contains("damaged.visnavmap"), qPrintable(bad.err));
    QCOMPARE(fileHash(dst), before);

    // An unknown map: a usage error naming the database.
    auto unknown =
        runCli({"map", "export", "no such map", "--out", dir_.filePath("x"), "--database", src});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY2(unknown.err.contains("lab.db"), qPrintable(unknown.err));
    QVERIFY(!QFile::exists(dir_.filePath("x")));
  }

 private:
  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(TestMapCli)
#include "test_map_cli.moc"
