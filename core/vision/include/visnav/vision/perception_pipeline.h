#pragma once
// PerceptionPipeline: everything core/vision computes from the robot's two cameras in one place
// (docs/perception.md, "Perception pipeline"). It consumes the pan-tilt pinhole image and the
// omni image together with the robot's yaw from odometry and the pan-tilt joints (for the
// rotation purge of eq. A.3-A.4) and produces an immutable PerceptionFrame:
//   features  (heavy, run at a low rate): augmented features of the pan-tilt image and their
//             matches against a settable reference view;
//   motion    (light, run at the perception rate): the omni frontal and peripheral views, their
//             rotation-purged flow, the ttc grid with column aggregation and heading, the
//             peripheral ttc, and the pan-tilt image's flow.
// A wrong input image (size or type) is not thrown: the frame carries an error naming the camera.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/vision/feature_extractor.h"
#include "visnav/vision/matcher.h"
#include "visnav/vision/optical_flow.h"
#include "visnav/vision/peripheral_time_to_contact.h"
#include "visnav/vision/time_to_contact_grid.h"

namespace visnav::vision {

/// Which products a pipeline run computes.
struct PerceptionProducts {
  bool features = true;     ///< augmented features of the pan-tilt image
  bool matches = true;      ///< ... matched against the reference view (when one is set)
  bool omniMotion = true;   ///< omni views, their flow, the ttc grid, the peripheral ttc
  bool panTiltFlow = true;  ///< flow of the pan-tilt image (rotation purged)
};

struct PerceptionSettings {
  ExtractorKind extractor = ExtractorKind::Sift;
  int maxFeatures = 1000;
  MatcherSettings matcher;        ///< ratio (0.8), cross-check
  int ttcCols = 10, ttcRows = 5;  ///< ttc grid on the frontal view
  int flowBaselineFrames = 2;     ///< k of the flow baseline, in motion runs
  PerceptionProducts products;

  /// Empty when usable, else what is wrong, naming the field.
  std::string validate() const;
};

/// One camera image handed to the pipeline.
struct CameraImage {
  cv::Mat image;      ///< CV_8UC1 or CV_8UC3 BGR; empty = no image from this camera this time
  double time = 0.0;  ///< acquisition time, s (must increase for the flow)
  std::uint64_t sequence = 0;  ///< the camera's frame number
  /// Robot yaw and pan-tilt joints at this image's own time (odometry interpolated to the
  /// image stamp, hardware::SensorHistory); unset: PerceptionInput's values.
  std::optional<double> robotYaw, pan, tilt;
};

struct PerceptionInput {
  CameraImage panTilt, omni;
  double robotYaw = 0.0;         ///< odometry theta, rad (+ = left)
  double pan = 0.0, tilt = 0.0;  ///< pan-tilt joints, rad (+ = left, + = up)
};

/// The heavy part: features of the pan-tilt image and matches against the reference view.
struct FeatureProducts {
  double time = 0.0;  ///< the image's acquisition time
  /// Robot yaw and pan-tilt joints at that time (CameraImage's), when known: a consumer that runs
  /// later (homing on features half a second old) maps the features with the joints they were
  /// seen with and turns them by the yaw since (visual_homing.cpp).
  std::optional<double> robotYaw, pan, tilt;
  std::uint64_t sequence = 0;
  cv::Size imageSize;
  FeatureSet features;
  /// The reference view matched against (null when none is set) and the matches:
  /// FeatureMatch::query indexes `features`, ::train indexes reference->features.
  std::shared_ptr<const FeatureSet> reference;
  std::vector<FeatureMatch> matches;
  /// Circular median of the orientation changes of the matches (eq. 5.1 fixed); none without
  /// matches.
  std::optional<double> rotationDeg;
  double extractMs = 0.0, matchMs = 0.0;
};

/// The light part, run at the perception rate.
struct MotionProducts {
  double time = 0.0;
  bool omni = false;                                   ///< the omni products below are filled
  cv::Mat frontal, left, right;                        ///< reconstructed views (sec. 3.3.2)
  geometry::CameraIntrinsics frontalK, leftK, rightK;  ///< their virtual intrinsics
  FlowField frontalFlow, leftFlow, rightFlow;          ///< rotation purged
  TimeToContactField ttc;                              ///< grid, columns, heading (eq. 3.2-3.6)
  PeripheralTimeToContact leftTtc, rightTtc;           ///< eq. 3.4
  bool panTilt = false;
  FlowField panTiltFlow;  ///< rotation purged
  double viewsMs = 0.0, flowMs = 0.0, ttcMs = 0.0, panTiltFlowMs = 0.0;
};

/// What the engine publishes under the task-product key "perception". Immutable once built:
/// the parts are shared, a frame whose features were not recomputed reuses the older ones.
struct PerceptionFrame {
  std::uint64_t number = 0;                         ///< counts the pipeline's frames
  double time = 0.0;                                ///< newest input time
  std::shared_ptr<const FeatureProducts> features;  ///< null until the first feature run
  std::shared_ptr<const MotionProducts> motion;     ///< null until the first motion run
  /// Set when an input image was refused: names the camera and what is wrong.
  std::string error;
  std::string errorCamera;  ///< "pantilt" or "omni" (the name the frames carry)
  bool ok() const { return error.empty(); }
};

class PerceptionPipeline {
 public:
  /// Throws VisionError for settings that do not validate().
  PerceptionPipeline(PerceptionSettings settings, geometry::CameraIntrinsics panTilt,
                     geometry::ParabolicOmniModel omni, std::string panTiltName = "pantilt",
                     std::string omniName = "omni");
  ~PerceptionPipeline();
  PerceptionPipeline(const PerceptionPipeline&) = delete;
  PerceptionPipeline& operator=(const PerceptionPipeline&) = delete;

