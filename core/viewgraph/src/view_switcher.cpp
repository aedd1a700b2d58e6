#include "visnav/viewgraph/view_switcher.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>

#include "visnav/viewgraph/viewgraph_error.h"

namespace visnav::viewgraph {

std::string toString(SwitchStrategy s) {
  switch (s) {
    case SwitchStrategy::FixedConvergence:
      return "fcrvs";
    case SwitchStrategy::DistanceBased:
      return "dbrvs";
    case SwitchStrategy::Optimal:
      break;
  }
  return "orvs";
}

SwitchStrategy parseSwitchStrategy(const std::string& name) {
  std::string n = name;
  for (auto& ch : n) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  for (const auto s :
       {SwitchStrategy::Optimal, SwitchStrategy::FixedConvergence, SwitchStrategy::DistanceBased})
    if (n == toString(s)) return s;
  throw ViewGraphError("switching strategy '" + name + "' is unknown (orvs, fcrvs or dbrvs)");
}

EdgeCost costModelEdgeCost(const CostModel& model, const geometry::CameraIntrinsics& camera,
                           const servo::GenericMomentsSettings& moments) {
  return [&model, camera, moments](const ReferenceView& from, const ReferenceView& to,
                                   const std::vector<vision::FeatureMatch>& m) {
    const ControlCriteria c =
        controlCriteria(from.image, to.image, m, camera, moments, model.ranges());
    return c.valid && withinRanges(c, model.ranges()) ? model.predict(c)
                                                      : std::numeric_limits<double>::infinity();
  };
}

ViewSwitcher::ViewSwitcher(const ReferenceViewGraph& graph, GoalPlan plan, const CostModel& model,
                           const geometry::CameraIntrinsics& camera,
                           servo::GenericMomentsSettings moments, FeatureMatcher matcher,
                           SwitchingSettings settings)
    : graph_(graph),
      plan_(std::move(plan)),
      model_(model),
      camera_(camera),
      moments_(moments),
      matcher_(std::move(matcher)),
      settings_(settings),
      convergence_(settings.convergenceFraction) {
  if (plan_.costToGoal.size() != graph_.size())
    throw ViewGraphError("view switcher: the plan covers " +
                         std::to_string(plan_.costToGoal.size()) + " views, the graph has " +
                         std::to_string(graph_.size()));
  if (settings_.strategy == SwitchStrategy::DistanceBased)
    for (const auto& v : graph_.views())
      if (!v.pose)
        throw ViewGraphError("view switcher: dbrvs needs every view's pose; view '" + v.name +
                             "' has none");
  if (settings_.strategy != SwitchStrategy::DistanceBased && !model_.trained())
    throw ViewGraphError("view switcher: " + toString(settings_.strategy) +
                         " needs a trained cost model");
}

SwitchCandidate ViewSwitcher::candidate(const ViewImage& current, int view) const {
  SwitchCandidate c;
  c.view = view;
  const ReferenceView& rv = graph_.view(view);
  const auto matches = matcher_(current, rv.image);
  c.matches = int(matches.size());
  if (c.matches < settings_.minMatches || !plan_.reachable(view)) {
    c.total = std::numeric_limits<double>::infinity();
    return c;
  }
  c.toGoal = plan_.costToGoal[std::size_t(view)];
  // A view the local controller cannot servo to from here (moments invalid) is no candidate.
  const ControlCriteria cc =
      controlCriteria(current, rv.image, matches, camera_, moments_, model_.ranges());
  if (!cc.valid) {
    c.total = std::numeric_limits<double>::infinity();
    return c;
  }
  if (settings_.strategy == SwitchStrategy::DistanceBased) {
    const Eigen::Isometry3d& goal = *graph_.view(plan_.goal).pose;
    const double angle = Eigen::AngleAxisd(rv.pose->linear().transpose() * goal.linear()).angle();
    c.total =
        (rv.pose->translation() - goal.translation()).norm() + settings_.distanceRadius * angle;
    return c;
  }
  if (!withinRanges(cc, model_.ranges())) {  // the model has not seen such a pair
    c.total = std::numeric_limits<double>::infinity();
    return c;
  }
  c.toView = model_.predict(cc);
  const double weight =
      settings_.hysteresis ? 1.0 + settings_.hopWeight * plan_.hops[std::size_t(view)] : 1.0;
  c.total = c.toView + c.toGoal * weight;
  return c;
}

std::vector<SwitchCandidate> ViewSwitcher::evaluate(const ViewImage& current,
                                                    bool everyView) const {
  std::vector<int> views;
  if (everyView || reference_ < 0) {
    for (int v = 0; v < int(graph_.size()); ++v) views.push_back(v);
  } else {
    views.push_back(reference_);
    for (const auto& nb : graph_.neighbours(reference_)) views.push_back(nb.view);
  }
  std::vector<SwitchCandidate> out;
  for (const int v : views) out.push_back(candidate(current, v));
  return out;
}

void ViewSwitcher::take(int view) {
  switched_ = view != reference_;
  reference_ = view;
  pending_ = -1;
  pendingCount_ = 0;
  invalidCycles_ = 0;
  convergence_.reset();
  if (switched_) sequence_.push_back(view);
}

double ViewSwitcher::totalOf(const std::vector<SwitchCandidate>& candidates, int view) {
  for (const auto& c : candidates)
    if (c.view == view) return c.total;
  return std::numeric_limits<double>::infinity();
}

int ViewSwitcher::maxEntries() const {
  std::map<int, int> n;
  int most = 0;
  for (const int v : sequence_) most = std::max(most, ++n[v]);
  return most;
}

int ViewSwitcher::update(const ViewImage& current) {
  switched_ = false;
  const int cycle = cycle_++;
  const auto bestOf = [](const std::vector<SwitchCandidate>& cs) {
    const SwitchCandidate* b = nullptr;
    for (const auto& c : cs)
      if (std::isfinite(c.total) && (!b || c.total < b->total)) b = &c;
    return b ? b->view : -1;
  };
  // The current reference lost (or none yet): choose at once over every view. Lost = fewer
  // than the minimum matches, or matches the local controller cannot use (moments invalid,
  // e.g. nearly collinear features): it would hold still there forever.
  // Invalid moments flicker with the matched subset: lost only after kInvalidCycles in a row.
  constexpr int kInvalidCycles = 3;
  bool lost = reference_ < 0;
  ControlCriteria toReference;  // the live criteria of the reference (FCRVS's rule reads them)
  if (!lost) {
    const auto& ref = graph_.view(reference_).image;
    const auto m = matcher_(current, ref);
    toReference = controlCriteria(current, ref, m, camera_, moments_, model_.ranges());
    invalidCycles_ = toReference.valid ? 0 : invalidCycles_ + 1;
    lost = int(m.size()) < settings_.minMatches || invalidCycles_ >= kInvalidCycles;
  }
  if (lost) {
    SwitchEvaluation ev{cycle, reference_, -1, false, evaluate(current, true)};
    ev.best = bestOf(ev.candidates);
    if (ev.best >= 0)
      take(ev.best);
    else
      reference_ = -1;  // nothing to servo to: hold still and look again next cycle
    ev.switched = switched_;
    evaluations_.push_back(std::move(ev));
    if (settings_.strategy == SwitchStrategy::FixedConvergence && reference_ >= 0)
      staticPath_ = plan_.pathFrom(reference_);
    return reference_;
  }
  // At the goal view nothing is cheaper: stay until it is lost.
  if (reference_ == plan_.goal) return reference_;
  if (settings_.strategy == SwitchStrategy::FixedConvergence) {
    if (toReference.valid && convergence_.update(toReference.errors)) {
      const auto it = std::find(staticPath_.begin(), staticPath_.end(), reference_);
      const int next = it != staticPath_.end() && it + 1 != staticPath_.end()
                           ? *(it + 1)
                           : plan_.next[std::size_t(reference_)];
      if (next >= 0) take(next);
    }
    return reference_;
  }
  // ORVS: has the run to the reference met the training rule (the view is reached)?
  const bool reached = settings_.strategy == SwitchStrategy::Optimal && settings_.handOverReached &&
                       toReference.valid && convergence_.update(toReference.errors);
  if (cycle % std::max(1, settings_.evaluationPeriod) != 0) return reference_;
  // DBRVS looks at every view (it knows where they are); the others at the graph's neighbours.
  SwitchEvaluation ev{cycle, reference_, -1, false,
                      evaluate(current, settings_.strategy == SwitchStrategy::DistanceBased)};
  // ORVS with hysteresis does not go back to a view it has left: two views of equal cost to the
  // goal (mirror images about the arm's plane) could otherwise take turns being the cheaper.
  if (settings_.strategy == SwitchStrategy::Optimal && settings_.hysteresis)
    for (auto& c : ev.candidates)
      if (c.view != reference_ &&
          std::find(sequence_.begin(), sequence_.end(), c.view) != sequence_.end())
        c.total = std::numeric_limits<double>::infinity();
  ev.best = bestOf(ev.candidates);
  // A tie keeps the reference (symmetric views are equally far from the goal).
  const double bestTotal = totalOf(ev.candidates, ev.best);
  if (ev.best >= 0 && totalOf(ev.candidates, reference_) <= bestTotal + 1e-6) ev.best = reference_;
  if (ev.best >= 0 && ev.best != reference_) {
    const bool confirmed = settings_.strategy == SwitchStrategy::DistanceBased ||
                           !settings_.hysteresis ||
                           (ev.best == pending_ && pendingCount_ + 1 >= settings_.confirmations);
    if (confirmed) {
      take(ev.best);
    } else {
      pendingCount_ = ev.best == pending_ ? pendingCount_ + 1 : 1;
      pending_ = ev.best;
    }
  } else {
    pending_ = -1;
    pendingCount_ = 0;
    // A reached view that no candidate beats (e.g. none lies within the cost model's ranges)
    // hands over to its planned successor: else the camera would hold at an intermediate view.
    if (reached && plan_.next[std::size_t(reference_)] >= 0)
      take(plan_.next[std::size_t(reference_)]);
  }
  ev.switched = switched_;
  evaluations_.push_back(std::move(ev));
  return reference_;
}

}  // namespace visnav::viewgraph
