// Global localization at scale: maps of 100, 1 000 and 10 000 nodes with >= 300 SIFT
// descriptors each. Rendering and describing 10 000 views would take hours here, so the node
// descriptors are drawn from `baseViews` rendered omni views of the default world (random
// poses in the corridor): each node takes 300 of one base view's features and perturbs every
// descriptor with Gaussian noise (sigma 4 per element, about 45 in L2 on SIFT's norm of 512).
// A query is a node seen again: 80 % of its features with fresh noise plus 20 % from another
// base view. The global answer (index shortlist ranked exactly) is compared with the
// exhaustive ratio-test answer over every node.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <opencv2/core.hpp>
#include <random>

#include "map_localization.h"
#include "osg_render_service.h"
#include "visnav/navigation/localizer.h"
#include "visnav/sim/world_loader.h"
#include "visnav/vision/feature_extractor.h"

namespace visnav::bench {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNoise = 4.0;      ///< per descriptor element
constexpr double kQueryKeep = 0.8;  ///< share of a query taken from its node

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

/// `count` features of `base` (chosen by `rng`), descriptors perturbed, clipped at 0.
vision::FeatureSet perturbedSubset(const vision::FeatureSet& base, int count, std::mt19937& rng,
                                   cv::RNG& noise) {
  std::vector<int> idx(base.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  std::shuffle(idx.begin(), idx.end(), rng);
  idx.resize(std::min<std::size_t>(idx.size(), static_cast<std::size_t>(count)));
  vision::FeatureSet out = base.subset(idx);
  cv::Mat n(out.descriptors.size(), CV_32F);
  noise.fill(n, cv::RNG::NORMAL, 0.0, kNoise);
  out.descriptors += n;
  out.descriptors = cv::max(out.descriptors, 0.0);
  return out;
}

vision::FeatureSet concat(const vision::FeatureSet& a, const vision::FeatureSet& b) {
  vision::FeatureSet out = a;
  out.features.insert(out.features.end(), b.features.begin(), b.features.end());
  cv::vconcat(a.descriptors, b.descriptors, out.descriptors);
  return out;
}

std::vector<vision::FeatureSet> renderBaseViews(const ScaleOptions& o, std::mt19937& rng) {
  const sim::World world = sim::loadWorld(o.worldFile);
  auto renderer = simosg::createOsgRenderService(world);
  vision::FeatureExtractorSettings fs;
  fs.maxFeatures = 1000;
  const vision::FeatureExtractor extractor(fs);
  std::uniform_real_distribution<double> x(-0.8, 0.8), z(-1.0, 39.0),
      heading(0.0, 2 * std::numbers::pi);
  std::vector<vision::FeatureSet> views;
  while (static_cast<int>(views.size()) < o.baseViews) {
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.linear() = Eigen::AngleAxisd(heading(rng), Eigen::Vector3d::UnitY()).toRotationMatrix();
    m.translation() = Eigen::Vector3d(x(rng), world.robot.omniHeight, z(rng));
    auto f = extractor.extract(renderer->renderOmni(m, world.robot.omni));
    if (static_cast<int>(f.size()) >= o.descriptorsPerNode) views.push_back(std::move(f));
  }
  return views;
}

store::MapGraph chainGraph(int nodes) {
  store::MapGraph g;
  g.map = {1, "scale", {}, {}};
  for (int i = 1; i <= nodes; ++i) g.nodes.push_back({i, 1, store::NodeType::Corridor, {}, {}});
  return g;
}

std::filesystem::path cacheFile(const ScaleOptions& o) {
  return o.cacheDir /
         ("map-bench-exhaustive-v1-n" + std::to_string(o.recallNodes) + "-d" +
          std::to_string(o.descriptorsPerNode) + "-b" + std::to_string(o.baseViews) + "-q" +
          std::to_string(o.recallQueries) + "-s" + std::to_string(o.seed) + ".txt");
}

}  // namespace

ScaleResult globalScale(const ScaleOptions& o) {
  ScaleResult r;
  r.method = "node descriptors drawn from " + std::to_string(o.baseViews) +
             " rendered omni views of the default world (300 of one view's SIFT features, "
             "Gaussian noise sigma 4 per element); queries: 80 % of a node's features with "
             "fresh noise + 20 % of another view's";
  std::mt19937 rng(static_cast<std::uint32_t>(o.seed));
  cv::RNG noise(o.seed);
  const auto base = renderBaseViews(o, rng);
  r.minDescriptors = static_cast<int>(base.front().size());
  for (const auto& b : base)
    r.minDescriptors = std::min(r.minDescriptors, static_cast<int>(b.size()));
  const int maxNodes = *std::max_element(o.nodeCounts.begin(), o.nodeCounts.end());
  const int total = std::max(maxNodes, o.recallNodes);
  std::vector<navigation::Place> places;
  places.reserve(static_cast<std::size_t>(total));
  std::vector<int> baseOf;
  for (int i = 0; i < total; ++i) {
    const int b = i % o.baseViews;
    baseOf.push_back(b);
    places.push_back(
        {i + 1,
         {{store::CameraKind::Omni, 0, 0,
           perturbedSubset(base[static_cast<std::size_t>(b)], o.descriptorsPerNode, rng, noise)}}});
  }
  auto query = [&](int node) {  // node index 0-based
    const int keep = static_cast<int>(std::lround(kQueryKeep * o.descriptorsPerNode));
    std::uniform_int_distribution<int> other(0, o.baseViews - 1);
    int b = other(rng);
    if (b == baseOf[static_cast<std::size_t>(node)]) b = (b + 1) % o.baseViews;
    return concat(
        perturbedSubset(places[static_cast<std::size_t>(node)].views[0].features, keep, rng, noise),
        perturbedSubset(base[static_cast<std::size_t>(b)], o.descriptorsPerNode - keep, rng,
                        noise));
  };
  auto localizerFor = [&](int n) {
    std::vector<navigation::Place> sub(places.begin(), places.begin() + n);  // shares the Mats
    return navigation::Localizer(navigation::TopologicalGraph(chainGraph(n)), std::move(sub));
  };

  for (const int n : o.nodeCounts) {
    const auto t0 = Clock::now();
    const auto loc = localizerFor(n);
    r.buildMs[n] = msSince(t0);
    std::uniform_int_distribution<int> pick(0, n - 1);
    std::vector<double> times;
    for (int q = 0; q < o.queries; ++q) {
      const auto cur = query(pick(rng));
      const auto t1 = Clock::now();
      const auto g = loc.global(cur);
      times.push_back(msSince(t1));
    }
    r.queryMs[n] = percentile(times, 0.5);
    r.queryP95Ms[n] = percentile(times, 0.95);
  }

  // Recall against the exhaustive ratio-test top-1 (cached: it costs seconds per query).
  const int n = o.recallNodes;
  const auto loc = localizerFor(n);
  std::mt19937 qrng(static_cast<std::uint32_t>(o.seed * 7919 + 1));
  rng = qrng;  // the same queries whether or not the cache exists
  std::vector<vision::FeatureSet> queries;
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (int q = 0; q < o.recallQueries; ++q) queries.push_back(query(pick(rng)));
  std::vector<std::int64_t> truth;
  if (!o.cacheDir.empty()) {
    std::ifstream in(cacheFile(o));
    std::int64_t id = 0;
    while (in >> id) truth.push_back(id);
    if (truth.size() != queries.size()) truth.clear();
    r.recallFromCache = !truth.empty();
  }
  if (truth.empty()) {
    std::vector<double> times;
    for (const auto& cur : queries) {
      const auto t1 = Clock::now();
      truth.push_back(loc.exhaustive(cur).front().nodeId);
      times.push_back(msSince(t1));
    }
    r.exhaustiveMs[n] = percentile(times, 0.5);
    if (!o.cacheDir.empty()) {
      std::filesystem::create_directories(o.cacheDir);
      std::ofstream out(cacheFile(o));
      for (const auto id : truth) out << id << "\n";
    }
  }
  int agree = 0;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const auto g = loc.global(queries[q]);
    if (!g.empty() && g.front().nodeId == truth[q]) ++agree;
  }
  r.recallNodes = n;
  r.recallQueries = static_cast<int>(queries.size());
  r.recall =
      queries.empty() ? 0.0 : static_cast<double>(agree) / static_cast<double>(queries.size());
  return r;
}

}  // namespace visnav::bench
