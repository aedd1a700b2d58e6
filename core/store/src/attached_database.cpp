#include "attached_database.h"

#include <sqlite3.h>

namespace visnav::store::detail {

AttachedDatabase::AttachedDatabase(Database& db, const std::filesystem::path& file,
                                   std::string alias)
    : db_(db), alias_(std::move(alias)) {
  db_.prepare("ATTACH DATABASE ?1 AS " + alias_).bind(1, file.string()).run();
}

AttachedDatabase::~AttachedDatabase() {
  const std::string sql = "DETACH DATABASE " + alias_;
  sqlite3_exec(db_.handle(), sql.c_str(), nullptr, nullptr, nullptr);
}

}  // namespace visnav::store::detail
