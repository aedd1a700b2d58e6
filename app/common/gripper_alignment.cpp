#include "gripper_alignment.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "cost_model_training.h"
#include "object_alignment.h"
#include "view_graph_storage.h"
#include "visnav/geometry/planar_transform.h"
#include "visnav/store/mission_repository.h"
#include "visnav/store/view_graph_repository.h"
#include "visnav/store/view_repository.h"

namespace visnav::app {

namespace {

/// The map's object sets named `name`, oldest first (teaching again adds a set, then deletes the
/// old ones; the newest is the one in use).
std::vector<std::int64_t> objectSetsNamed(store::Database& db, std::int64_t mapId,
                                          const std::string& name) {
  std::vector<std::int64_t> out;
  for (const auto& set : store::ViewRepository(db).objectSets(mapId))  // by id
    if (set.name == name) out.push_back(set.id);
  return out;
}

}  // namespace

std::vector<TaughtObject> teachWorkcellObjects(store::Database& db, std::int64_t mapId,
                                               const geometry::RobotPose& placement,
                                               std::uint64_t seed,
                                               const std::function<void(int, int)>& progress) {
  std::vector<TaughtObject> out;
  const int objects = int(std::size(bench::kWorkcellObjects));
  for (int k = 0; k < objects; ++k) {
    const std::string name = bench::kWorkcellObjects[k];
    const auto scenario = bench::workcellScenario(name, seed);
    bench::CostModelTrainingOptions o;
    o.runs.runs = scenario.trainingRuns;
    o.runs.seed = seed;
    if (progress)
      o.progress = [&](int done, int total) { progress(k * total + done, objects * total); };
    const auto t = bench::trainCostModel(scenario, o);
    // The edges costed by the model as it is stored (its text rounds the weights), so that a
    // loaded graph plans and switches exactly like this one.
    const auto stored = viewgraph::CostModel::deserialize(t.withCriteria.serialize());
    const auto graph = bench::viewGraph(scenario, stored);
    TaughtObject taught{name, 0, int(graph.size()), t.scoreWith.rTest};
    const auto previous = objectSetsNamed(db, mapId, name);
    taught.objectSetId =
        saveViewGraph(db, mapId, name, graph, stored, scenario.goal, scenario.camera, placement);
    // Taught again: the new set replaces the old (saved first, so a failure loses nothing).
    for (const auto id : previous) store::ViewRepository(db).deleteObjectSet(id);
    out.push_back(taught);
  }
  if (progress) progress(1, 1);
  return out;
}

geometry::RobotPose workcellOffset(store::Database& db, std::int64_t mapId,
                                   const std::string& object, const geometry::RobotPose& robot) {
  const auto sets = objectSetsNamed(db, mapId, object);
  if (sets.empty())
    throw std::runtime_error("align gripper: map " + std::to_string(mapId) + " has no object '" +
                             object + "'");
  const auto set = sets.back();
  const auto g = store::ViewGraphRepository(db).load(set);
  if (!g || !g->workcell)
    throw std::runtime_error("align gripper: object '" + object + "' (object set " +
                             std::to_string(set) +
                             ") has no workcell placement; teach the products again at the dock "
                             "in the simulator");
  return geometry::relativePose({g->workcell->x, g->workcell->z, g->workcell->theta}, robot);
}

std::vector<std::string> workcellObjects(store::Database& db, std::int64_t mapId) {
  std::vector<std::string> out;
  for (const auto& set : store::ViewRepository(db).objectSets(mapId)) {
    const auto g = store::ViewGraphRepository(db).load(set.id);
    if (g && g->goalView && g->workcell && !std::count(out.begin(), out.end(), set.name))
      out.push_back(set.name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

nlohmann::json alignGripperStep(store::Database& db, std::int64_t mapId,
                                const GripperAlignmentOptions& o,
                                const geometry::RobotPose& docked) {
  // The map's products (every object set with a stored goal and model).
  std::vector<bench::KnownObject> known;
  std::optional<StoredViewGraph> target;
  std::string names;
  for (const auto& set : store::ViewRepository(db).objectSets(mapId)) {
    auto g = loadViewGraph(db, set.id);
    if (g.goal < 0 || !g.model.trained()) continue;
    names += (names.empty() ? "'" : ", '") + set.name + "'";
    known.push_back({set.name, g.graph.views()});
    if (set.name == o.object) target = std::move(g);
  }
  if (!target)
    throw std::runtime_error(
        "align gripper: map " + std::to_string(mapId) + " has no object '" + o.object +
        "' with reference views (known: " + (names.empty() ? std::string("none") : names) + ")");
  const std::string onTable = o.onTable.empty() ? o.object : o.onTable == "none" ? "" : o.onTable;
  const auto scene = bench::dockedScenario(target->camera, docked, onTable);
  bench::GlobalServoSettings settings;
  settings.seed = o.seed;
  const auto r = bench::alignGripper(o.object, scene, known, target->graph, target->model,
                                     target->goal, settings);
  nlohmann::json similarity = nlohmann::json::object();
  for (const auto& [name, share] : r.recognition.similarity) similarity[name] = share;
  nlohmann::json views = nlohmann::json::array();
  for (const int v : r.servo.sequence) views.push_back(target->graph.view(v).name);
  nlohmann::json out = {
      {"object", o.object},
      {"on_table", onTable.empty() ? nlohmann::json(nullptr) : nlohmann::json(onTable)},
      {"outcome", r.aligned ? "aligned" : "failed"},
      {"reason", r.failure},
      {"recognised", r.recognition.recognised},
      {"similarity", similarity},
      {"strategy", "orvs"},
      {"views", views},
      {"switches", r.servo.switches},
      {"iterations", r.servo.iterations},
      {"iterations_run", r.servo.iterationsRun},
      {"docked_offset",
       {{"lateral_m", docked.x},
        {"forward_m", docked.z},
        {"heading_deg", docked.theta * 180.0 / std::numbers::pi}}}};
  if (!r.servo.sequence.empty()) {
    out["final_error_mm"] = r.finalErrorMm;
    out["final_error_deg"] = r.finalErrorDeg;
  } else {
    out["final_error_mm"] = nullptr;
    out["final_error_deg"] = nullptr;
  }
  return out;
}

nlohmann::json alignAfterRun(mission::MissionRunRecorder& recorder, std::int64_t runId,
                             const GripperAlignmentOptions& o, const geometry::RobotPose& robot) {
  auto& db = recorder.database();
  store::MissionRepository runs(db);
  store::MissionRunNumbers measured;
  measured.alignmentObject = o.object;
  nlohmann::json alignment;
  try {
    alignment = alignGripperStep(db, recorder.mapId(), o,
                                 workcellOffset(db, recorder.mapId(), o.object, robot));
  } catch (const std::exception& e) {
    runs.appendLog(runId, "align gripper with '" + o.object + "' failed: " + e.what());
    runs.finishRun(runId, store::MissionOutcome::Failed);
    recorder.addMeasuredNumbers(runId, measured);
    throw;
  }
  runs.appendLog(runId, gripperAlignmentLine(alignment));
  if (alignment["final_error_mm"].is_number()) {
    measured.alignmentErrorMm = alignment["final_error_mm"].get<double>();
    measured.alignmentErrorDeg = alignment["final_error_deg"].get<double>();
  }
  recorder.addMeasuredNumbers(runId, measured);
  if (alignment["outcome"] != "aligned") runs.finishRun(runId, store::MissionOutcome::Failed);
  return alignment;
}

std::string gripperAlignmentLine(const nlohmann::json& a) {
  const std::string object = a.at("object").get<std::string>();
  if (a.at("outcome") != "aligned")
    return "align gripper with '" + object + "' failed: " + a.at("reason").get<std::string>();
  char buf[200];
  std::snprintf(buf, sizeof buf, " in %d iterations over %zu views: %.2f mm, %.3f deg (oracle)",
                a.at("iterations").get<int>(), a.at("views").size(),
                a.at("final_error_mm").get<double>(), a.at("final_error_deg").get<double>());
  return "aligned the gripper with '" + object + "'" + buf;
}

}  // namespace visnav::app
