#pragma once
// Recorded training runs for the cost model and one global servo run over the view graph, on
// the projected-feature camera carried by the free-flying camera, with Local servoing's
// iteration protocol (one image and one twist per iteration, 40 ms, 0.2 m/s and 30°/s).

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "viewgraph_scenario.h"
#include "visnav/viewgraph/cost_model.h"
#include "visnav/viewgraph/view_switcher.h"

namespace visnav::bench {

struct CostRunSettings {
  int runs = 150;
  int maxIterations = 400;
  std::uint64_t seed = 1;
};

struct CostRunStats {
  int runs = 0;
  int converged = 0;  ///< runs that met the training rule (only they give samples)
  std::size_t samples = 0;
};

/// Servo runs from `trainingStart` towards random reference views, every control step one
/// sample (its criteria and the iterations still to go until the training rule held).
std::vector<viewgraph::CostSample> recordCostRuns(
    const ViewGraphScenario& scenario, const CostRunSettings& settings,
    CostRunStats* stats = nullptr, const std::function<void(int, int)>& progress = {});

/// One iteration of a global servo run, as an observer sees it (displays, the GUI's panel).
struct GlobalServoStep {
  int iteration = 0;       ///< 1-based (iterationsRun after this one)
  int reference = -1;      ///< the reference view servoed to now, -1 when none is matchable
  bool switched = false;   ///< the reference was taken this iteration (the first one too)
  bool evaluated = false;  ///< a switching evaluation ran this iteration
  /// The last switching evaluation so far (null before the first); valid during the call only.
  const viewgraph::SwitchEvaluation* lastEvaluation = nullptr;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< the camera's (oracle), this image's
};

struct GlobalServoSettings {
  viewgraph::SwitchingSettings switching;
  int maxIterations = 3000;
  std::uint64_t seed = 1;  ///< the camera's noise stream
  /// Called once per iteration after the switching step; returning false stops the run
  /// (failure "stopped"). Empty: the run is the same, number for number.
  std::function<bool(const GlobalServoStep&)> observer;
};

struct GlobalServoResult {
  bool converged = false;  ///< the local controller converged on the goal view
  int iterations = -1;     ///< iterations until then
  int iterationsRun = 0;
  std::vector<int> sequence;  ///< references taken, in order
  int switches = 0;
  int maxEntries = 0;   ///< most entries into one view (1 = none re-entered)
  int sparseViews = 0;  ///< references over a sparse region (the globe's oceans)
  double residualMm = 0.0, residualDeg = 0.0;  ///< oracle, at the end
  double msPerSwitchEvaluation = 0.0;
  std::string failure;
};

GlobalServoResult runGlobalServo(const ViewGraphScenario& scenario,
                                 const viewgraph::ReferenceViewGraph& graph,
                                 const viewgraph::GoalPlan& plan, const viewgraph::CostModel& model,
                                 const GlobalServoSettings& settings);

}  // namespace visnav::bench
