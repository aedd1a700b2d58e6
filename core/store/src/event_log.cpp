// The meta table and the engine's event log (schema 1).

#include <limits>

#include "sqlite_util.h"
#include "visnav/store/database.h"

namespace visnav::store {

std::string_view levelName(EventLevel level) {
  switch (level) {
    case EventLevel::Info:
      return "info";
    case EventLevel::Warning:
      return "warning";
    case EventLevel::Fault:
      return "fault";
  }
  return "info";
}

EventLevel levelFromName(std::string_view text) {
  if (text == "info") return EventLevel::Info;
  if (text == "warning") return EventLevel::Warning;
  if (text == "fault") return EventLevel::Fault;
  throw StoreError("VisNav database: unknown event level \"" + std::string(text) +
                   "\" (expected info, warning or fault)");
}

std::optional<std::string> Database::meta(std::string_view key) const {
  auto st = prepare("SELECT value FROM meta WHERE key = ?1");
  st.bind(1, key);
  if (!st.step()) return std::nullopt;
  return st.columnText(0);
}

void Database::setMeta(std::string_view key, std::string_view value) {
  prepare(
      "INSERT INTO meta(key, value) VALUES (?1, ?2) "
      "ON CONFLICT(key) DO UPDATE SET value = excluded.value")
      .bind(1, key)
      .bind(2, value)
      .run();
}

std::int64_t Database::appendEvent(std::int64_t timeNs, EventLevel level, std::string_view source,
                                   std::string_view message) {
  prepare("INSERT INTO events(time_ns, level, source, message) VALUES (?1, ?2, ?3, ?4)")
      .bind(1, timeNs)
      .bind(2, levelName(level))
      .bind(3, source)
      .bind(4, message)
      .run();
  return sqlite3_last_insert_rowid(connection());
}

std::vector<Event> Database::events(std::size_t limit) const {
  const auto max = static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max());
  auto st = prepare(
      "SELECT id, time_ns, level, source, message FROM "
      "(SELECT * FROM events ORDER BY id DESC LIMIT ?1) ORDER BY id");
  st.bind(1, static_cast<std::int64_t>(limit < max ? limit : max));
  std::vector<Event> out;
  while (st.step()) {
    out.push_back(Event{st.columnInt64(0), st.columnInt64(1), levelFromName(st.columnText(2)),
                        st.columnText(3), st.columnText(4)});
  }
  return out;
}

}  // namespace visnav::store
