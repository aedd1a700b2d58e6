// Global localization at scale: maps of 100, 1 000 and 10 000 nodes with >= 300 SIFT
// descriptors each. Rendering and describing 10 000 views would take hours here, so the node
// descriptors are drawn from `baseViews` rendered omni views of the default world (random
// poses in the corridor): each node takes 300 of one base view's features and perturbs every
// descriptor with Gaussian noise (sigma 4 per element, about 45 in L2 on SIFT's norm of 512).
// A query is a node seen again: 80 % of its features with fresh noise plus 20 % from another
// base view. The global answer (index shortlist ranked exactly) is compared with the
// exhaustive ratio-test answer over every node (matrix products, equal to brute force: a sample
// is checked against the Matcher), cached per query under a hash of the map and the query.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <map>
#include <numbers>
#include <opencv2/core.hpp>
#include <optional>
#include <random>

#include "bench_clock.h"
#include "bench_statistics.h"
#include "map_localization.h"
#include "osg_render_service.h"
#include "visnav/navigation/localizer.h"
#include "visnav/navigation/node_similarity.h"
#include "visnav/sim/world_loader.h"
#include "visnav/vision/feature_extractor.h"

namespace visnav::bench {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNoise = 4.0;      ///< per descriptor element
constexpr double kQueryKeep = 0.8;  ///< share of a query taken from its node

double cpuMs(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}
/// CPU time of the whole process (all OpenCV threads): under load, unlike wall time, it stays
/// close to what an idle machine would take.
double processCpuMs() {
  return cpuMs(CLOCK_PROCESS_CPUTIME_ID);
}
double threadCpuMs() {
  return cpuMs(CLOCK_THREAD_CPUTIME_ID);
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

/// FNV-1a over 64-bit words (the bytes of every descriptor row, in order): the key of the
/// exhaustive cache, so a cached answer belongs to exactly the map and query it was computed for
/// (world, renderer, extractor, OpenCV version, seed and generation all enter through the data).
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w = 0;
      std::memcpy(&w, b + i, 8);
      h = (h ^ w) * 1099511628211ull;
    }
    for (; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  void add(const cv::Mat& m) {
    const int dims[3] = {m.rows, m.cols, m.type()};
    add(dims, sizeof dims);
    for (int r = 0; r < m.rows; ++r) add(m.ptr(r), m.cols * m.elemSize());
  }
};

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// One rendered attempt of renderBaseViews, kept in the cache directory: its file name holds
/// the attempt's index and a key of everything the rendering depends on that lives outside the
/// rendering code (world file bytes, seed, descriptor minimum, extractor settings, OpenCV
/// version), so a rerun replays the same random poses and loads instead of rendering.
struct BaseViewCache {
  std::filesystem::path dir;
  std::string key;

  std::filesystem::path file(int attempt) const {
    return dir / ("map-bench-base-v1-" + key + "-" + std::to_string(attempt) + ".bin");
  }
  std::optional<std::optional<vision::FeatureSet>> load(int attempt) const {
    if (dir.empty()) return std::nullopt;
    std::ifstream in(file(attempt), std::ios::binary);
    std::int32_t hdr[3] = {0, 0, 0};  // rows (-1: rejected), cols, cv type
    if (!in.read(reinterpret_cast<char*>(hdr), sizeof hdr)) return std::nullopt;
    if (hdr[0] < 0) return std::optional<vision::FeatureSet>{};
    vision::FeatureSet f;
    f.features.resize(static_cast<std::size_t>(hdr[0]));
    f.descriptors.create(hdr[0], hdr[1], hdr[2]);
    in.read(reinterpret_cast<char*>(f.features.data()),
            static_cast<std::streamsize>(f.features.size() * sizeof(vision::AugmentedFeature)));
    in.read(reinterpret_cast<char*>(f.descriptors.data),
            static_cast<std::streamsize>(f.descriptors.total() * f.descriptors.elemSize()));
    if (!in) return std::nullopt;  // truncated: render again
    return std::optional<vision::FeatureSet>{std::move(f)};
  }
  void save(int attempt, const vision::FeatureSet* f) const {
    if (dir.empty()) return;
    std::filesystem::create_directories(dir);
    const auto tmp = file(attempt).string() + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary);
      const cv::Mat d = f ? f->descriptors : cv::Mat();
      const std::int32_t hdr[3] = {f ? d.rows : -1, d.cols, d.type()};
      out.write(reinterpret_cast<const char*>(hdr), sizeof hdr);
      if (f) {
        const cv::Mat c = d.isContinuous() ? d : d.clone();
        out.write(
            reinterpret_cast<const char*>(f->features.data()),
            static_cast<std::streamsize>(f->features.size() * sizeof(vision::AugmentedFeature)));
        out.write(reinterpret_cast<const char*>(c.data),
                  static_cast<std::streamsize>(c.total() * c.elemSize()));
      }
    }
    std::filesystem::rename(tmp, file(attempt));  // whole files only
  }
};

