#include "visnav/navigation/place_index.h"

#include <algorithm>
#include <map>
#include <opencv2/flann.hpp>

#include "visnav/navigation/navigation_error.h"

namespace visnav::navigation {

struct PlaceIndex::Impl {
  PlaceIndexSettings settings;
  bool binary = false;
  vision::ExtractorKind kind = vision::ExtractorKind::Sift;
  cv::Mat data;                    ///< every indexed descriptor, one row each (FLANN keeps a view)
  std::vector<std::int64_t> node;  ///< place of each row
  std::size_t skipped = 0;
  std::unique_ptr<cv::flann::Index> flann;
};

PlaceIndex::PlaceIndex(const std::vector<Place>& places, store::CameraKind camera,
                       PlaceIndexSettings settings)
    : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  bool haveKind = false;
  std::vector<const vision::FeatureSet*> sets;
  std::vector<std::int64_t> setNode;
  int rows = 0, cols = 0, type = -1;
  for (const auto& p : places)
    for (const auto& v : p.views) {
      if (v.camera != camera || v.features.empty()) continue;
      if (!haveKind) {
        impl_->kind = v.features.kind;
        cols = v.features.descriptors.cols;
        type = v.features.descriptors.type();
        haveKind = true;
      }
      if (v.features.kind != impl_->kind || v.features.descriptors.cols != cols ||
          v.features.descriptors.type() != type) {
        ++impl_->skipped;
        continue;
      }
      sets.push_back(&v.features);
      setNode.push_back(p.nodeId);
      rows += v.features.descriptors.rows;
    }
  if (rows == 0) return;
  impl_->binary = vision::isBinaryDescriptor(impl_->kind);
  impl_->data.create(rows, cols, type);
  impl_->node.reserve(static_cast<std::size_t>(rows));
  int r = 0;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const cv::Mat& d = sets[i]->descriptors;
    d.copyTo(impl_->data.rowRange(r, r + d.rows));
    impl_->node.insert(impl_->node.end(), static_cast<std::size_t>(d.rows), setNode[i]);
    r += d.rows;
  }
  if (impl_->binary)
    impl_->flann = std::make_unique<cv::flann::Index>(
        impl_->data,
        cv::flann::LshIndexParams(settings.lshTables, settings.lshKeyBits, settings.lshMultiProbe),
        cvflann::FLANN_DIST_HAMMING);
  else
    impl_->flann = std::make_unique<cv::flann::Index>(
        impl_->data, cv::flann::KDTreeIndexParams(settings.trees), cvflann::FLANN_DIST_L2);
}

PlaceIndex::~PlaceIndex() = default;
PlaceIndex::PlaceIndex(PlaceIndex&&) noexcept = default;
PlaceIndex& PlaceIndex::operator=(PlaceIndex&&) noexcept = default;

std::size_t PlaceIndex::descriptors() const {
  return impl_->node.size();
}
std::size_t PlaceIndex::skippedViews() const {
  return impl_->skipped;
}

std::vector<PlaceVotes> PlaceIndex::shortlist(const vision::FeatureSet& current, int size) const {
  if (!impl_->flann || current.empty() || size <= 0) return {};
  if (current.kind != impl_->kind || current.descriptors.cols != impl_->data.cols ||
      current.descriptors.type() != impl_->data.type())
    throw NavigationError("place index: the current view has " + vision::toString(current.kind) +
                          " descriptors, the map's views " + vision::toString(impl_->kind));
  const int k =
      std::max(1, std::min<int>(impl_->settings.neighbours, static_cast<int>(impl_->node.size())));
  cv::Mat indices, distances;
  impl_->flann->knnSearch(current.descriptors, indices, distances, k,
                          cv::flann::SearchParams(impl_->settings.checks));
  std::map<std::int64_t, int> votes;
  std::vector<std::int64_t> voted;
  for (int q = 0; q < indices.rows; ++q) {
    voted.clear();
    for (int j = 0; j < k; ++j) {
      const int row = indices.at<int>(q, j);
      if (row < 0 || row >= static_cast<int>(impl_->node.size())) continue;
      const auto n = impl_->node[static_cast<std::size_t>(row)];
      if (std::find(voted.begin(), voted.end(), n) != voted.end()) continue;
      voted.push_back(n);  // one vote per current feature and place
      ++votes[n];
    }
  }
  std::vector<PlaceVotes> out;
  out.reserve(votes.size());
  for (const auto& [n, v] : votes) out.push_back({n, v});
  std::stable_sort(out.begin(), out.end(),
                   [](const PlaceVotes& a, const PlaceVotes& b) { return a.votes > b.votes; });
  if (static_cast<int>(out.size()) > size) out.resize(static_cast<std::size_t>(size));
  return out;
}

}  // namespace visnav::navigation
