#include "visnav/navigation/localizer.h"

#include <algorithm>
#include <chrono>
#include <opencv2/core/utility.hpp>

#include "visnav/navigation/navigation_error.h"
#include "visnav/navigation/node_similarity.h"

namespace visnav::navigation {

namespace {

void sortByActivation(std::vector<Activation>& a) {
  std::sort(a.begin(), a.end(), [](const Activation& x, const Activation& y) {
    return x.similarity != y.similarity ? x.similarity > y.similarity : x.nodeId < y.nodeId;
  });
}

}  // namespace

Localizer::Localizer(TopologicalGraph graph, std::vector<Place> places, LocalizerSettings settings)
    : graph_(std::move(graph)), places_(std::move(places)), settings_(settings) {
  for (std::size_t i = 0; i < places_.size(); ++i) {
    const auto id = places_[i].nodeId;
    if (!graph_.contains(id))
      throw NavigationError("localization: a place names node " + std::to_string(id) +
                            ", which is not in map '" + graph_.map().map.name + "'");
    placeOf_[id] = i;
  }
  index_ = std::make_unique<PlaceIndex>(places_, settings_.camera, settings_.index);
}

Localizer::~Localizer() = default;
Localizer::Localizer(Localizer&&) noexcept = default;
Localizer& Localizer::operator=(Localizer&&) noexcept = default;

std::vector<Activation> Localizer::compare(const vision::FeatureSet& current,
                                           const std::vector<std::int64_t>& nodes) const {
  std::vector<Activation> out(nodes.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(nodes.size())), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) {
      const auto id = nodes[static_cast<std::size_t>(i)];
      const auto it = placeOf_.find(id);
      out[static_cast<std::size_t>(i)] = {
          id, it == placeOf_.end()
                  ? 0.0
                  : nodeSimilarityByProducts(current, settings_.camera, places_[it->second],
                                             {settings_.ratio, true})};
    }
  });
  sortByActivation(out);
  return out;
}

std::optional<double> Localizer::headingTo(const vision::FeatureSet& current,
                                           std::int64_t node) const {
  const auto it = placeOf_.find(node);
  if (!settings_.omni || settings_.camera != store::CameraKind::Omni || it == placeOf_.end())
    return std::nullopt;
  for (const auto& v : places_[it->second].views) {
    if (v.camera != store::CameraKind::Omni || v.features.kind != current.kind) continue;
    if (const auto h = omniHeading(current, v.features, *settings_.omni, settings_.heading))
      return h->delta;
  }
  return std::nullopt;
}

std::vector<Activation> Localizer::exhaustive(const vision::FeatureSet& current) const {
  std::vector<std::int64_t> nodes;
  nodes.reserve(places_.size());
  for (const auto& p : places_) nodes.push_back(p.nodeId);
  return compare(current, nodes);
}

std::vector<Activation> Localizer::global(const vision::FeatureSet& current) const {
  std::vector<std::int64_t> nodes;
  for (const auto& v : index_->shortlist(current, settings_.shortlist)) nodes.push_back(v.nodeId);
  return compare(current, nodes);
}

void Localizer::relocalizeHere() {
  lastNode_.reset();
  weakSteps_ = 0;
}

void Localizer::relocalizeAt(std::int64_t nodeId) {
  if (!graph_.contains(nodeId))
    throw NavigationError("relocalize: node " + std::to_string(nodeId) + " is not in map '" +
                          graph_.map().map.name + "'");
  lastNode_ = nodeId;
  weakSteps_ = 0;
}

LocalizationStatus Localizer::localize(const vision::FeatureSet& current) {
  const auto t0 = std::chrono::steady_clock::now();
  LocalizationStatus s;
  s.sequence = ++sequence_;
  s.currentFeatures = static_cast<int>(current.size());
  if (lastNode_) {
    // continuing localization: the last node and its topological neighbours (sec. 3.1)
    s.mode = LocalizationMode::Continuing;
    auto nodes = graph_.neighbourhood(*lastNode_, settings_.neighbourhood);
    nodes.insert(nodes.begin(), *lastNode_);
    s.candidates = compare(current, nodes);
  } else {
    s.mode = LocalizationMode::Global;
    s.candidates = global(current);
  }
  s.similarity = s.candidates.empty() ? 0.0 : s.candidates.front().similarity;
  auto node = recognise(s.candidates, settings_.thresholds);
  std::optional<std::int64_t> between;  // continuing: a candidate not yet clear of the last node
  if (node && lastNode_ && *node != *lastNode_) {
    // the last node and its successors along the directed edges
    std::vector<Activation> near;
    for (const auto& c : s.candidates)
      if (c.nodeId == *lastNode_ || graph_.edge(*lastNode_, c.nodeId)) near.push_back(c);
    double bestNear = 0.0;
    bool isNear = false;
    for (const auto& c : near) {
      bestNear = std::max(bestNear, c.nodeId == *node ? 0.0 : c.similarity);
      isNear = isNear || c.nodeId == *node;
    }
    if (!isNear && s.activation(*node) < settings_.jumpDominance * bestNear)
      node = recognise(near, settings_.thresholds);  // no jump past the neighbours
    if (node && *node != *lastNode_ &&
        s.activation(*node) < settings_.switchMargin * s.activation(*lastNode_)) {
      between = *node;  // hysteresis: not clearly at the new node yet
      node.reset();
    }
  }
  if (node) {
    s.state = LocalizationState::AtNode;
    s.node = *node;
    s.headingToNode = headingTo(current, *node);
    lastNode_ = *node;
    weakSteps_ = 0;
  } else if (lastNode_) {
    weakSteps_ = s.similarity < settings_.lostBelow ? weakSteps_ + 1 : 0;
    if (weakSteps_ >= settings_.lostAfter) {
      lastNode_.reset();  // next step localizes globally
      weakSteps_ = 0;
    } else {
      // between nodes: on the edge to the successor the view resembles most
      const store::EdgeRecord* best = between ? graph_.edge(*lastNode_, *between) : nullptr;
      if (!best)
        for (const auto* e : graph_.outgoing(*lastNode_))
          if (!best || s.activation(e->toNode) > s.activation(best->toNode)) best = e;
      if (best) {
        s.state = LocalizationState::OnEdge;
        s.edgeFrom = best->fromNode;
        s.edgeTo = best->toNode;
        const double a = s.activation(s.edgeFrom), b = s.activation(s.edgeTo);
        if (a + b >= settings_.edgeEvidence) s.progress = b / (a + b);
      }
    }
  }
  s.elapsedMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace visnav::navigation
