#pragma once
// The cost model (sec. 6.2.1, table 6.2): a multi-layer perceptron with one hidden layer of 16
// neurons that predicts the iterations a local servo run needs to converge from the control
// criteria of the (current, reference) pair alone: no pose, no iteration index. Trained on
// recorded runs (every control step one sample) by resilient back-propagation (OpenCV ml).
// The error ranges of eq. 6.1 and the output scale are part of the model and are stored with it.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "visnav/viewgraph/control_criteria.h"

namespace visnav::viewgraph {

/// One control step of a recorded run: its criteria and the iterations still to go until the
/// run met the training convergence rule (training_convergence.h).
struct CostSample {
  ControlCriteria criteria;
  double iterationsToGo = 0.0;
  int run = 0;  ///< the run it came from (train/test splits keep runs whole)
};

struct CostModelSettings {
  int hidden = 16;
  bool withCriteria = true;  ///< f(I) and c(I); false = f(I) only (table 6.2's first row)
  int maxEpochs = 2000;
  double epsilon = 1e-8;
};

class CostModel {
 public:
  /// Copies share the trained network: it is read-only once trained.
  CostModel();
  ~CostModel();

  /// Train on `samples` (their criteria renormalised with `ranges`). ViewGraphError when there
  /// are fewer than 2 samples or a sample is invalid or not finite.
  static CostModel train(const std::vector<CostSample>& samples, const ErrorRanges& ranges,
                         const CostModelSettings& settings = {});

  bool trained() const;
  bool withCriteria() const { return withCriteria_; }
  const ErrorRanges& ranges() const { return ranges_; }
  /// Largest target of the training set: predictions are in [0, ~scale].
  double scale() const { return scale_; }

  /// Predicted iterations to converge, >= 0. `c` is renormalised with the model's ranges.
  /// ViewGraphError for an untrained model.
  double predict(ControlCriteria c) const;
  /// The same on inputs already normalised (networkInputs of matching width).
  double predictInputs(const std::vector<float>& inputs) const;

  /// The whole model as text (OpenCV FileStorage YAML), to store with the map.
  std::string serialize() const;
  /// ViewGraphError naming the field that is missing or wrong.
  static CostModel deserialize(const std::string& text);

 private:
  struct Network;
  std::shared_ptr<const Network> net_;
  ErrorRanges ranges_;
  bool withCriteria_ = true;
  double scale_ = 1.0;
};

}  // namespace visnav::viewgraph
