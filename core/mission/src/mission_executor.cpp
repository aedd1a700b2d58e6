#include "visnav/mission/mission_executor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "visnav/navigation/navigation_error.h"

namespace visnav::mission {

namespace {

std::string policyName(const store::FailurePolicy& p) {
  switch (p.kind) {
    case store::FailurePolicy::Kind::Retry:
      return "retry " + std::to_string(p.retries);
    case store::FailurePolicy::Kind::Wait:
      return "wait " + std::to_string(p.waitSeconds) + " s";
    case store::FailurePolicy::Kind::Replan:
      return "replan";
    case store::FailurePolicy::Kind::Abort:
      return "abort";
  }
  return "?";
}

/// The map without the edges `excluded` (replanning around a failed edge).
navigation::TopologicalGraph without(const navigation::TopologicalGraph& g,
                                     const std::vector<std::int64_t>& excluded) {
  store::MapGraph m = g.map();
  std::erase_if(m.edges, [&](const store::EdgeRecord& e) {
    return std::find(excluded.begin(), excluded.end(), e.id) != excluded.end();
  });
  return navigation::TopologicalGraph(std::move(m));
}

std::string fixed(double value, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::string degrees(double rad) {
  return fixed(rad * 180.0 / 3.14159265358979, 1);
}

}  // namespace

MissionExecutor::MissionExecutor(navigation::TopologicalGraph graph,
                                 std::shared_ptr<EdgeBehaviourFactory> factory,
                                 MissionSettings settings)
    : graph_(std::move(graph)), factory_(std::move(factory)), settings_(settings) {
  if (!factory_) throw navigation::NavigationError("mission executor: no edge behaviour factory");
}

// ---- operator commands -------------------------------------------------------------------------

void MissionExecutor::launch(std::vector<std::int64_t> goals) {
  if (goals.empty()) throw navigation::NavigationError("mission: launch needs at least one goal");
  for (auto g : goals)
    if (!graph_.contains(g))
      throw navigation::NavigationError("mission: goal node " + std::to_string(g) +
                                        " is not in map '" + graph_.map().map.name + "'");
  pending_.push_back(Pending{Pending::Kind::Launch, std::move(goals)});
}

void MissionExecutor::enqueue(std::int64_t goal) {
  if (!graph_.contains(goal))
    throw navigation::NavigationError("mission: goal node " + std::to_string(goal) +
                                      " is not in map '" + graph_.map().map.name + "'");
  pending_.push_back(Pending{Pending::Kind::Enqueue, {goal}});
}

void MissionExecutor::pause() {
  pending_.push_back(Pending{Pending::Kind::Pause});
}
void MissionExecutor::resume() {
  pending_.push_back(Pending{Pending::Kind::Resume});
}
void MissionExecutor::abort(std::string why) {
  pending_.push_back(Pending{Pending::Kind::Abort, {}, std::move(why)});
}
void MissionExecutor::relocalize(std::int64_t node) {
  if (node != 0 && !graph_.contains(node))
    throw navigation::NavigationError("mission: node " + std::to_string(node) + " is not in map '" +
                                      graph_.map().map.name + "'");
  pending_.push_back(Pending{Pending::Kind::Relocalize, {}, {}, node});
}
void MissionExecutor::reportFault(std::string why) {
  pending_.push_back(Pending{Pending::Kind::Fault, {}, std::move(why)});
}

// ---- helpers -----------------------------------------------------------------------------------

void MissionExecutor::event(const MissionInput& in, MissionCommand& out, EventLevel level,
                            std::string text) {
  MissionEvent e{in.time, level, std::move(text)};
  status_.events.push_back(e);
  out.newEvents.push_back(std::move(e));
}

void MissionExecutor::enter(MissionState next, const MissionInput& in, MissionCommand& out,
                            std::string reason, EventLevel level) {
  const auto prev = status_.state;
  event(in, out, level,
        std::string(stateName(prev)) + " -> " + std::string(stateName(next)) +
            (reason.empty() ? "" : ": " + reason));
  status_.state = next;
  status_.reason = std::move(reason);
  stateStart_ = in.time;
  // Paused keeps the stack (the task only disables it, so behaviour memory survives).
  if (!isDriving(next) && next != MissionState::Paused) setStack(nullptr, out);
  if (isTerminal(next)) finishRun(in, out);
}

void MissionExecutor::setStack(std::shared_ptr<navigation::SubsumptionArbiter> stack,
                               MissionCommand& out) {
  if (stack == stack_) return;
  stack_ = std::move(stack);
  out.stackChanged = true;
  out.stack = stack_;
}

std::string MissionExecutor::legName(int leg) const {
  if (!route_ || leg < 0 || leg >= static_cast<int>(route_->legs.size())) return "no edge";
  const auto& l = route_->legs[static_cast<std::size_t>(leg)];
  return "edge " + std::to_string(leg + 1) + " of " + std::to_string(route_->legs.size()) + " (" +
         graph_.describe(l.from) + " -> " + graph_.describe(l.to) + ")";
}

double MissionExecutor::legLength(const navigation::RouteLeg& leg) const {
  const auto& a = graph_.node(leg.from).pose;
  const auto& b = graph_.node(leg.to).pose;
  return std::max(0.1, std::hypot(b.x - a.x, b.z - a.z));  // taught odometry, display only
}

std::optional<std::int64_t> MissionExecutor::recognisedNode(
    const navigation::LocalizationStatus& s) const {
  using navigation::LocalizationState;
  if (s.state == LocalizationState::AtNode) return s.node;
  if (s.state == LocalizationState::OnEdge)
    return s.progress.value_or(0.0) > 0.5 ? s.edgeTo : s.edgeFrom;
  return std::nullopt;
}

// ---- runs --------------------------------------------------------------------------------------

void MissionExecutor::startRun(const MissionInput& in, MissionCommand& out,
                               bool fromGoalOfLastRun) {
  status_.goal = status_.queue.front();
  status_.queue.erase(status_.queue.begin());
  status_.events.clear();
  status_.numbers = {};
  status_.route.clear();
  status_.leg = -1;
  status_.legs = 0;
  status_.legsDone = 0;
  status_.replans = 0;
  status_.edgeProgress = status_.routeProgress = 0.0;
  status_.etaSeconds.reset();
  route_.reset();
  excludedEdges_.clear();
  lostSince_.reset();
  waitUntil_.reset();
  runStart_ = in.time;
  factory_->beginRun();
  out.runStarted = true;
  event(in, out, EventLevel::Info, "mission to " + graph_.describe(status_.goal));
  if (fromGoalOfLastRun) {
    status_.state = MissionState::Planning;
    stateStart_ = in.time;
    plan(lastGoalReached_, in, out);
  } else {
    enter(MissionState::Localizing, in, out, "waiting for a recognised node");
  }
}

void MissionExecutor::finishRun(const MissionInput& in, MissionCommand& out) {
  status_.numbers.durationSeconds = in.time - runStart_;
  if (status_.state == MissionState::Done) lastGoalReached_ = status_.goal;
  FinishedRun r;
  r.goal = status_.goal;
  r.state = status_.state;
  r.numbers = status_.numbers;
  r.reason = status_.reason;
  r.events = status_.events;
  r.startTime = runStart_;
  status_.etaSeconds.reset();
  if (status_.state == MissionState::Aborted) status_.queue.clear();
  out.finished = std::move(r);
}

// ---- planning and legs -------------------------------------------------------------------------

void MissionExecutor::plan(std::int64_t from, const MissionInput& in, MissionCommand& out) {
  const auto g = excludedEdges_.empty() ? graph_ : without(graph_, excludedEdges_);
  auto result = navigation::planRoute(g, from, status_.goal);
  if (!result.ok()) {
    enter(MissionState::Failed, in, out, result.error, EventLevel::Fault);
    return;
  }
  route_ = std::move(result.route);
  status_.route = route_->nodes();
  status_.legs = static_cast<int>(route_->legs.size());
  status_.legsDone = 0;
  event(in, out, EventLevel::Info,
        "route from " + graph_.describe(from) + ": " + std::to_string(status_.legs) + " edge(s)");
  if (route_->legs.empty()) {
    startFinalHoming(in, out);
  } else {
    startLeg(0, in, out);
  }
}

void MissionExecutor::startLeg(int leg, const MissionInput& in, MissionCommand& out) {
  const auto& l = route_->legs[static_cast<std::size_t>(leg)];
  const bool same = status_.state == MissionState::Traversing && status_.leg == leg;
  if (!same) {
    status_.edgeAttempt = 1;
    waitedThisLeg_ = false;
  }
  stall_.reset();
  status_.leg = leg;
  status_.edgeFrom = l.from;
  status_.edgeTo = l.to;
  status_.behaviours = l.behaviours;
  status_.edgeProgress = 0.0;
  legStartDistance_ = status_.numbers.distanceMetres;
  arrival_.reset(in.odometry, legLength(l));
  waitUntil_.reset();
  lostSince_.reset();
  std::string set;
  for (const auto& b : l.behaviours) set += (set.empty() ? "" : ", ") + b;
  enter(MissionState::Traversing, in, out,
        legName(leg) + " [" + set + "]" +
            (status_.edgeAttempt > 1 ? ", attempt " + std::to_string(status_.edgeAttempt) : ""));
  auto stack = factory_->edgeStack(l, graph_.node(l.to).type);
  if (!stack.arbiter) {
    legFailed(in, out, "no layer stack: " + stack.reason);
    return;
  }
  setStack(std::move(stack.arbiter), out);
}

void MissionExecutor::startFinalHoming(const MissionInput& in, MissionCommand& out) {
  status_.leg = -1;
  status_.edgeFrom = status_.edgeTo = 0;
  status_.behaviours = {"homing"};
  status_.edgeProgress = 0.0;
  lostSince_.reset();
  enter(MissionState::FinalHoming, in, out, "on " + graph_.describe(status_.goal));
  auto stack = factory_->finalHomingStack(graph_.node(status_.goal));
  if (!stack.arbiter) {
    // Without a homing stack, arrival can only be confirmed by localization (stepFinalHoming).
    event(in, out, EventLevel::Warning, "no final homing stack: " + stack.reason);
    status_.behaviours.clear();
    setStack(nullptr, out);
    return;
  }
  setStack(std::move(stack.arbiter), out);
}

void MissionExecutor::legFailed(const MissionInput& in, MissionCommand& out,
                                const std::string& why) {
  const auto& l = route_->legs[static_cast<std::size_t>(status_.leg)];
  const auto& p = l.failurePolicy;
  event(in, out, EventLevel::Warning,
        legName(status_.leg) + " failed: " + why + " (failure policy " + policyName(p) + ")");
  setStack(nullptr, out);
  using K = store::FailurePolicy::Kind;
  switch (p.kind) {
    case K::Abort:
      enter(MissionState::Aborted, in, out,
            "failure policy abort: " + legName(status_.leg) + ": " + why, EventLevel::Fault);
      return;
    case K::Retry:
      if (status_.edgeAttempt <= p.retries) {
        ++status_.edgeAttempt;
        startLeg(status_.leg, in, out);
        return;
      }
      replan(in, out, why + "; " + std::to_string(p.retries) + " retries used");
      return;
    case K::Wait:
      if (!waitedThisLeg_) {
        waitedThisLeg_ = true;
        waitUntil_ = in.time + p.waitSeconds;
        event(in, out, EventLevel::Info,
              "waiting " + std::to_string(p.waitSeconds) + " s for the way to clear");
        return;
      }
      enter(MissionState::Failed, in, out,
            "failure policy wait: " + legName(status_.leg) + " failed again after waiting: " + why,
            EventLevel::Fault);
      return;
    case K::Replan:
      replan(in, out, why);
      return;
  }
}

void MissionExecutor::replan(const MissionInput& in, MissionCommand& out, const std::string& why) {
  const auto& l = route_->legs[static_cast<std::size_t>(status_.leg)];
  if (status_.replans >= settings_.maxReplans) {
    enter(MissionState::Failed, in, out,
          legName(status_.leg) + ": " + why + "; " + std::to_string(settings_.maxReplans) +
              " replans used",
          EventLevel::Fault);
    return;
  }
  ++status_.replans;
  excludedEdges_.push_back(l.edgeId);
  std::int64_t from = l.from;
  if (in.localization && in.localization->state == navigation::LocalizationState::AtNode)
    from = in.localization->node;
  enter(MissionState::Planning, in, out,
        "replan " + std::to_string(status_.replans) + " without edge " + std::to_string(l.edgeId) +
            " from " + graph_.describe(from));
  plan(from, in, out);
}

// ---- the step ----------------------------------------------------------------------------------

void MissionExecutor::applyCommands(const MissionInput& in, MissionCommand& out) {
  auto cmds = std::move(pending_);
  pending_.clear();
  for (const auto& c : cmds) {
    using K = Pending::Kind;
    const auto s = status_.state;
    const bool active = s != MissionState::Idle && !isTerminal(s);
    switch (c.kind) {
      case K::Launch:
        if (active) enter(MissionState::Aborted, in, out, "replaced by a new launch");
        status_.queue = c.goals;
        startRun(in, out, false);
        break;
      case K::Enqueue:
        status_.queue.push_back(c.goals.front());
        if (!active) startRun(in, out, false);
        break;
      case K::Pause:
        if (active && s != MissionState::Paused && s != MissionState::EStopped)
          pauseFor(in, out, "operator pause", EventLevel::Info);
        break;
      case K::Fault:
        event(in, out, EventLevel::Fault, c.why);
        if (active && s != MissionState::Paused && s != MissionState::EStopped &&
            s != MissionState::Lost && s != MissionState::AwaitingOperator)
          pauseFor(in, out, c.why, EventLevel::Fault);
        break;
      case K::Resume:
        if (s == MissionState::Paused && !in.safeStop.empty()) {
          // The operator confirms only once the fault is gone (the engine cleared its stop).
          event(in, out, EventLevel::Warning,
                "resume refused: the safe stop is still latched (" + in.safeStop + ")");
        } else if (s == MissionState::Paused) {
          const double paused = in.time - pausedAt_;
          const auto back = status_.interrupted;
          enter(back, in, out, "operator resume after " + std::to_string(paused) + " s");
          stateStart_ = startBeforePause_ + paused;  // timeouts do not count the pause
          if (waitUntil_) *waitUntil_ += paused;
          if (lostSince_) *lostSince_ += paused;
        } else if (s == MissionState::EStopped) {
          if (in.emergencyStopped) {
            event(in, out, EventLevel::Warning, "resume refused: the e-stop is still latched");
          } else {
            enter(MissionState::Localizing, in, out, "e-stop released: relocalizing");
            out.relocalize = RelocalizeRequest{0};
            relocalizeSequence_ = in.localization ? in.localization->sequence : 0;
          }
        }
        break;
      case K::Abort:
        if (active) enter(MissionState::Aborted, in, out, c.why, EventLevel::Warning);
        status_.queue.clear();
        break;
      case K::Relocalize: {
        out.relocalize = RelocalizeRequest{c.node};
        const std::string what = c.node == 0
                                     ? "operator: relocalize here"
                                     : "operator: the robot is at " + graph_.describe(c.node);
        if (s == MissionState::AwaitingOperator || s == MissionState::Lost) {
          relocalizeSequence_ = in.localization ? in.localization->sequence : 0;
          enter(MissionState::Localizing, in, out, what);
        } else {
          event(in, out, EventLevel::Info, what);
        }
        break;
      }
    }
  }
}

void MissionExecutor::pauseFor(const MissionInput& in, MissionCommand& out, std::string why,
                               EventLevel level) {
  status_.interrupted = status_.state;
  pausedAt_ = in.time;
  startBeforePause_ = stateStart_;
  enter(MissionState::Paused, in, out, std::move(why), level);
}

std::optional<std::string> MissionExecutor::odometryFault(const MissionInput& in) {
  std::optional<std::string> why;
  odometryJumped_ = false;
  if (lastOdometry_) {
    const double d = geometry::distance(*lastOdometry_, in.odometry);
    const double turn = std::abs(geometry::wrapAngle(in.odometry.theta - lastOdometry_->theta));
    if (settings_.odometryJumpMetres > 0.0 && d > settings_.odometryJumpMetres) {
      odometryJumped_ = true;
      why = "odometry jumped " + fixed(d, 3) + " m between two samples (limit " +
            fixed(settings_.odometryJumpMetres, 3) + " m)";
    } else if (settings_.odometryJumpRadians > 0.0 && turn > settings_.odometryJumpRadians) {
      odometryJumped_ = true;
      why = "odometry heading jumped " + fixed(turn, 3) + " rad between two samples (limit " +
            fixed(settings_.odometryJumpRadians, 3) + " rad)";
    }
  }
  staleNow_ = false;
  if (in.odometryStamp) {
    if (!lastStamp_ || *in.odometryStamp > *lastStamp_) {
      lastStamp_ = *in.odometryStamp;
      stampAdvancedAt_ = in.time;
      staleReported_ = false;
    }
    const double silent = in.time - stampAdvancedAt_;
    if (settings_.odometryStaleSeconds > 0.0 && !staleReported_ &&
        silent > settings_.odometryStaleSeconds) {
      staleNow_ = true;
      if (!why)
        why = "odometry stale: no new sample for " + fixed(silent, 2) + " s (limit " +
              fixed(settings_.odometryStaleSeconds, 2) + " s)";
    }
  }
  return why;
}

void MissionExecutor::checkFaults(const MissionInput& in, MissionCommand& out) {
  const auto s = status_.state;
  if (s == MissionState::Idle || isTerminal(s)) return;
  // Odometry the robot was driving on cannot be trusted: stop and relocalize (sec. 3.1: the
  // topological position comes from the views, not from odometry).
  const bool drivingOrPausedDriving =
      isDriving(s) || (s == MissionState::Paused && isDriving(status_.interrupted));
  if (odometryFault_ && drivingOrPausedDriving) {
    if (staleNow_) staleReported_ = true;
    if (s != MissionState::Paused) status_.interrupted = s;
    enter(MissionState::Lost, in, out, *odometryFault_ + ": stop and relocalize",
          EventLevel::Fault);
    status_.relocalizationAttempt = 0;
    return;  // stepLost (below) makes the first relocalization request
  }
  // The engine stopped the robot for a fault (frozen camera, silent device, store failure):
  // the mission pauses where it was; resuming needs the fault gone and the operator.
  if (!in.safeStop.empty() && s != MissionState::Paused && s != MissionState::EStopped &&
      s != MissionState::Lost && s != MissionState::AwaitingOperator)
    pauseFor(in, out,
             in.safeStop.rfind("safe stop", 0) == 0 ? in.safeStop : "safe stop: " + in.safeStop,
             EventLevel::Fault);
}

MissionCommand MissionExecutor::step(const MissionInput& in) {
  MissionCommand out;
  status_.time = in.time;
  const bool active0 = status_.state != MissionState::Idle && !isTerminal(status_.state);
  odometryFault_ = odometryFault(in);
  if (lastOdometry_ && active0 && status_.state != MissionState::Paused && !odometryJumped_)
    status_.numbers.distanceMetres += geometry::distance(*lastOdometry_, in.odometry);
  lastOdometry_ = in.odometry;

  // A finished run hands over to the next queued goal one step later, so the terminal state
  // is observable.
  if (isTerminal(status_.state) && !status_.queue.empty() && pending_.empty())
    startRun(in, out, status_.state == MissionState::Done);
  applyCommands(in, out);

  const auto s = status_.state;
  const bool active = s != MissionState::Idle && !isTerminal(s);
  if (active && in.emergencyStopped && s != MissionState::EStopped) {
    status_.interrupted = s == MissionState::Paused ? status_.interrupted : s;
    enter(MissionState::EStopped, in, out, "emergency stop", EventLevel::Warning);
  }
  checkFaults(in, out);
  if (isDriving(status_.state) && in.minTtc &&
      (!status_.numbers.minTtcSeconds || *in.minTtc < *status_.numbers.minTtcSeconds))
    status_.numbers.minTtcSeconds = *in.minTtc;

  switch (status_.state) {
    case MissionState::Localizing:
      stepLocalizing(in, out);
      break;
    case MissionState::Planning:
      break;  // plan() runs on entry
    case MissionState::Traversing:
      stepTraversing(in, out);
      break;
    case MissionState::FinalHoming:
      stepFinalHoming(in, out);
      break;
    case MissionState::Lost:
      stepLost(in, out);
      break;
    default:
      break;
  }
  updateProgress(in);
  out.drive = isDriving(status_.state) && stack_ && !waitUntil_;
  return out;
}

void MissionExecutor::stepLocalizing(const MissionInput& in, MissionCommand& out) {
  const auto& loc = in.localization;
  if (loc && loc->sequence > relocalizeSequence_) {
    if (auto n = recognisedNode(*loc)) {
      relocalizeSequence_ = 0;
      const auto& h = loc->headingToNode;  // measured at a node only
      enter(MissionState::Planning, in, out,
            "localized: " + loc->describe() +
                (h ? ", turned " + degrees(*h) + " deg from its taught view" : ""));
      factory_->localizedAt(*n, in.odometry, h);
      plan(*n, in, out);
      return;
    }
  }
  if (in.time - stateStart_ > settings_.localizeTimeout) {
    status_.interrupted = MissionState::Localizing;
    enter(MissionState::Lost, in, out,
          "no node recognised within " + std::to_string(settings_.localizeTimeout) + " s",
          EventLevel::Warning);
    status_.relocalizationAttempt = 0;
    stepLost(in, out);
  }
}

bool MissionExecutor::lostTooLong(const MissionInput& in) {
  if (!in.localization || in.localization->state != navigation::LocalizationState::Lost) {
    lostSince_.reset();
    return false;
  }
  if (!lostSince_) lostSince_ = in.time;
  return in.time - *lostSince_ >= settings_.lostGrace;
}

void MissionExecutor::stepTraversing(const MissionInput& in, MissionCommand& out) {
  if (waitUntil_) {
    if (in.time < *waitUntil_) return;
    waitUntil_.reset();
    event(in, out, EventLevel::Info, "waited; trying " + legName(status_.leg) + " again");
    ++status_.edgeAttempt;
    startLeg(status_.leg, in, out);
    return;
  }
  if (lostTooLong(in)) {
    status_.interrupted = MissionState::Traversing;
    enter(MissionState::Lost, in, out, "localization LOST on " + legName(status_.leg),
          EventLevel::Warning);
    status_.relocalizationAttempt = 0;
    stepLost(in, out);
    return;
  }
  const auto& l = route_->legs[static_cast<std::size_t>(status_.leg)];
  bool arrived = false;
  std::string how;
  if (in.decision) {
    const auto& d = *in.decision;
    if (!d.fault.empty()) {
      legFailed(in, out, d.fault);
      return;
    }
    if (d.winner >= 0 && d.output.progress == navigation::BehaviourProgress::Failed) {
      legFailed(in, out, d.describe());
      return;
    }
    if (d.winner >= 0 && d.output.progress == navigation::BehaviourProgress::Done) {
      arrived = true;
      how = d.describe();
    }
  }
  arrival_.observe(settings_, in.decision, in.time);
  // Every turn is applied; only the ones the log's 0.1 deg can show are written (a run logged
  // "turned by 0.0 deg" twice a second while it stood at a node).
  if (const auto turn = in.localization
                            ? factory_->localizationSeen(*in.localization, in.odometry, in.time)
                            : std::nullopt;
      turn && std::abs(*turn) >= 0.05 * std::numbers::pi / 180.0)
    event(in, out, EventLevel::Info,
          "course frame turned by " + degrees(*turn) + " deg at " +
              graph_.describe(in.localization->node));
  if (!arrived && settings_.arriveOnLocalization && in.localization) {
    const auto& loc = *in.localization;
    const bool atTarget = loc.state == navigation::LocalizationState::AtNode && loc.node == l.to;
    const auto next = status_.leg + 1;
    const bool onNext = next < status_.legs && loc.state == navigation::LocalizationState::OnEdge &&
                        loc.edgeFrom == l.to &&
                        loc.edgeTo == route_->legs[static_cast<std::size_t>(next)].to;
    if (atTarget || onNext) {
      const auto v = arrival_.recognised(settings_, in.decision, in.time, in.odometry,
                                         factory_->nodeSeenFrom(l.to, in.odometry));
      if (v.take) {
        arrived = true;
        how = "localization: " + loc.describe() + v.how;
      } else if (!v.note.empty()) {
        event(in, out, EventLevel::Info,
              "localization says " + loc.describe() + " on " + legName(status_.leg) + " " + v.note);
      }
    }
  }
  if (arrived) {
    event(in, out, EventLevel::Info, legName(status_.leg) + " done (" + how + ")");
    status_.legsDone = status_.leg + 1;
    if (status_.leg + 1 < status_.legs) {
      startLeg(status_.leg + 1, in, out);
    } else {
      startFinalHoming(in, out);
    }
    return;
  }
  if (const auto why = stall_.observe(settings_, in.decision, in.time, in.odometry)) {
    legFailed(in, out, *why);
    return;
  }
  if (in.time - stateStart_ > settings_.edgeTimeout)
    legFailed(in, out, "not done within " + std::to_string(settings_.edgeTimeout) + " s");
}

void MissionExecutor::stepFinalHoming(const MissionInput& in, MissionCommand& out) {
  if (lostTooLong(in) && stack_) {
    status_.interrupted = MissionState::FinalHoming;
    enter(MissionState::Lost, in, out, "localization LOST during the final homing",
          EventLevel::Warning);
    status_.relocalizationAttempt = 0;
    stepLost(in, out);
    return;
  }
  if (stack_ && in.decision) {
    const auto& d = *in.decision;
    if (!d.fault.empty() ||
        (d.winner >= 0 && d.output.progress == navigation::BehaviourProgress::Failed)) {
      enter(MissionState::Failed, in, out, "final homing failed: " + d.describe(),
            EventLevel::Fault);
      return;
    }
    if (d.winner >= 0 && d.output.progress == navigation::BehaviourProgress::Done) {
      enter(MissionState::Done, in, out,
            "arrived at " + graph_.describe(status_.goal) + " (" + d.describe() + ")");
      return;
    }
  }
  if (!stack_ && in.localization &&
      in.localization->state == navigation::LocalizationState::AtNode &&
      in.localization->node == status_.goal) {
    enter(MissionState::Done, in, out,
          "at " + graph_.describe(status_.goal) + " by localization only (no final homing)",
          EventLevel::Warning);
    return;
  }
  if (in.time - stateStart_ > settings_.finalHomingTimeout)
    enter(MissionState::Failed, in, out,
          "final homing not done within " + std::to_string(settings_.finalHomingTimeout) + " s",
          EventLevel::Fault);
}

void MissionExecutor::stepLost(const MissionInput& in, MissionCommand& out) {
  const auto& loc = in.localization;
  if (status_.relocalizationAttempt > 0 && loc && loc->sequence > relocalizeSequence_) {
    if (auto n = recognisedNode(*loc)) {
      enter(MissionState::Planning, in, out, "relocalized: " + loc->describe());
      plan(*n, in, out);
      return;
    }
  }
  const bool timedOut =
      status_.relocalizationAttempt == 0 || in.time - stateStart_ > settings_.relocalizationTimeout;
  if (!timedOut) return;
  if (status_.relocalizationAttempt >= settings_.relocalizationAttempts) {
    enter(MissionState::AwaitingOperator, in, out,
          std::to_string(settings_.relocalizationAttempts) +
              " relocalization attempts failed; say where the robot is",
          EventLevel::Warning);
    return;
  }
  ++status_.relocalizationAttempt;
  stateStart_ = in.time;
  out.relocalize = RelocalizeRequest{0};
  relocalizeSequence_ = loc ? loc->sequence : 0;
  event(in, out, EventLevel::Info,
        "relocalization attempt " + std::to_string(status_.relocalizationAttempt) + " of " +
            std::to_string(settings_.relocalizationAttempts));
}

}  // namespace visnav::mission
