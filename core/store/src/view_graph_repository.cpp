// ViewGraphRepository: the view graph of an object reference-view set (schema 5).

#include "visnav/store/view_graph_repository.h"

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>

#include "map_rows.h"
#include "visnav/store/database.h"
#include "write_scope.h"

namespace visnav::store {

namespace {

std::vector<std::byte> labelBytes(const std::vector<std::int32_t>& labels) {
  std::vector<std::byte> out(labels.size() * sizeof(std::int32_t));
  if (!labels.empty()) std::memcpy(out.data(), labels.data(), out.size());
  return out;
}

std::vector<std::int32_t> labelsFrom(const std::vector<std::byte>& bytes) {
  std::vector<std::int32_t> out(bytes.size() / sizeof(std::int32_t));
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size() * sizeof(std::int32_t));
  return out;
}

std::set<std::int64_t> viewsOfSet(Database& db, std::int64_t objectSetId) {
  auto exists = db.prepare("SELECT 1 FROM object_sets WHERE id = ?1");
  exists.bind(1, objectSetId);
  if (!exists.step()) detail::throwMissing(db, "object set", objectSetId);
  std::set<std::int64_t> ids;
  auto q = db.prepare("SELECT id FROM views WHERE object_set_id = ?1");
  q.bind(1, objectSetId);
  while (q.step()) ids.insert(q.columnInt64(0));
  return ids;
}

}  // namespace

void ViewGraphRepository::save(const ViewGraphRecord& g) {
  const std::string prefix = "VisNav database " + db_.path().string() +
                             ": cannot save the view graph of object set " +
                             std::to_string(g.objectSetId) + ": ";
  const auto ids = viewsOfSet(db_, g.objectSetId);
  const auto inSet = [&](std::int64_t v) { return ids.count(v) > 0; };
  for (const auto& v : g.views) {
    if (!inSet(v.viewId))
      throw StoreError(prefix + "view " + std::to_string(v.viewId) + " is not a view of the set");
    for (const double x : v.pose)
      if (!std::isfinite(x))
        throw StoreError(prefix + "view " + std::to_string(v.viewId) + ": pose is not finite");
  }
  for (const auto& e : g.edges) {
    const std::string edge = std::to_string(e.fromView) + " -> " + std::to_string(e.toView);
    if (!inSet(e.fromView) || !inSet(e.toView))
      throw StoreError(prefix + "edge " + edge + " joins a view outside the set");
    if (!std::isfinite(e.cost) || e.cost < 0)
      throw StoreError(prefix + "edge " + edge + ": cost must be finite and >= 0");
    if (e.shared < 0) throw StoreError(prefix + "edge " + edge + ": shared must be >= 0");
  }
  if (g.goalView && !inSet(*g.goalView))
    throw StoreError(prefix + "goal view " + std::to_string(*g.goalView) +
                     " is not a view of the set");
  if (g.workcell && !(std::isfinite(g.workcell->x) && std::isfinite(g.workcell->z) &&
                      std::isfinite(g.workcell->theta)))
    throw StoreError(prefix + "the workcell placement is not finite");
  if (g.goalView && g.costModel.empty())
    throw StoreError(prefix + "a goal view needs a cost model");

  detail::WriteScope scope(db_.handle());
  const char* const clear[] = {
      "DELETE FROM object_views WHERE view_id IN (SELECT id FROM views WHERE object_set_id = ?1)",
      "DELETE FROM view_graph_edges WHERE from_view IN "
      "(SELECT id FROM views WHERE object_set_id = ?1)",
      "DELETE FROM cost_models WHERE object_set_id = ?1",
      "DELETE FROM workcell_placements WHERE object_set_id = ?1"};
  for (const char* sql : clear) db_.prepare(sql).bind(1, g.objectSetId).run();
  auto view =
      db_.prepare("INSERT INTO object_views(view_id, pose, labels, name) VALUES (?1, ?2, ?3, ?4)");
  for (const auto& v : g.views) {
    view.bind(1, v.viewId).bind(2, nlohmann::json(v.pose).dump()).bind(4, v.name);
    v.labels.empty() ? view.bindNull(3) : view.bindBlob(3, labelBytes(v.labels));
    view.run();
    view.reset();
  }
  auto edge = db_.prepare(
      "INSERT INTO view_graph_edges(from_view, to_view, shared, cost) VALUES (?1, ?2, ?3, ?4)");
  for (const auto& e : g.edges) {
    edge.bind(1, e.fromView).bind(2, e.toView).bind(3, e.shared).bind(4, e.cost).run();
    edge.reset();
  }
  if (!g.costModel.empty())
    db_.prepare("INSERT INTO cost_models(object_set_id, model, goal_view) VALUES (?1, ?2, ?3)")
        .bind(1, g.objectSetId)
        .bind(2, g.costModel)
        .bind(3, g.goalView)
        .run();
  if (g.workcell)
    db_.prepare(
           "INSERT INTO workcell_placements(object_set_id, x, z, theta) VALUES (?1, ?2, ?3, ?4)")
        .bind(1, g.objectSetId)
        .bind(2, g.workcell->x)
        .bind(3, g.workcell->z)
        .bind(4, g.workcell->theta)
        .run();
  scope.commit();
}

