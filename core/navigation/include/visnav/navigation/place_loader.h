#pragma once
// Places of a stored map for localization: every node view with its features (one query, no
// images), converted to vision::FeatureSet. Damaged blobs do not stop the load: their nodes are
// marked damaged in the map (MapRepository::markDamaged) and reported.

#include <cstdint>
#include <string>
#include <vector>

#include "visnav/navigation/place.h"

namespace visnav::store {
class Database;
}

namespace visnav::navigation {

struct LoadedPlaces {
  std::vector<Place> places;          ///< by node id
  std::vector<std::string> problems;  ///< one message per damaged view
};

LoadedPlaces loadPlaces(store::Database& db, std::int64_t mapId);

}  // namespace visnav::navigation
