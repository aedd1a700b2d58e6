#pragma once
// The index behind global localization: every descriptor of every place view in one
// approximate nearest-neighbour structure (FLANN randomised kd-trees for float SIFT
// descriptors, FLANN LSH for binary ORB/AKAZE ones), so a query does not compare against every
// node. Each current feature votes for the places of its k nearest stored descriptors; the
// most voted places form the shortlist that the exact ratio-test similarity then ranks.

#include <cstdint>
#include <memory>
#include <vector>

#include "visnav/navigation/place.h"

namespace visnav::navigation {

struct PlaceIndexSettings {
  int trees = 4;       ///< kd-trees (float descriptors)
  int checks = 64;     ///< leaves visited per search (float descriptors)
  int neighbours = 4;  ///< k nearest stored descriptors each current feature votes for
  int lshTables = 10;  ///< LSH (binary descriptors)
  int lshKeyBits = 16;
  int lshMultiProbe = 1;
};

struct PlaceVotes {
  std::int64_t nodeId = 0;
  int votes = 0;
};

class PlaceIndex {
 public:
  /// Indexes the views of `camera` in `places` (one extractor kind; views of other kinds are
  /// left out and counted in skippedViews()).
  PlaceIndex(const std::vector<Place>& places, store::CameraKind camera,
             PlaceIndexSettings settings = {});
  ~PlaceIndex();
  PlaceIndex(PlaceIndex&&) noexcept;
  PlaceIndex& operator=(PlaceIndex&&) noexcept;

  /// The `size` most voted places, most votes first (ties: lower node id first).
  std::vector<PlaceVotes> shortlist(const vision::FeatureSet& current, int size) const;
  std::size_t descriptors() const;
  std::size_t skippedViews() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace visnav::navigation