std::optional<ViewGraphRecord> ViewGraphRepository::load(std::int64_t objectSetId) const {
  viewsOfSet(db_, objectSetId);  // the set must exist
  ViewGraphRecord g;
  g.objectSetId = objectSetId;
  auto views = db_.prepare(
      "SELECT o.view_id, o.pose, o.labels, o.name FROM object_views o JOIN views v ON v.id = "
      "o.view_id "
      "WHERE v.object_set_id = ?1 ORDER BY o.view_id");
  views.bind(1, objectSetId);
  while (views.step()) {
    ObjectViewRecord v;
    v.viewId = views.columnInt64(0);
    const auto pose = nlohmann::json::parse(views.columnText(1), nullptr, false);
    if (!pose.is_array() || pose.size() != 12)
      throw StoreError("VisNav database " + db_.path().string() + ": view " +
                       std::to_string(v.viewId) + ": object_views.pose is not 12 numbers");
    for (std::size_t i = 0; i < 12; ++i) {
      if (!pose[i].is_number())
        throw StoreError("VisNav database " + db_.path().string() + ": view " +
                         std::to_string(v.viewId) + ": object_views.pose is not 12 numbers");
      v.pose[i] = pose[i].get<double>();
    }
    if (!views.columnIsNull(2)) v.labels = labelsFrom(views.columnBlob(2));
    v.name = views.columnText(3);
    g.views.push_back(std::move(v));
  }
  auto edges = db_.prepare(
      "SELECT e.from_view, e.to_view, e.shared, e.cost FROM view_graph_edges e "
      "JOIN views v ON v.id = e.from_view WHERE v.object_set_id = ?1 "
      "ORDER BY e.from_view, e.to_view");
  edges.bind(1, objectSetId);
  while (edges.step())
    g.edges.push_back({edges.columnInt64(0), edges.columnInt64(1), int(edges.columnInt64(2)),
                       edges.columnDouble(3)});
  auto model = db_.prepare("SELECT model, goal_view FROM cost_models WHERE object_set_id = ?1");
  model.bind(1, objectSetId);
  if (model.step()) {
    g.costModel = model.columnText(0);
    if (!model.columnIsNull(1)) g.goalView = model.columnInt64(1);
  }
  auto workcell =
      db_.prepare("SELECT x, z, theta FROM workcell_placements WHERE object_set_id = ?1");
  workcell.bind(1, objectSetId);
  if (workcell.step())
    g.workcell = WorkcellPlacement{workcell.columnDouble(0), workcell.columnDouble(1),
                                   workcell.columnDouble(2)};
  if (g.views.empty() && g.edges.empty() && g.costModel.empty()) return std::nullopt;
  return g;
}

}  // namespace visnav::store
