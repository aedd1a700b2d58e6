#include "visnav/navigation/door_passing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core/mat.hpp>

#include "door_frame_geometry.h"
#include "visnav/navigation/door_detector.h"
#include "visnav/navigation/door_ekf.h"
#include "visnav/navigation/door_opening_check.h"
#include "visnav/vision/perception_pipeline.h"

namespace visnav::navigation {

using door::DoorFrame;
using door::PoseInDoor;
using geometry::RobotPose;
using geometry::wrapAngle;

const char* doorPassingPhaseName(DoorPassingPhase p) {
  switch (p) {
    case DoorPassingPhase::Search:
      return "search";
    case DoorPassingPhase::Localise:
      return "localise";
    case DoorPassingPhase::Approach:
      return "approach";
    case DoorPassingPhase::Turn:
      return "turn";
    case DoorPassingPhase::Verify:
      return "verify";
    case DoorPassingPhase::Pass:
      return "pass";
    case DoorPassingPhase::Done:
      return "done";
    case DoorPassingPhase::Failed:
      return "failed";
  }
  return "?";
}

namespace {

/// Azimuths beyond this (rad) put the door at the side: the robot drives parallel to the
/// corridor (the thesis's approach); closer to straight ahead it faces the door.
constexpr double kSideBearing = 0.8;
/// A door ahead nearer than this (m, to its centre) is backed off from before the pass: the omni
/// loses the lintel about 1.56 m from a post (docs/navigation.md "Doors"), and the line of
/// sight is taken from detections made farther out.
constexpr double kFacingRange = 1.8;
/// A door whose centre is this far (m) from the robot's line of travel is at the side.
constexpr double kSideOffset = 0.6;
/// ... and seen at least this obliquely (rad between the line of sight and the door normal; one
/// detection's range places an oblique door's posts poorly, so beyond kFarSideOffset the offset
/// alone decides).
constexpr double kSideOblique = 0.87;
constexpr double kFarSideOffset = 1.0;
/// Nearer than this (m, robot centre to the post) the omni no longer sees the lintel: the
/// detector is not run (the EKF tracks on odometry; sec. 3.2 c).
constexpr double kMinDetectRange = 1.5;
constexpr double kMaxBackOff = 0.9;  ///< m backed off a door ahead (not seen, or too near)
/// m: a triangulated door this much wider or narrower than the detections is refused.
constexpr double kMaxWidthDisagreement = 0.25;
constexpr double kSearchDistance = 4.0;  ///< m driven along the corridor without a door: Failed

/// The detector's defaults (door_detector.h, as measured on the labelled door set) but 8 views:
/// with 12, room 0 -> corridor (test_door_passing roomToCorridor) ends "door closed", the door
/// placed 0.3 m too far behind the open leaf (docs/navigation.md "Doors", 2026-12-14).
OmniDoorDetector::Options passingDetectorOptions() {
  OmniDoorDetector::Options o;
  o.views = 8;
  return o;
}

double clampAbs(double v, double m) {
  return std::clamp(v, -m, m);
}

}  // namespace

struct DoorPassing::Impl {
  Impl(const geometry::ParabolicOmniModel& omni, double height, DoorPassingSettings s)
      : settings(s),
        omniModel(omni),
        omniHeight(height),
        detector(omni, height, passingDetectorOptions()),
        ekf() {}

  DoorPassingSettings settings;
  geometry::ParabolicOmniModel omniModel;
  double omniHeight;
  OmniDoorDetector detector;
  DoorEkf ekf;
  DoorOpeningCheck check;

  DoorPassingPhase phase = DoorPassingPhase::Search;
  std::string reason;
  std::optional<double> startTime;
  RobotPose startPose, phaseStartPose, lastPose;
  double travelled = 0.0, phaseTravelled = 0.0, backedOff = 0.0;
  std::vector<double> detectedWidths;  ///< of the matched detections, for the EKF's sanity
  int triangulationResets = 0;
  std::string lastReset;
  std::optional<std::uint64_t> lastOmni;
  std::uint64_t lastPerception = 0;
  std::optional<DoorFrame> mono;  ///< from the newest matched detection
  int detections = 0;
  /// Decided at the first sight: the door is at the side of the robot's path (the corridor:
  /// EKF, approach parallel, turn 90 deg) or ahead (the robot faces it: posts-symmetric servo).
  std::optional<bool> doorAtSide;
  Eigen::Vector2d aimFrom{0, 0};  ///< robot position at the newest matched detection
  double approachLine = -1.2;
  BehaviourOutput held;  ///< Done / Failed: repeated

