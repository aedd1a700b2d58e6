#include <iostream>
#include <nlohmann/json.hpp>

#include "app_paths.h"
#include "commands.h"
#include "engine_bench.h"
#include "faults_bench.h"
#include "hardware_bench.h"
#include "map_bench.h"
#include "navigation_bench.h"
#include "perception_bench.h"
#include "servo_bench.h"
#include "tune_bench.h"
#include "viewgraph_bench.h"

namespace visnav::cli {

namespace {

/// "a,b,c" -> {a, b, c} (empty items dropped).
std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> parts;
  std::string item;
  for (char ch : list + ",") {
    if (ch != ',') {
      item += ch;
    } else if (!item.empty()) {
      parts.push_back(item);
      item.clear();
    }
  }
  return parts;
}

}  // namespace

int benchCommand(const std::vector<std::string>& args) {
  if (args.empty())
    throw UsageError(
        "bench: name a suite (engine, perception, map, servo, navigation, tune, faults, "
        "hardware, viewgraph)");
  const std::string suite = args[0];
  const CliArgs a(
      {args.begin() + 1, args.end()},
      {"json",        "cycles",     "seed",          "repetitions",    "features",     "kills",
       "max-nodes",   "starts",     "cache",         "recall-queries", "recall-nodes", "parts",
       "replay-step", "budget",     "threads",       "kinds",          "iterations",   "scenario",
       "seeds",       "pool",       "min-evaluated", "surrogate",      "sigma",        "model",
       "depth",       "injections", "only",          "roundtrips",     "base-views",   "shortlist",
       "world",       "kd-checks",  "runs"},
      {"check"});
  nlohmann::json out;
  std::vector<std::string> failed;
  if (suite == "engine") {
    bench::EngineBenchOptions o;
    o.cycles = static_cast<int>(a.unsignedValue("cycles", 300));
    o.seed = a.unsignedValue("seed", 1);
    out = bench::runEngineBench(o);
    failed = bench::checkEngineBench(out);
  } else if (suite == "perception") {
    bench::PerceptionBenchOptions o;
    o.textureDir = app::resourceDir() / "textures";
    o.repetitions = static_cast<int>(a.unsignedValue("repetitions", 30));
    o.maxFeatures = static_cast<int>(a.unsignedValue("features", 1000));
    out = bench::runPerceptionBench(o);
    failed = bench::checkPerceptionBench(out);
  } else if (suite == "map") {
    bench::MapBenchOptions o;
    o.seed = a.unsignedValue("seed", 1);
    o.kills = static_cast<int>(a.unsignedValue("kills", 20));
    const auto maxNodes = a.unsignedValue("max-nodes", 10000);
    std::erase_if(o.nodeCounts, [&](int n) { return static_cast<std::uint64_t>(n) > maxNodes; });
    o.worldFile = a.value("world").value_or(app::defaultWorldFile().string());
    o.cacheDir = a.value("cache").value_or("");
    o.recallQueries = static_cast<int>(a.unsignedValue("recall-queries", 200));
    o.recallNodes = static_cast<int>(a.unsignedValue("recall-nodes", 0));
    o.baseViews = static_cast<int>(a.unsignedValue("base-views", 200));
    o.threads = static_cast<int>(a.unsignedValue("threads", 0));
    o.shortlist = static_cast<int>(a.unsignedValue("shortlist", 0));
    o.kdChecks = static_cast<int>(a.unsignedValue("kd-checks", 0));
    if (const auto step = a.value("replay-step")) o.replayStep = std::stod(*step);
    const auto parts = a.value("parts").value_or("store,scale,corridor");
    o.store = parts.find("store") != std::string::npos;
    o.scale = parts.find("scale") != std::string::npos;
    o.corridor = parts.find("corridor") != std::string::npos;
    if (!o.store && !o.scale && !o.corridor)
      throw UsageError("bench map: --parts takes a comma list of store, scale, corridor (got '" +
                       parts + "')");
    out = bench::runMapBench(o);
    failed = bench::checkMapBench(out);
  } else if (suite == "servo") {
    bench::ServoBenchOptions o;
    o.scenarioDir = app::resourceDir() / "scenarios";
    o.seed = a.unsignedValue("seed", 1);
    o.starts = static_cast<int>(a.unsignedValue("starts", 100));
    o.textureDir = app::resourceDir() / "textures";
    if (const auto p = a.value("parts")) o.parts = splitList(*p);
    o.maxFeatures = static_cast<int>(a.unsignedValue("features", 1000));
    o.threads = static_cast<int>(a.unsignedValue("threads", 1));
    o.renderedIterations = static_cast<int>(a.unsignedValue("iterations", 60));
    o.depthIterations = static_cast<int>(a.unsignedValue("iterations", 150));
    if (const auto k = a.value("kinds")) {
      o.renderedKinds = *k;
      o.depthKind = *k;  // rendered_depth takes one extractor
    }
    if (const auto d = a.value("depth")) o.depthMoment = *d;
    try {
      out = bench::runServoBench(o);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    failed = bench::checkServoBench(out);
  } else if (suite == "navigation") {
    bench::NavigationBenchOptions o;
    o.seed = a.unsignedValue("seed", 1);
    o.starts = static_cast<int>(a.unsignedValue("starts", 0));
    o.worldFile = app::defaultWorldFile();
    o.textureDir = app::resourceDir() / "textures";
    std::vector<std::string> parts;
    if (const auto p = a.value("parts")) {
      std::string item;
      for (char ch : *p + ",") {
        if (ch != ',') {
          item += ch;
        } else if (!item.empty()) {
          parts.push_back(item);
          item.clear();
        }
      }
    }
    try {
      out = bench::runNavigationBench(o, parts, failed);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  } else if (suite == "tune") {
    bench::TuneBenchOptions o;
    o.scenario = a.value("scenario")
                     .value_or((app::resourceDir() / "scenarios" / "tune-6dof.json").string());
    o.budget = long(a.unsignedValue("budget", 300));
    const long seeds = long(a.unsignedValue("seeds", 5));
    if (seeds < 1) throw UsageError("bench tune: --seeds must be at least 1");
    o.seeds.clear();
    for (long i = 1; i <= seeds; ++i) o.seeds.push_back(std::uint64_t(i));
    o.settings.pool = static_cast<int>(a.unsignedValue("pool", 0));
    o.settings.minLambdaE = static_cast<int>(a.unsignedValue("min-evaluated", 0));
    if (const auto t = a.value("surrogate")) {
      if (*t == "cost")
        o.settings.surrogateTarget = tuning::SurrogateTarget::Cost;
      else if (*t == "log")
        o.settings.surrogateTarget = tuning::SurrogateTarget::LogCost;
      else if (*t == "rank")
        o.settings.surrogateTarget = tuning::SurrogateTarget::Rank;
      else
        throw UsageError("bench tune: --surrogate must be cost, log or rank, not '" + *t + "'");
    }
    if (const auto m = a.value("model")) {
      if (*m == "quadratic")
        o.settings.model = tuning::CmaEsSettings::Model::LocalQuadratic;
      else if (*m == "gp")
        o.settings.model = tuning::CmaEsSettings::Model::GaussianProcess;
      else
        throw UsageError("bench tune: --model must be quadratic or gp, not '" + *m + "'");
    }
    if (const auto x = a.value("sigma")) {
      try {
        o.settings.sigma0 = std::stod(*x);
      } catch (const std::exception&) {
        throw UsageError("bench tune: --sigma expects a number, not '" + *x + "'");
      }
      if (!(o.settings.sigma0 > 0)) throw UsageError("bench tune: --sigma must be positive");
    }
    out = bench::runTuneBench(o);
    failed = bench::checkTuneBench(out);
  } else if (suite == "faults") {
    bench::FaultsBenchOptions o;
    o.injections = static_cast<int>(a.unsignedValue("injections", 50));
    if (o.injections < 1) throw UsageError("bench faults: --injections must be at least 1");
    o.only = splitList(a.value("only").value_or(""));
    out = bench::runFaultsBench(o);
    failed = bench::checkFaultsBench(out);
  } else if (suite == "viewgraph") {
    bench::ViewGraphBenchOptions o;
    o.seed = a.unsignedValue("seed", 1);
    o.runs = static_cast<int>(a.unsignedValue("runs", 0));  // 0: each scene's own count
    o.cycleStarts = static_cast<int>(a.unsignedValue("seeds", 50));
    o.manipulationStarts = static_cast<int>(a.unsignedValue("starts", 10));
    if ((o.runs != 0 && o.runs < 4) || o.cycleStarts < 1 || o.manipulationStarts < 1)
      throw UsageError("bench viewgraph: --runs takes a number >= 4, --seeds and --starts >= 1");
    if (const auto p = a.value("parts")) {
      o.parts = splitList(*p);
      for (const auto& part : o.parts)
        if (part != "scenes" && part != "scenes_rendered" && part != "pose" &&
            part != "pose_rendered" && part != "manipulation")
          throw UsageError(
              "bench viewgraph: --parts takes scenes, scenes_rendered, pose, pose_rendered, "
              "manipulation, not '" +
              part + "'");
      if (o.parts.empty()) throw UsageError("bench viewgraph: --parts names no part");
    }
    o.textureDir = app::resourceDir() / "textures";
    o.poseFeatures = a.value("kinds").value_or("orb");
    if (o.poseFeatures != "orb" && o.poseFeatures != "sift")
      throw UsageError("bench viewgraph: --kinds takes orb or sift, not '" + o.poseFeatures + "'");
    o.progress = [](const std::string& stage, int done, int total) {
      std::cerr << "\r" << stage << " " << done + 1 << "/" << total << "      " << std::flush;
    };
    out = bench::runViewGraphBench(o);
    std::cerr << "\n";
    failed = bench::checkViewGraphBench(out);
  } else if (suite == "hardware") {
    bench::HardwareBenchOptions o;
    o.injections = static_cast<int>(a.unsignedValue("injections", 50));
    o.roundtrips = static_cast<int>(a.unsignedValue("roundtrips", 100));
    if (o.injections < 1 || o.roundtrips < 1)
      throw UsageError("bench hardware: --injections and --roundtrips take a number >= 1");
    out = bench::runHardwareBench(o);
    failed = bench::checkHardwareBench(out);
  } else {
    throw UsageError("bench: unknown suite '" + suite +
                     "' (known: engine, perception, map, servo, navigation, tune, faults, "
                     "hardware, viewgraph)");
  }
  std::cout << out.dump(2) << "\n";
  if (auto f = a.value("json")) writeJson(*f, out);
  if (a.flag("check") && !failed.empty()) {
    for (const auto& f : failed) std::cerr << "bench " << suite << ": below target: " << f << "\n";
    return 4;
  }
  return 0;
}

}  // namespace visnav::cli