std::vector<vision::FeatureSet> renderBaseViews(const ScaleOptions& o, std::mt19937& rng,
                                                int& rendered) {
  const sim::World world = sim::loadWorld(o.worldFile);
  std::unique_ptr<sim::RenderBackend> renderer;
  vision::FeatureExtractorSettings fs;
  fs.maxFeatures = 1000;
  const vision::FeatureExtractor extractor(fs);
  BaseViewCache cache;
  if (!o.cacheDir.empty()) {
    std::ifstream wf(o.worldFile, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(wf)), std::istreambuf_iterator<char>());
    Fnv h;
    h.add(bytes.data(), bytes.size());
    const std::string params = std::to_string(o.seed) + "/" + std::to_string(o.descriptorsPerNode) +
                               "/" + std::to_string(fs.maxFeatures) + "/" +
                               std::to_string(fs.siftFirstOctave) + "/" + CV_VERSION;
    h.add(params.data(), params.size());
    cache = {o.cacheDir, hex(h.h)};
  }
  std::uniform_real_distribution<double> x(-0.8, 0.8), z(-1.0, 39.0),
      heading(0.0, 2 * std::numbers::pi);
  std::vector<vision::FeatureSet> views;
  for (int attempt = 0; static_cast<int>(views.size()) < o.baseViews; ++attempt) {
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.linear() = Eigen::AngleAxisd(heading(rng), Eigen::Vector3d::UnitY()).toRotationMatrix();
    m.translation() = Eigen::Vector3d(x(rng), world.robot.omniHeight, z(rng));
    if (auto cached = cache.load(attempt)) {
      if (*cached) views.push_back(std::move(**cached));
      continue;
    }
    if (!renderer) renderer = simosg::createOsgRenderService(world);
    auto f = extractor.extract(renderer->renderOmni(m, world.robot.omni));
    ++rendered;
    const bool keep = static_cast<int>(f.size()) >= o.descriptorsPerNode;
    cache.save(attempt, keep ? &f : nullptr);
    if (keep) views.push_back(std::move(f));
  }
  return views;
}

store::MapGraph chainGraph(int nodes) {
  store::MapGraph g;
  g.map = {1, "scale", {}, {}};
  for (int i = 1; i <= nodes; ++i) g.nodes.push_back({i, 1, store::NodeType::Corridor, {}, {}});
  return g;
}

std::uint64_t hashOf(const vision::FeatureSet& f) {
  Fnv h;
  h.add(f.descriptors);
  return h.h;
}

std::uint64_t hashOf(const std::vector<navigation::Place>& places, int n) {
  Fnv h;
  for (int i = 0; i < n; ++i) {
    const auto& p = places[static_cast<std::size_t>(i)];
    h.add(&p.nodeId, sizeof p.nodeId);
    for (const auto& v : p.views) h.add(v.features.descriptors);
  }
  return h.h;
}

/// Exhaustive answers, one line each: query hash, top-1 node, its similarity.
struct ExhaustiveCache {
  std::filesystem::path file;
  std::map<std::uint64_t, std::pair<std::int64_t, double>> answers;

  ExhaustiveCache(const std::filesystem::path& dir, std::uint64_t mapHash, double ratio) {
    if (dir.empty()) return;
    char r[32];
    std::snprintf(r, sizeof r, "%.4f", ratio);
    file = dir / ("map-bench-exhaustive-v2-" + hex(mapHash) + "-ratio" + r + ".txt");
    std::ifstream in(file);
    std::string q;
    std::int64_t node = 0;
    double sim = 0;
    while (in >> q >> node >> sim) answers[std::stoull(q, nullptr, 16)] = {node, sim};
  }
  void add(std::uint64_t query, std::int64_t node, double sim) {
    answers[query] = {node, sim};
    if (file.empty()) return;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::app);  // one line per answer: an interrupted run keeps them
    out << hex(query) << " " << node << " " << std::setprecision(17) << sim << "\n";
  }
};

/// Product-based exhaustive (what Localizer::exhaustive runs) against the brute-force Matcher on
/// every node: the number of (query, node) similarities that differ.
int exhaustiveMismatches(const std::vector<navigation::Place>& places, int n,
                         const std::vector<vision::FeatureSet>& queries, int& compared) {
  const vision::Matcher matcher(vision::MatcherSettings{0.8, false});
  int differ = 0;
  for (const auto& q : queries)
    for (int i = 0; i < n; ++i) {
      const auto& p = places[static_cast<std::size_t>(i)];
      differ += navigation::nodeSimilarity(q, store::CameraKind::Omni, p, matcher) !=
                navigation::nodeSimilarityByProducts(q, store::CameraKind::Omni, p, {0.8, true});
      ++compared;
    }
  return differ;
}

}  // namespace