  void setPhase(DoorPassingPhase p, const RobotPose& pose) {
    phase = p;
    phaseStartPose = pose;
    phaseTravelled = 0.0;
  }

  std::optional<DoorFrame> tracked() const {
    if (doorAtSide && !*doorAtSide && mono) {
      // Facing the door: the centre line is the line of sight from the newest detection
      // through the door centre; keeping the robot on it keeps the posts symmetric in the omni
      // view (sec. 3.2 c), whatever the range error of a single detection.
      DoorFrame d = *mono;
      const Eigen::Vector2d los = d.centre - aimFrom;
      if (los.norm() > 0.2) d.normal = los.normalized();
      return d;
    }
    if (const auto e = ekf.estimate()) {
      DoorFrame d;
      d.centre = e->centreInOdometry;
      d.normal = e->normalInOdometry;
      d.width = e->width;
      return d;
    }
    return mono;
  }

  /// Expected azimuth of the door now (robot frame), from the settings and the odometry.
  /// The expected door centre in the odometry frame: given (the course frame), or from the
  /// bearing and distance at the start; nullopt when only a bearing (or nothing) is known.
  std::optional<Eigen::Vector2d> expectedDoor() const {
    if (settings.expectedDoorAt)
      return Eigen::Vector2d(settings.expectedDoorAt->x, settings.expectedDoorAt->z);
    if (!settings.expectedBearing || !settings.expectedDistance) return std::nullopt;
    return Eigen::Vector2d(startPose.x, startPose.z) +
           *settings.expectedDistance *
               door::forwardOf(startPose.theta + *settings.expectedBearing);
  }

  std::optional<double> expectedAzimuth(const RobotPose& r) const {
    if (const auto p = expectedDoor()) return door::azimuthOf(*p, r);
    if (!settings.expectedBearing) return std::nullopt;
    return wrapAngle(startPose.theta + *settings.expectedBearing - r.theta);
  }

  std::optional<double> expectedRange(const RobotPose& r) const {
    if (const auto p = expectedDoor()) return (*p - Eigen::Vector2d(r.x, r.z)).norm();
    return std::nullopt;
  }

  /// The detection belonging to the door passed: near the tracked door's predicted posts, or
  /// the expected bearing, or (nothing known) the nearest.
  const DoorDetection* match(const std::vector<DoorDetection>& found, const RobotPose& r) const {
    const DoorDetection* best = nullptr;
    double bestScore = 1e9;
    const auto t = tracked();
    const auto expected = expectedAzimuth(r);
    for (const auto& d : found) {
      // The posts the detection's range implies must be a door of the kind passed apart.
      const auto f = door::frameFromDetection(d, r);
      if (!f) continue;
      // (Face-on only: seen obliquely, one range places the posts too poorly for a width.)
      const bool faceOn = doorAtSide && !*doorAtSide;
      const bool implausible = settings.doubleDoor ? (f->width < 1.2 || f->width > 2.3)
                                                   : (f->width < 0.6 || f->width > 1.3);
      if (faceOn && implausible) continue;
      double score;
      if (t) {
        const double pl = door::azimuthOf(t->leftPost(), r),
                     pr = door::azimuthOf(t->rightPost(), r);
        const double el = std::abs(wrapAngle(d.bearingLeft - pl)),
                     er = std::abs(wrapAngle(d.bearingRight - pr));
        // Tighter while only the previous detection's range places the door.
        if (std::max(el, er) > (ekf.initialised() ? 1.0 : 0.5) * settings.bearingGate) continue;
        score = el + er;
      } else if (expected) {
        score = std::abs(wrapAngle(d.bearing - *expected));
        if (score > 2.0 * settings.bearingGate) continue;
      } else {
        score = d.range;
      }
      if (score < bestScore) {
        bestScore = score;
        best = &d;
      }
    }
    return best;
  }

  /// A single door is passed (the default): a double-frame detection is read as one door
  /// plus an edge next to it (an open leaf seen from the side it swings into pairs with the
  /// far post as a "double door"), i.e. two hypotheses, each keeping one post and placing
  /// the other a single door's width away; matching picks the one expected.
  std::vector<DoorDetection> singleDoorHypotheses(const std::vector<DoorDetection>& found) const {
    if (settings.doubleDoor) return found;
    std::vector<DoorDetection> out;
    for (const auto& d : found) {
      if (!d.isDouble) {
        out.push_back(d);
        continue;
      }
      const double half = std::atan2(0.5 * settings.singleDoorWidth, std::max(d.range, 0.5));
      for (int keepLeft = 0; keepLeft < 2; ++keepLeft) {
        DoorDetection h = d;
        h.isDouble = false;
        h.width = settings.singleDoorWidth;
        if (keepLeft) {
          h.bearingRight = d.bearingLeft - 2.0 * half;
        } else {
          h.bearingLeft = d.bearingRight + 2.0 * half;
        }
        h.bearing = 0.5 * (h.bearingLeft + h.bearingRight);
        out.push_back(h);
      }
    }
    return out;
  }