  const PerceptionSettings& settings() const { return settings_; }
  /// Apply new settings (throws VisionError when invalid, keeping the old ones). Flow history
  /// is dropped when the flow settings change. Not while extractFeatures() runs elsewhere.
  void configure(const PerceptionSettings& settings);

  /// The reference view matches are computed against; null = none. Same extractor kind as the
  /// settings (a reference of another kind gives no matches).
  void setReference(std::shared_ptr<const FeatureSet> reference);
  std::shared_ptr<const FeatureSet> reference() const { return reference_; }

  /// Empty when `image` fits the camera, else an error naming it (size, type).
  std::string checkPanTilt(const cv::Mat& image) const;
  std::string checkOmni(const cv::Mat& image) const;

  /// The heavy stage as a self-contained job (it holds its extractor, matcher and reference),
  /// so it may run on a worker thread while the pipeline tracks motion or is reconfigured. The
  /// job returns null when the products are off or there is no image, and throws ImageError
  /// for a wrong image (checkPanTilt first to get a message instead).
  using FeatureJob = std::function<std::shared_ptr<const FeatureProducts>()>;
  FeatureJob featureJob(CameraImage panTilt) const;
  /// featureJob(panTilt)() on this thread.
  std::shared_ptr<const FeatureProducts> extractFeatures(const CameraImage& panTilt) const;
  /// The light stage: views, flow with rotation purge, ttc. Throws ImageError like above.
  std::shared_ptr<const MotionProducts> trackMotion(const PerceptionInput& input);

  /// Forget the flow history (the next motion run starts a new baseline).
  void resetMotion();

  /// Both stages on one input, checked: a wrong image gives a frame with `error` set and no new
  /// products (the flow history is dropped). `runFeatures` false keeps `previousFeatures`.
  PerceptionFrame process(const PerceptionInput& input, bool runFeatures = true,
                          std::shared_ptr<const FeatureProducts> previousFeatures = nullptr);
  /// A frame from separately computed parts (the engine task runs features on a worker).
  PerceptionFrame compose(double time, std::shared_ptr<const FeatureProducts> features,
                          std::shared_ptr<const MotionProducts> motion);
  /// A frame reporting a refused input.
  PerceptionFrame failed(double time, std::string camera, std::string error);

  /// Camera orientation wRc (OpenCV axes) of the pan-tilt camera and of an omni view in a
  /// fixed frame W (y up, z = initial heading, x = left), for the rotation purge.
  static Eigen::Matrix3d panTiltOrientation(double robotYaw, double pan, double tilt);
  static Eigen::Matrix3d omniViewOrientation(double robotYaw, const Eigen::Matrix3d& oRv);

 private:
  struct Impl;
  struct FeatureStage;
  PerceptionSettings settings_;
  geometry::CameraIntrinsics panTiltK_;
  geometry::ParabolicOmniModel omniModel_;
  std::string panTiltName_, omniName_;
  std::shared_ptr<const FeatureSet> reference_;
  std::shared_ptr<const FeatureStage> featureStage_;
  std::unique_ptr<Impl> impl_;
  std::uint64_t frames_ = 0;
};

}  // namespace visnav::vision
