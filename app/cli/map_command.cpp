// visnav-cli map list | export | import (docs/cli.md "map"): sharing a taught map between
// machines as one file (core/store map_exchange.h). Import checks the whole file first; a broken
// file is refused naming it and what is wrong, and the database is not changed.
#include <iostream>
#include <optional>
#include <string>

#include "commands.h"
#include "visnav/store/database.h"
#include "visnav/store/default_path.h"
#include "visnav/store/map_exchange.h"
#include "visnav/store/map_repository.h"

namespace visnav::cli {

namespace {

std::filesystem::path databaseOf(const CliArgs& a) {
  const auto db = a.value("database");
  return db ? std::filesystem::path(*db) : store::defaultDatabasePath();
}

/// MAP as an id or a name of `maps`.
std::int64_t findMap(const store::MapRepository& maps, const std::string& which,
                     const std::filesystem::path& db) {
  for (const auto& m : maps.listMaps())
    if (m.name == which || std::to_string(m.id) == which) return m.id;
  throw UsageError("no map '" + which + "' in " + db.string() + " (visnav-cli map list)");
}

void printCounts(const store::MapFileCounts& c) {
  std::cout << "  " << c.nodes << " nodes, " << c.edges << " edges, " << c.views << " views, "
            << c.features << " feature sets, " << c.objectSets << " object sets, " << c.missions
            << " missions\n";
}

}  // namespace

int mapCommand(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("map: list, export or import");
  const std::string sub = args[0];
  const CliArgs a({args.begin() + 1, args.end()}, {"database", "out", "name"}, {});
  const auto path = databaseOf(a);
  if (sub == "list") {
    auto db = store::Database::open(path, store::OpenMode::MustExist);
    const store::MapRepository maps(db);
    for (const auto& m : maps.listMaps()) {
      const auto g = maps.graph(m.id);
      std::cout << m.id << "  " << m.name << "  (" << g.nodes.size() << " nodes, " << g.edges.size()
                << " edges, taught " << m.createdAt << ")\n";
    }
    return 0;
  }
  if (sub == "export") {
    if (a.positional().size() != 1 || !a.value("out"))
      throw UsageError("map export MAP --out FILE [--database DB]");
    auto db = store::Database::open(path, store::OpenMode::MustExist);
    const auto id = findMap(store::MapRepository(db), a.positional()[0], path);
    const auto counts = store::exportMap(db, id, *a.value("out"));
    std::cout << "exported map " << id << " to " << *a.value("out") << "\n";
    printCounts(counts);
    return 0;
  }
  if (sub == "import") {
    if (a.positional().size() != 1)
      throw UsageError("map import FILE [--name NAME] [--database DB]");
    auto db = store::Database::open(path);
    const auto imported = store::importMap(db, a.positional()[0], a.value("name"));
    std::cout << "imported map " << imported.mapId << " '" << imported.name << "' into "
              << path.string() << "\n";
    printCounts(imported.counts);
    return 0;
  }
  throw UsageError("map: unknown subcommand '" + sub + "' (list, export, import)");
}

}  // namespace visnav::cli