  BehaviourOutput finish(BehaviourProgress progress, const std::string& why) {
    phase = progress == BehaviourProgress::Done ? DoorPassingPhase::Done : DoorPassingPhase::Failed;
    held = {};
    held.active = true;  // holds the motors at zero until the mission moves on
    held.progress = progress;
    held.reason = why;
    reason = why;
    return held;
  }

  /// With the door's expected place known (the taught poses), the case is decided at the start.
  void decideCaseFromExpectation() {
    if (const auto p = expectedDoor())
      doorAtSide =
          std::abs(
              (*p - Eigen::Vector2d(startPose.x, startPose.z)).dot(door::leftOf(startPose.theta))) >
          kSideOffset;
  }

  BehaviourOutput step(const BehaviourInput& in);
  geometry::Twist2D control(const BehaviourInput& in, std::string& why);
  geometry::Twist2D followCentreLine(const PoseInDoor& p, double speed) const;
};

geometry::Twist2D DoorPassing::Impl::followCentreLine(const PoseInDoor& p, double speed) const {
  // Line following on the door's centre line x_D = 0: the wanted heading turns towards the line
  // (x_R > 0 is left of it: turn right), bounded so the posts stay clear.
  const double wanted = -std::atan(2.5 * p.x);
  const double e = wrapAngle(std::clamp(wanted, -0.5, 0.5) - p.theta);
  geometry::Twist2D t;
  t.omega = clampAbs(2.5 * e, settings.turnRate);
  t.v = speed * std::max(0.2, std::cos(e));
  return t;
}

BehaviourOutput DoorPassing::Impl::step(const BehaviourInput& in) {
  if (phase == DoorPassingPhase::Done || phase == DoorPassingPhase::Failed) return held;
  const RobotPose& r = in.odometry;
  if (!startTime) {
    startTime = in.time;
    startPose = phaseStartPose = lastPose = r;
    decideCaseFromExpectation();
  }
  const double step = std::hypot(r.x - lastPose.x, r.z - lastPose.z);
  travelled += step;
  phaseTravelled += step;
  if (in.velocity.v < 0.0) backedOff += step;
  lastPose = r;

  // Detection on each new omni image while the lintel can be in view (sec. 3.2 a), tracking by
  // the EKF on odometry (sec. 3.2 b).
  std::optional<DoorBearings> z;
  const auto t = tracked();
  const bool tooClose =
      t && std::min((t->leftPost() - Eigen::Vector2d(r.x, r.z)).norm(),
                    (t->rightPost() - Eigen::Vector2d(r.x, r.z)).norm()) < kMinDetectRange;
  if (in.omniImage && !in.omniImage->empty() && (!lastOmni || *lastOmni != in.omniSequence) &&
      !tooClose) {
    lastOmni = in.omniSequence;
    const auto found = detector.detect(*in.omniImage);
    if (const auto* d = match(singleDoorHypotheses(found), r)) {
      z = DoorBearings{d->bearingLeft, d->bearingRight};
      if (const auto f = door::frameFromDetection(*d, r)) {
        mono = f;
        aimFrom = {r.x, r.z};
        if (!doorAtSide) {
          // At the side: off the line of travel and seen obliquely (the line of sight far from
          // the door's normal); a door seen nearly face-on is ahead even when the robot's
          // heading is off.
          const Eigen::Vector2d los = f->centre - Eigen::Vector2d(r.x, r.z);
          const double b = door::azimuthOf(f->centre, r);
          const double oblique = std::acos(std::clamp(los.normalized().dot(f->normal), -1.0, 1.0));
          const double offset = std::abs(los.norm() * std::sin(b));
          doorAtSide = offset > kSideOffset && (oblique > kSideOblique || offset > kFarSideOffset);
        }
      }
      detectedWidths.push_back(d->width);
      ++detections;
    }
  }
  if (ekf.initialised() || z) {
    const bool wasInitialised = ekf.initialised();
    ekf.step(r, z);
    if (!wasInitialised && ekf.initialised()) {
      // Sanity of the triangulation: a pair of detections of different things (a post and a
      // corner seen through the doorway) triangulates a door the detector never saw.
      auto w = detectedWidths;
      std::nth_element(w.begin(), w.begin() + std::ptrdiff_t(w.size() / 2), w.end());
      const double median = w[w.size() / 2];
      if (std::abs(ekf.estimate()->width - median) > kMaxWidthDisagreement) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "triangulated width %.2f m disagrees with the detections' %.2f m: again",
                      ekf.estimate()->width, median);
        ekf.reset();
        ++triangulationResets;
        lastReset = buf;
      }
    }
  }

  if (in.time - *startTime > settings.failAfter) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "door not passed within %.0f s (%s, %d detections): ", settings.failAfter,
                  doorPassingPhaseName(phase), detections);
    return finish(BehaviourProgress::Failed, buf + reason);
  }

  std::string why;
  geometry::Twist2D tw = control(in, why);
  if (phase == DoorPassingPhase::Done) return finish(BehaviourProgress::Done, why);
  if (phase == DoorPassingPhase::Failed) return finish(BehaviourProgress::Failed, why);
  if (!std::isfinite(tw.v) || !std::isfinite(tw.omega)) {
    tw = {};
    why += " (non-finite command replaced by stop)";
  }
  reason = why;
  BehaviourOutput o;
  o.active = true;
  o.twist = tw;
  o.reason = why;
  o.holdsEdge = phase >= DoorPassingPhase::Approach && phase <= DoorPassingPhase::Pass;
  return o;
}

