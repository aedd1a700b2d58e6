#include "visnav/navigation/visual_homing.h"

#include <stdexcept>

#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/homing_jacobian_controller.h"
#include "visnav/navigation/homing_moments_controller.h"
#include "visnav/navigation/homing_polar_controller.h"
#include "visnav/navigation/virtual_camera_plane.h"
#include "visnav/vision/orientation_change.h"
#include "visnav/vision/perception_pipeline.h"

namespace visnav::navigation {

std::unique_ptr<HomingControl> makeHomingControl(HomingController kind) {
  switch (kind) {
    case HomingController::Moments:
      return std::make_unique<MomentsHomingController>();
    case HomingController::Polar:
      return std::make_unique<PolarHomingController>();
    case HomingController::Jacobian:  // on natural features: 4 of them as its template
      return std::make_unique<JacobianHomingControl>();
  }
  throw std::invalid_argument("homing controller '" + std::string(homingControllerName(kind)) +
                              "' is unknown");
}

VisualHoming::VisualHoming(std::unique_ptr<HomingControl> controller, VisualHomingSettings settings)
    : controller_(std::move(controller)), s_(std::move(settings)) {
  if (!controller_) throw std::invalid_argument("visual homing: no controller");
}

void VisualHoming::reset() {
  controller_->reset();
  switch_.reset();
  last_ = {};
  lastGaze_ = {};
  pairs_.clear();
  lastTime_ = -1.0;
  done_ = false;
}

void VisualHoming::setReferences(std::vector<HomingReference> refs) {
  refs_ = std::move(refs);
  switch_ = ReferenceViewSwitch(refs_.size(), s_.switching);
  reset();
}

const HomingReference* VisualHoming::activeReference() const {
  return refs_.empty() ? nullptr : &refs_[switch_.current()];
}

void VisualHoming::onSwitch() {
  controller_->reset();
  done_ = false;
}

void VisualHoming::observeOmni(const vision::FeatureSet& omni) {
  if (switch_.onLast()) return;
  const auto& next = refs_[switch_.current() + 1];
  if (!next.omni) return;
  observeOmniCount(visibleFeatures(omni, *next.omni), int(next.omni->size()));
}

void VisualHoming::observeOmniCount(int visible, int total) {
  if (switch_.observe(visible, total)) onSwitch();
}

BehaviourOutput VisualHoming::hold(std::string why) {
  BehaviourOutput out;
  out.active = true;
  out.reason = "visual homing holds: " + std::move(why);
  if (s_.gazeControl) out.gaze = GazeRates{};
  return out;
}

BehaviourOutput VisualHoming::step(const BehaviourInput& in) {
  const HomingReference* ref = activeReference();
  if (!ref || !ref->view) return BehaviourOutput{false, {}, {}, "no reference view", {}};
  if (done_) {
    BehaviourOutput out = hold("arrived at " + (ref->name.empty() ? "the goal" : ref->name));
    out.reason = last_.reason;
    out.progress = BehaviourProgress::Done;
    return out;
  }
  const double dt = lastTime_ >= 0 && in.time > lastTime_ ? in.time - lastTime_ : s_.dt;
  lastTime_ = in.time;
  if (!in.perception || !in.perception->features) return hold("no features yet");
  const auto& fp = *in.perception->features;
  if (fp.reference.get() != ref->view.get())
    return hold("the matches are not against reference view " + std::to_string(switch_.current()));

  // The pairs on the virtual plane; the reference's plane follows its own tilt (sec. 4.2).
  const VirtualCameraPlane plane(s_.camera, choosePlane(ref->tilt));
  // The features were seen with the joints of their image, and the robot has turned since
  // (features run at 2 Hz and come half a second late, homing at 10 Hz): map them with those
  // joints and turn them by the odometry's yaw since (docs/navigation.md "Feature age").
  const double seenPan = fp.pan.value_or(in.pan), seenTilt = fp.tilt.value_or(in.tilt);
  const double turned =
      s_.compensateAge && fp.robotYaw ? geometry::wrapAngle(in.odometry.theta - *fp.robotYaw) : 0.0;
  const double pan = s_.virtualPlane ? (s_.compensateAge ? seenPan : in.pan) : 0.0;
  const double tilt = s_.virtualPlane ? (s_.compensateAge ? seenTilt : in.tilt) : ref->tilt;
  const double refPan = s_.virtualPlane ? ref->pan : 0.0;
  const auto dphi = vision::orientationChanges(fp.features, *ref->view, fp.matches);
  pairs_.clear();
  for (std::size_t i = 0; i < fp.matches.size(); ++i) {
    const auto& m = fp.matches[i];
    if (m.query < 0 || m.train < 0 || std::size_t(m.query) >= fp.features.size() ||
        std::size_t(m.train) >= ref->view->size())
      continue;
    const auto& a = fp.features.features[std::size_t(m.query)];
    const auto& b = ref->view->features[std::size_t(m.train)];
    auto pc = plane.toVirtual(a.u, a.v, pan, tilt);
    if (pc && turned != 0.0) pc = turnedVirtual(*pc, turned, plane.kind());
    const auto pr = plane.toVirtual(b.u, b.v, refPan, ref->tilt);
    if (!pc || !pr || !(a.sigma > 0) || !(b.sigma > 0)) continue;
    HomingPair p;
    p.xCur = pc->x;
    p.yCur = pc->y;
    p.xRef = pr->x;
    p.yRef = pr->y;
    p.sigmaCur = a.sigma;
    p.sigmaRef = b.sigma;
    p.orientationChangeDeg = i < dphi.size() ? dphi[i] : 0.0;
    pairs_.push_back(p);
  }
  if (int(pairs_.size()) < controller_->minimumFeatures())
    return hold("too few matched features: " + std::to_string(pairs_.size()) + " < " +
                std::to_string(controller_->minimumFeatures()));

  last_ = controller_->step(HomingStepInput{pairs_, plane.kind(), dt});
  if (!last_.valid) return hold(last_.reason);

  BehaviourOutput out;
  out.active = true;
  out.twist = last_.twist;
  out.reason = last_.reason;
  if (last_.converged) {
    out.twist = {};
    if (switch_.converged()) {
      onSwitch();
      out.reason += "; switched to reference view " + std::to_string(switch_.current());
    } else {
      done_ = true;
      out.progress = BehaviourProgress::Done;
    }
  }
  if (s_.gazeControl) {
    GazeController gaze(plane, s_.gaze);
    std::vector<HomingPair> gazePairs = pairs_;
    if (!s_.virtualPlane)  // the gaze itself always knows its joints
      for (auto& p : gazePairs)
        if (const auto img = plane.toImage({p.xCur, p.yCur}, 0.0, ref->tilt))
          if (const auto v = plane.toVirtual(img->x, img->y, in.pan, in.tilt)) {
            p.xCur = v->x;
            p.yCur = v->y;
          }
    lastGaze_ = gaze.step(gazePairs, out.twist, in.pan, in.tilt, dt);
    out.gaze = lastGaze_.rates;
  }
  return out;
}

}  // namespace visnav::navigation
