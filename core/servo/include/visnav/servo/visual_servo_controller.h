#pragma once
// One interface for every local servo law (moments PD, classical IBVS, ...): current features,
// reference features and their matches in, a saturated camera twist and a status out.

#include <string>
#include <vector>

#include "visnav/servo/camera_twist.h"
#include "visnav/vision/augmented_feature.h"
#include "visnav/vision/matcher.h"

namespace visnav::servo {

enum class ServoState {
  Servoing,     ///< moving towards the reference
  Converged,    ///< every image error below its threshold for the required iterations
  HoldingStill  ///< zero twist; `reason` says why (too few features, degenerate geometry)
};

struct ServoOutput {
  CameraTwist twist;  ///< saturated, camera frame
  ServoState state = ServoState::HoldingStill;
  std::string reason;                 ///< set when holding still (and for notes while servoing)
  std::vector<double> featureErrors;  ///< the controller's normalised image errors
  int matches = 0;
};

class VisualServoController {
 public:
  virtual ~VisualServoController() = default;
  /// One iteration. `matches[k].query` indexes `current`, `.train` indexes `reference`.
  /// Never returns a non-finite twist.
  virtual ServoOutput compute(const vision::FeatureSet& current,
                              const vision::FeatureSet& reference,
                              const std::vector<vision::FeatureMatch>& matches) = 0;
  /// Forget the history (derivative terms, convergence count) before a new run.
  virtual void reset() = 0;
  virtual std::string name() const = 0;
  /// Names of featureErrors, in order.
  virtual std::vector<std::string> errorNames() const = 0;
};

std::string toString(ServoState s);

}  // namespace visnav::servo