geometry::Twist2D DoorPassing::Impl::control(const BehaviourInput& in, std::string& why) {
  const RobotPose& r = in.odometry;
  const auto& s = settings;
  char buf[240];
  const auto t = tracked();

  if (!t) {  // Search
    phase = DoorPassingPhase::Search;
    const auto expected = expectedAzimuth(r);
    const auto range = expectedRange(startPose);  // where it started: too close to see it?
    if (expected && std::abs(*expected) < kSideBearing && (!range || *range < 2.0)) {
      // Expected ahead but not seen: too close for the lintel to be in view; back off.
      if (backedOff < kMaxBackOff) {
        why = "door expected ahead, not seen: backing off to bring the lintel into view";
        return {-0.1, 0.0};
      }
      phase = DoorPassingPhase::Failed;
      why = "no door found ahead (backed off " + std::to_string(kMaxBackOff).substr(0, 3) + " m)";
      return {};
    }
    if (travelled > kSearchDistance) {
      phase = DoorPassingPhase::Failed;
      std::snprintf(buf, sizeof buf, "no door found after %.1f m along the corridor", travelled);
      why = buf;
      return {};
    }
    why = "searching for the door, driving parallel to the corridor";
    return {s.speed, 0.0};
  }

  const PoseInDoor p = door::poseInDoor(*t, r);
  std::string sigma;
  if (const auto e = ekf.estimate()) {
    std::snprintf(buf, sizeof buf, " (sigma x %.3f m, theta %.1f deg)",
                  std::sqrt(e->covariance(0, 0)), std::sqrt(e->covariance(2, 2)) * 180 / M_PI);
    sigma = buf;
  }
  const bool facing = doorAtSide && !*doorAtSide;
  const double dist = (t->centre - Eigen::Vector2d(r.x, r.z)).norm();
  if (facing && phase <= DoorPassingPhase::Localise) {
    // Facing the door: back off until it is far enough to be seen over a few frames (the omni
    // loses the lintel near 1.56 m), then turn onto the line of sight.
    setPhase(DoorPassingPhase::Localise, r);
    if (dist < kFacingRange && backedOff < kMaxBackOff) {
      std::snprintf(buf, sizeof buf, "door ahead at %.2f m: backing off to see it better", dist);
      why = buf;
      return {-0.12, clampAbs(1.5 * door::azimuthOf(t->centre, r), s.turnRate)};
    }
    setPhase(DoorPassingPhase::Turn, r);
  }
  if (!facing && !ekf.initialised()) {
    // Localise: the door at the side of the path (the corridor); driving on parallel to the
    // corridor gives the EKF its parallax (sec. 3.2 c: "the robot continues its motion parallel
    // to the corridor").
    setPhase(DoorPassingPhase::Localise, r);
    std::snprintf(buf, sizeof buf, "door at %.0f deg, %.2f m: localising (%s)",
                  door::azimuthOf(t->centre, r) * 180 / M_PI, dist,
                  (ekf.lastRejection().empty() ? lastReset : ekf.lastRejection()).c_str());
    why = buf;
    return {s.speed, 0.0};
  }

  if (phase == DoorPassingPhase::Search || phase == DoorPassingPhase::Localise) {
    setPhase(DoorPassingPhase::Approach, r);
    approachLine = std::min(p.z, -0.9);
  }
  std::snprintf(buf, sizeof buf, "door %.2f m wide, robot at x %.2f z %.2f theta %.0f deg in it",
                t->width, p.x, p.z, p.theta * 180 / M_PI);
  const std::string where = buf + sigma;

  if (phase == DoorPassingPhase::Approach) {
    // Parallel to the door plane (the corridor) until in front of the door centre.
    const double dx = -p.x, dz = approachLine - p.z;
    const double dist = std::hypot(dx, dz);
    if (dist < 0.04) {
      setPhase(DoorPassingPhase::Turn, r);
    } else {
      const double e = wrapAngle(std::atan2(dx, dz) - p.theta);
      why = "approach: " + where;
      if (std::abs(e) > 0.4) return {0.0, clampAbs(2.0 * e, s.turnRate)};
      return {std::min(s.speed, 0.1 + 0.8 * dist) * std::cos(e), clampAbs(2.0 * e, s.turnRate)};
    }
  }
  if (phase == DoorPassingPhase::Turn) {
    const double e = wrapAngle(-p.theta);
    if (std::abs(p.x) > 0.12) {
      setPhase(DoorPassingPhase::Approach, r);
      approachLine = std::min(p.z, -0.9);
      why = "approach again: " + where;
      return {};
    }
    if (std::abs(e) > 0.03) {
      why = "turning towards the door: " + where;
      return {0.0, clampAbs(1.5 * e + (e > 0 ? 0.05 : -0.05), s.turnRate)};
    }
    setPhase(DoorPassingPhase::Verify, r);
    check.reset();
  }
  if (phase == DoorPassingPhase::Verify) {
    if (in.perception && in.perception->number != lastPerception) {
      lastPerception = in.perception->number;
      const double inset = 0.2 * t->width;
      const Eigen::Vector2d x = t->xAxis();
      check.add(*in.perception, door::azimuthOf(t->leftPost() - inset * x, r),
                door::azimuthOf(t->rightPost() + inset * x, r),
                -p.z / std::max(0.3, std::cos(p.theta)), in.velocity.v, in.velocity.omega,
                in.odometry, omniHeight, s.lintelHeight);
    }
    auto verdict = check.verdict();
    if (verdict == DoorOpeningVerdict::Undecided && p.z > -s.verifyStop)
      verdict = check.decideNow();
    if (verdict == DoorOpeningVerdict::Closed) {
      phase = DoorPassingPhase::Failed;
      why = "door closed: " + check.explain() + "; " + where;
      return {};
    }
    if (verdict == DoorOpeningVerdict::Open) {
      setPhase(DoorPassingPhase::Pass, r);
    } else {
      why = "verifying the door is open: " + check.explain() + "; " + where;
      return followCentreLine(p, p.z < -s.verifyStart ? s.speed : s.verifySpeed);
    }
  }
  // Pass: centred on the door's centre line at constant speed (sec. 3.2 c).
  if (p.z > s.passedDistance) {
    phase = DoorPassingPhase::Done;
    std::snprintf(buf, sizeof buf, "through the door: %.2f m beyond its plane after %.1f s", p.z,
                  in.time - *startTime);
    why = buf;
    return {};
  }
  why = "passing: " + where + "; " + check.explain();
  return followCentreLine(p, s.speed);
}

DoorPassing::DoorPassing(const geometry::ParabolicOmniModel& omni, double omniHeight,
                         DoorPassingSettings settings)
    : impl_(std::make_unique<Impl>(omni, omniHeight, settings)) {}

DoorPassing::~DoorPassing() = default;

BehaviourOutput DoorPassing::step(const BehaviourInput& input) {
  return impl_->step(input);
}

void DoorPassing::reset() {
  impl_ = std::make_unique<Impl>(impl_->omniModel, impl_->omniHeight, impl_->settings);
}

DoorPassingPhase DoorPassing::phase() const {
  return impl_->phase;
}

std::optional<geometry::RobotPose> DoorPassing::door() const {
  const auto t = impl_->tracked();
  if (!t) return std::nullopt;
  return geometry::RobotPose{t->centre.x(), t->centre.y(),
                             std::atan2(t->normal.x(), t->normal.y())};
}

const std::string& DoorPassing::lastReason() const {
  return impl_->reason;
}

}  // namespace visnav::navigation
