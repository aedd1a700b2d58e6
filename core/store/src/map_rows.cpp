#include "map_rows.h"

#include <nlohmann/json.hpp>

namespace visnav::store::detail {

NodeRecord readNode(const Statement& st) {
  NodeRecord n;
  n.id = st.columnInt64(0);
  n.mapId = st.columnInt64(1);
  n.type = nodeTypeFromName(st.columnText(2));
  n.name = st.columnText(3);
  n.pose = {st.columnDouble(4), st.columnDouble(5), st.columnDouble(6)};
  n.createdAt = st.columnText(7);
  n.damaged = st.columnInt64(8) != 0;
  n.damageReason = st.columnText(9);
  if (!st.columnIsNull(10)) n.display = DisplayPosition{st.columnDouble(10), st.columnDouble(11)};
  return n;
}

EdgeRecord readEdge(const Statement& st, std::string_view file) {
  EdgeRecord e;
  e.id = st.columnInt64(0);
  e.mapId = st.columnInt64(1);
  e.fromNode = st.columnInt64(2);
  e.toNode = st.columnInt64(3);
  e.type = edgeTypeFromName(st.columnText(4));
  const std::string where = std::string(file) + " edge " + std::to_string(e.id);
  e.behaviours = behavioursFromJson(st.columnText(5), where);
  e.failurePolicy = FailurePolicy::fromJson(st.columnText(6), where);
  e.cost = st.columnDouble(7);
  e.createdAt = st.columnText(8);
  return e;
}

std::string behavioursToJson(const std::vector<std::string>& behaviours) {
  return nlohmann::json(behaviours).dump();
}

std::vector<std::string> behavioursFromJson(std::string_view json, std::string_view where) {
  const auto j = nlohmann::json::parse(json, nullptr, false);
  std::vector<std::string> out;
  bool ok = j.is_array();
  for (const auto& b : ok ? j : nlohmann::json::array()) {
    if (!b.is_string()) ok = false;
    if (ok) out.push_back(b.get<std::string>());
  }
  if (!ok) {
    throw StoreError("VisNav store: " + std::string(where) + ": behaviours " + std::string(json) +
                     " is not a JSON list of behaviour names");
  }
  return out;
}

void throwMissing(const Database& db, std::string_view what, std::int64_t id) {
  throw StoreError("VisNav database " + db.path().string() + ": there is no " + std::string(what) +
                   " " + std::to_string(id) + " (deleted meanwhile?)");
}

bool isUniqueError(const StoreError& e) {
  return e.sqliteCode() == SQLITE_CONSTRAINT_UNIQUE;
}

bool isConstraintError(const StoreError& e) {
  return (e.sqliteCode() & 0xff) == SQLITE_CONSTRAINT;
}

}  // namespace visnav::store::detail
