// viewsOfNodeForDisplay: a node's views, each with its features or why they failed the check.

#include "visnav/store/node_views.h"

#include "view_rows.h"
#include "visnav/store/database.h"

namespace visnav::store {

std::vector<NodeView> viewsOfNodeForDisplay(const Database& db, std::int64_t nodeId) {
  auto st = db.prepare("SELECT " + std::string(detail::kViewColumns) + ", NULL, " +
                       std::string(detail::kFeatureColumns) +
                       " FROM views v LEFT JOIN features f ON f.view_id = v.id "
                       "WHERE v.node_id = ?1 ORDER BY v.id");
  st.bind(1, nodeId);
  std::vector<NodeView> out;
  const std::string file = db.path().string();
  while (st.step()) {
    NodeView nv;
    nv.view = detail::readView(st, file);
    try {
      nv.view.features =
          detail::readCheckedFeatures(st, detail::kViewColumnCount + 1, nv.view.id, nodeId, file);
    } catch (const FeatureBlobError& e) {
      nv.featureProblem = e.what();
    }
    out.push_back(std::move(nv));
  }
  return out;
}

}  // namespace visnav::store
