#pragma once
// Internal: reading map records from statement rows, and shared pieces of the repositories.

#include <sqlite3.h>

#include <string>
#include <string_view>
#include <vector>

#include "visnav/store/database.h"
#include "visnav/store/map_records.h"

namespace visnav::store::detail {

/// Columns the readers below expect, in this order.
inline constexpr std::string_view kNodeColumns =
    "id, map_id, type, name, odom_x, odom_z, odom_theta, created_at, damaged, damage_reason, "
    "display_x, display_z";
inline constexpr std::string_view kEdgeColumns =
    "id, map_id, from_node, to_node, type, behaviours, failure_policy, cost, created_at";

NodeRecord readNode(const Statement& st);
EdgeRecord readEdge(const Statement& st, std::string_view file);

std::string behavioursToJson(const std::vector<std::string>& behaviours);
std::vector<std::string> behavioursFromJson(std::string_view json, std::string_view where);

/// "VisNav database <file>: no <what> <id>" as a StoreError.
[[noreturn]] void throwMissing(const Database& db, std::string_view what, std::int64_t id);
/// True for SQLITE_CONSTRAINT_* errors (unique, check, foreign key, trigger).
bool isConstraintError(const StoreError& e);
/// True for SQLITE_CONSTRAINT_UNIQUE (a name or pair that exists already).
bool isUniqueError(const StoreError& e);

}  // namespace visnav::store::detail
