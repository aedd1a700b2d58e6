#pragma once
// One servo session on the free-flying camera, stepped one iteration at a time (the GUI's servo
// panel drives it from a worker thread). The camera sees the scenario's scene either through the
// projected-feature camera (features projected with seeded noise, matched by identity: exactly
// what `visnav-cli servo` runs) or rendered by sim-osg (the scenario's poster textured, SIFT
// features extracted, matched through Perception's reference-feature selection, stage 3). The
// controller sees image features only; the task-space error comes from the simulator (oracle)
// and is for display and reporting. Iteration protocol and stopping rule as runServoEpisode.

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "servo_bench_scenario.h"
#include "visnav/sim/convergence_tally.h"
#include "visnav/sim/render_backend.h"
#include "visnav/vision/feature_extractor.h"
#include "visnav/vision/reference_feature_selection.h"

namespace visnav::ui {

/// Builds a renderer for a world (app/gui passes sim-osg's createOsgRenderService).
using RendererFactory = std::function<std::shared_ptr<sim::RenderBackend>(const sim::World&)>;

enum class ServoImageSource { ProjectedFeatures, Rendered };
const char* toString(ServoImageSource s);

/// What the controller servos to: a reference view with its features.
struct ServoReference {
  Eigen::Isometry3d sMc = Eigen::Isometry3d::Identity();  ///< where it was taken (oracle only)
  cv::Mat image;                                          ///< BGR8 (rendered) or empty
  vision::FeatureSet features;                            ///< what matches train index
  std::vector<int> ids;                                   ///< projected: scene ids
  vision::SelectedReference selected;                     ///< rendered: stages 1 and 2
};

/// A reference view and its auxiliary views (>= 4, about +-10 deg around it) for Perception's
/// stage-2 selection: what "teach an object reference view" captures and stores.
struct ReferenceCapture {
  Eigen::Isometry3d sMc = Eigen::Isometry3d::Identity();
  geometry::CameraIntrinsics camera;
  std::vector<cv::Mat> images;  ///< [0] the reference, then the auxiliary views, BGR8
  std::vector<vision::FeatureSet> features;
  std::vector<Eigen::Vector2d> orbitDeg;  ///< per view: (about the camera's y, about its x)
  vision::SelectionCounts counts;
};

/// One iteration (or a preview of the camera when idle) for the panel.
struct ServoFrame {
  bool preview = false;  ///< true: no control step, just what the camera sees
  sim::ServoIterationRecord record;
  vision::FeatureSet current;
  std::vector<vision::FeatureMatch> matches;  ///< query: current, train: reference.features
  cv::Mat image;                              ///< BGR8, empty for the projected camera
  Eigen::Isometry3d sMc = Eigen::Isometry3d::Identity();
  /// Wall time of this iteration's parts, ms: image (render or projection), features
  /// (extraction; 0 projected), matching (selection stage 3 or identity), control law.
  double msImage = 0, msFeatures = 0, msMatching = 0, msLaw = 0;
};

struct ServoSummary {
  bool finished = false;   ///< converged and held, or max iterations
  bool converged = false;  ///< oracle, within tolerance for `hold` iterations
  int iterations = -1;
  bool controllerConverged = false;
  int controllerIterations = -1;
  int iterationsRun = 0;
  double residualMm = 0.0;  ///< median over the last residual_window iterations
  double residualDeg = 0.0;
  std::string failure;
};

class ServoLoop {
 public:
  explicit ServoLoop(RendererFactory factory = {}, std::filesystem::path textureDir = {});
  ~ServoLoop();

  /// The scenario's scene, camera, controller and gains; the reference at the desired pose and
  /// the camera at the start pose. Renders when a factory is set and the scene is a poster,
  /// otherwise uses the projected-feature camera (renderNote() says why).
  void load(const bench::ServoScenario& s);
  const bench::ServoScenario& scenario() const { return scenario_; }
  ServoImageSource source() const { return source_; }
  const std::string& renderNote() const { return renderNote_; }

  /// Controller and gains (scenario fields controller, ibvsDepth, momentDofs, gains, ibvsGain,
  /// limits); restarts the run from the current pose.
  void configure(const bench::ServoScenario& controllerFields);

  const Eigen::Isometry3d& pose() const { return sMc_; }
  void setPose(const Eigen::Isometry3d& sMc);
  /// Cartesian jog in the camera's own frame: translate by t (m), then rotate by r (rad, about
  /// the camera's x, y, z).
  void jog(const Eigen::Vector3d& t, const Eigen::Vector3d& r);
  /// The start pose of the scenario relative to the current reference (its displacement).
  void moveToDisplacedStart();

  /// Rendered only: the view at the current pose and `auxiliary` views orbiting the point on
  /// the optical axis at the poster by +-spacingDeg (first about y, then about x), with the
  /// offline selection's counts. Throws std::runtime_error when not rendering.
  ReferenceCapture captureReference(double spacingDeg = 10.0, int auxiliary = 4);
  /// Servo to a reference built from stored views ([0] the reference), stages 1 and 2 rerun.
  void setReference(const ReferenceCapture& views);
  const ServoReference& reference() const { return reference_; }

  /// What the camera sees now, no control step.
  ServoFrame preview();
  /// One iteration: image, matches, twist, integrate dt. Not after finished().
  ServoFrame step();
  bool finished() const { return summary_.finished; }
  ServoSummary summary() const { return summary_; }
  std::vector<std::string> errorNames() const;
  std::string controllerName() const;
  /// Forget the run (controller history, counters); the pose stays.
  void restart();

 private:
  struct Observation;
  Observation observe(bool forControl, ServoFrame& timing);
  cv::Mat render(const Eigen::Isometry3d& sMc);
  void finishSummary();

  RendererFactory factory_;
  std::filesystem::path textureDir_;
  bench::ServoScenario scenario_;
  ServoImageSource source_ = ServoImageSource::ProjectedFeatures;
  std::string renderNote_;
  std::shared_ptr<sim::RenderBackend> renderer_;
  Eigen::Isometry3d wMs_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<sim::ProjectedFeatureCamera> projected_;
  vision::FeatureExtractor extractor_;
  vision::ReferenceFeatureSelection selection_;
  std::unique_ptr<servo::VisualServoController> controller_;
  ServoReference reference_;
  Eigen::Isometry3d sMc_ = Eigen::Isometry3d::Identity();
  ServoSummary summary_;
  sim::ConvergenceTally tally_{sim::ServoEpisodeSettings{}};  ///< oracle convergence, residual
  std::string lastReason_;
};

}  // namespace visnav::ui
