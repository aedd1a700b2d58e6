#include "view_graph_storage.h"

#include <map>

#include "visnav/store/feature_codec.h"
#include "visnav/store/statement.h"
#include "visnav/store/view_graph_repository.h"
#include "visnav/store/view_repository.h"
#include "visnav/viewgraph/viewgraph_error.h"

namespace visnav::app {

namespace {

std::array<double, 12> poseRows(const Eigen::Isometry3d& m) {
  std::array<double, 12> out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out[std::size_t(4 * r + c)] = m.matrix()(r, c);
  return out;
}

Eigen::Isometry3d poseFrom(const std::array<double, 12>& rows) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m.matrix()(r, c) = rows[std::size_t(4 * r + c)];
  return m;
}

}  // namespace

std::int64_t saveViewGraph(store::Database& db, std::int64_t mapId, const std::string& name,
                           const viewgraph::ReferenceViewGraph& graph,
                           const viewgraph::CostModel& model, int goal,
                           const geometry::CameraIntrinsics& camera,
                           const std::optional<geometry::RobotPose>& workcell) {
  for (const auto& v : graph.views())
    if (!v.pose)
      throw viewgraph::ViewGraphError("saving view graph '" + name + "': view '" + v.name +
                                      "' has no capture pose");
  if (goal >= int(graph.size()))
    throw viewgraph::ViewGraphError("saving view graph '" + name + "': goal view " +
                                    std::to_string(goal) + " of " + std::to_string(graph.size()));
  store::Transaction tx(db.handle());
  store::ViewRepository views(db);
  store::ViewGraphRecord record;
  record.objectSetId = views.createObjectSet(mapId, name);
  std::vector<std::int64_t> ids;
  for (const auto& v : graph.views()) {
    store::ViewRecord row;
    row.objectSetId = record.objectSetId;
    row.camera = store::CameraKind::Mono;
    row.intrinsics = {camera.fx,
                      camera.fy,
                      camera.cx,
                      camera.cy,
                      camera.width,
                      camera.height,
                      {camera.distortion.begin(), camera.distortion.end()}};
    row.features = store::toFeatureBlob(v.image.features);
    ids.push_back(views.addView(row));
    store::ObjectViewRecord o;
    o.viewId = ids.back();
    o.name = v.name;
    o.pose = poseRows(*v.pose);
    o.labels.assign(v.image.labels.begin(), v.image.labels.end());
    record.views.push_back(std::move(o));
  }
  for (const auto& e : graph.edges()) {
    record.edges.push_back({ids[std::size_t(e.a)], ids[std::size_t(e.b)], e.shared, e.costAB});
    record.edges.push_back({ids[std::size_t(e.b)], ids[std::size_t(e.a)], e.shared, e.costBA});
  }
  if (model.trained()) record.costModel = model.serialize();
  if (goal >= 0 && model.trained()) record.goalView = ids[std::size_t(goal)];
  if (workcell)
    record.workcell = store::WorkcellPlacement{workcell->x, workcell->z, workcell->theta};
  store::ViewGraphRepository(db).save(record);
  tx.commit();
  return record.objectSetId;
}

StoredViewGraph loadViewGraph(store::Database& db, std::int64_t objectSetId) {
  const std::string where =
      "VisNav database " + db.path().string() + ": object set " + std::to_string(objectSetId);
  const auto record = store::ViewGraphRepository(db).load(objectSetId);
  if (!record) throw store::StoreError(where + " has no stored view graph");
  const auto rows = store::ViewRepository(db).viewsOfObjectSet(objectSetId);
  std::map<std::int64_t, const store::ObjectViewRecord*> objectViews;
  for (const auto& o : record->views) objectViews[o.viewId] = &o;
  StoredViewGraph out;
  out.objectSetId = objectSetId;
  std::map<std::int64_t, int> index;
  for (const auto& row : rows) {
    const auto it = objectViews.find(row.id);
    if (it == objectViews.end())
      throw store::StoreError(where + ": view " + std::to_string(row.id) + " has no pose");
    if (index.empty()) {
      const auto& k = row.intrinsics;
      out.camera = geometry::CameraIntrinsics::centred(k.width, k.height, k.fx);
      out.camera.fy = k.fy;
      out.camera.cx = k.cx;
      out.camera.cy = k.cy;
      for (std::size_t i = 0; i < k.distortion.size() && i < out.camera.distortion.size(); ++i)
        out.camera.distortion[i] = k.distortion[i];
    }
    viewgraph::ReferenceView v;
    v.name = it->second->name;
    v.pose = poseFrom(it->second->pose);
    if (row.features) v.image.features = store::toFeatureSet(*row.features);
    v.image.labels.assign(it->second->labels.begin(), it->second->labels.end());
    index[row.id] = out.graph.addView(std::move(v));
  }
  // Each undirected edge was stored as its two directions.
  std::map<std::pair<int, int>, viewgraph::ViewEdge> edges;
  for (const auto& e : record->edges) {
    const int a = index.at(e.fromView), b = index.at(e.toView);
    auto& edge = edges[{std::min(a, b), std::max(a, b)}];
    edge.a = std::min(a, b);
    edge.b = std::max(a, b);
    edge.shared = e.shared;
    (a < b ? edge.costAB : edge.costBA) = e.cost;
  }
  for (const auto& [key, e] : edges) out.graph.addEdge(e);
  if (!record->costModel.empty()) out.model = viewgraph::CostModel::deserialize(record->costModel);
  if (record->goalView) out.goal = index.at(*record->goalView);
  return out;
}

}  // namespace visnav::app
