// MapRepository: the display position of a node (schema 3), set by dragging it in the map view.

#include <cmath>

#include "map_rows.h"
#include "visnav/store/map_repository.h"

namespace visnav::store {

void MapRepository::setDisplayPosition(std::int64_t nodeId,
                                       const std::optional<DisplayPosition>& position) {
  if (position && (!std::isfinite(position->x) || !std::isfinite(position->z))) {
    throw StoreError("VisNav database " + db_.path().string() + ": node " + std::to_string(nodeId) +
                     ": the display position is not finite");
  }
  changeOne("UPDATE nodes SET display_x = ?2, display_z = ?3 WHERE id = ?1", "node", nodeId,
            [&](Statement& st) {
              if (position) {
                st.bind(2, position->x).bind(3, position->z);
              } else {
                st.bindNull(2).bindNull(3);
              }
            });
}

}  // namespace visnav::store