ScaleResult globalScale(const ScaleOptions& o) {
  ScaleResult r;
  r.method = "node descriptors drawn from " + std::to_string(o.baseViews) +
             " rendered omni views of the default world (" + std::to_string(o.descriptorsPerNode) +
             " of one view's SIFT features, Gaussian noise sigma 4 per element); queries: 80 % "
             "of a node's features with fresh noise + 20 % of another view's";
  if (o.threads > 0) cv::setNumThreads(o.threads);
  r.threads = cv::getNumThreads();
  std::mt19937 rng(static_cast<std::uint32_t>(o.seed));
  cv::RNG noise(o.seed);
  const auto tRender = Clock::now();
  const auto base = renderBaseViews(o, rng, r.baseViewsRendered);
  r.renderS = msSince(tRender) / 1000.0;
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
    return navigation::Localizer(navigation::TopologicalGraph(chainGraph(n)), std::move(sub),
                                 o.localizer);
  };
  // The recall queries come from their own generator: the same queries whatever was timed.
  const int n = o.recallNodes;
  std::vector<vision::FeatureSet> queries;
  {
    std::mt19937 timed = rng;
    rng.seed(static_cast<std::uint32_t>(o.seed * 7919 + 1));
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int q = 0; q < o.recallQueries; ++q) queries.push_back(query(pick(rng)));
    rng = timed;
  }
  if (o.verifyQueries > 0) {  // the product ratio test equals brute force (sample)
    const int vn = std::min(n, o.verifyNodes);
    std::vector<vision::FeatureSet> sample(
        queries.begin(),
        queries.begin() + std::min<std::ptrdiff_t>(o.verifyQueries, std::ssize(queries)));
    r.verifyMismatches = exhaustiveMismatches(places, vn, sample, r.verifyCompared);
  }

  auto recall = [&](const navigation::Localizer& loc) {
    const auto tHash = Clock::now();
    ExhaustiveCache cache(o.cacheDir, hashOf(places, n), o.localizer.ratio);
    r.hashS = msSince(tHash) / 1000.0;
    r.cacheFile = cache.file.string();
    std::vector<double> times;
    int agree = 0;
    for (const auto& cur : queries) {
      const auto key = hashOf(cur);
      auto it = cache.answers.find(key);
      if (it == cache.answers.end()) {
        const auto t1 = Clock::now();
        const auto e = loc.exhaustive(cur);
        times.push_back(msSince(t1));
        cache.add(key, e.front().nodeId, e.front().similarity);
        it = cache.answers.find(key);
      } else {
        ++r.exhaustiveFromCache;
      }
      const auto g = loc.global(cur);
      // An answer as similar as the exhaustive top-1 is a top-1: two places can tie exactly
      // (the same share of matched features), and the exhaustive list breaks the tie by node id.
      const bool tie = !g.empty() && g.front().nodeId != it->second.first &&
                       g.front().similarity >= it->second.second - 1e-12;
      if (!g.empty() && (g.front().nodeId == it->second.first || tie)) {
        ++agree;
        if (tie) ++r.recallTies;
      } else {
        ScaleResult::Miss m{it->second.first, g.empty() ? -1 : g.front().nodeId, it->second.second,
                            0.0};
        if (!g.empty()) m.globalSimilarity = g.front().similarity;
        r.misses.push_back(m);
      }
    }
    if (!times.empty()) r.exhaustiveMs[n] = percentile(times, 0.5);
    r.exhaustiveComputed = static_cast<int>(times.size());
    r.recallNodes = n;
    r.recallQueries = static_cast<int>(queries.size());
    r.recall =
        queries.empty() ? 0.0 : static_cast<double>(agree) / static_cast<double>(queries.size());
  };

  bool recalled = false;
  for (const int count : o.nodeCounts) {
    const auto t0 = Clock::now();
    const auto loc = localizerFor(count);
    r.buildMs[count] = msSince(t0);
    std::uniform_int_distribution<int> pick(0, count - 1);
    std::vector<double> times, cpu, rank;
    for (int q = 0; q < o.queries; ++q) {
      const auto cur = query(pick(rng));
      const double c0 = processCpuMs();
      const auto t1 = Clock::now();
      const auto g = loc.global(cur);
      times.push_back(msSince(t1));
      cpu.push_back(processCpuMs() - c0);
      // the exact ranking of the shortlist alone (same products, one thread)
      const double c1 = threadCpuMs();
      for (const auto& a : g)
        navigation::nodeSimilarityByProducts(cur, store::CameraKind::Omni,
                                             places[static_cast<std::size_t>(a.nodeId - 1)],
                                             {o.localizer.ratio, true});
      rank.push_back(threadCpuMs() - c1);
    }
    r.queryMs[count] = percentile(times, 0.5);
    r.queryP95Ms[count] = percentile(times, 0.95);
    r.queryCpuMs[count] = percentile(cpu, 0.5);
    r.rankCpuMs[count] = percentile(rank, 0.5);
    if (count == n) {
      recall(loc);  // the same index, not built twice
      recalled = true;
    }
  }
  if (!recalled) recall(localizerFor(n));
  return r;
}

}  // namespace visnav::bench
