#include "visnav/navigation/place_loader.h"

#include <set>

#include "visnav/store/database.h"
#include "visnav/store/feature_codec.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/view_repository.h"

namespace visnav::navigation {

LoadedPlaces loadPlaces(store::Database& db, std::int64_t mapId) {
  LoadedPlaces out;
  const auto features = store::ViewRepository(db).loadMapFeatures(mapId);
  store::MapRepository maps(db);
  std::set<std::int64_t> damaged;
  for (const auto& d : features.damaged) {
    out.problems.push_back(d.what());
    if (d.nodeId() > 0 && damaged.insert(d.nodeId()).second) maps.markDamaged(d.nodeId(), d.what());
  }
  for (const auto& v : features.views) {
    vision::FeatureSet set;
    try {
      set = store::toFeatureSet(v.features);
    } catch (const std::exception& e) {
      const std::string msg = "view " + std::to_string(v.viewId) + " of node " +
                              std::to_string(v.nodeId) + ": " + e.what();
      out.problems.push_back(msg);
      if (damaged.insert(v.nodeId).second) maps.markDamaged(v.nodeId, msg);
      continue;
    }
    if (out.places.empty() || out.places.back().nodeId != v.nodeId)
      out.places.push_back({v.nodeId, {}});
    out.places.back().views.push_back({v.camera, v.pan, v.tilt, std::move(set)});
  }
  return out;
}

}  // namespace visnav::navigation
