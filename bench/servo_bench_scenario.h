#pragma once
// Servo scenarios (docs/servo-scenarios.md): a documented JSON file with the start pose, scene,
// camera, noise, seed, controller, gains, saturation and stopping rule, read defensively (every
// error names the file and the field; unknown fields are refused), and one closed-loop run of it
// on the projected-feature camera with the episode runner. Shared by `visnav-cli servo` and
// `visnav-cli bench servo`.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/servo/visual_servo_controller.h"
#include "visnav/sim/eye_in_hand_arm.h"
#include "visnav/sim/servo_episode.h"

namespace visnav::bench {

/// A start displacement of the desired camera (the scenario's `start` block).
struct ServoStart {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();       ///< m, desired camera's axes
  Eigen::Vector3d rotationDeg = Eigen::Vector3d::Zero();  ///< Rx(a) Ry(b) Rz(c)
};

/// The `tuning` block (docs/servo-scenarios.md): what `visnav-cli tune` optimises and on what.
struct ServoTuningSpec {
  std::vector<ServoStart> starts;  ///< the four tuning starts (default: derived from `start`)
  int heldOut = 10;                ///< held-out starts, uniform in the box below
  std::uint64_t heldOutSeed = 2;
  Eigen::Vector3d heldOutOffset{0.025, 0.025, 0.025};  ///< m, half-widths of the box
  Eigen::Vector3d heldOutRotationDeg{4, 4, 4};
  double horizon = 4.0;  ///< s, T of eq. 5.24
  /// How int_0^T e^2 dt is taken from one image per iteration (bench/tune_problem.h Quadrature):
  /// true = the error moving linearly between images (the continuous integral under the constant
  /// twist of an iteration, the default), false = each image's error held for its iteration.
  bool piecewiseLinear = true;
  /// Candidate gains should meet the iteration protocol's convergence rule (oracle, < 1 mm and
  /// < 0.1 deg held for 10 iterations) on every tuning start: each start that does not adds this
  /// fraction of the scenario gains' cost to the candidate's (0: pure eq. 5.24).
  double convergencePenalty = 0.1;
  bool tuneKd = true;  ///< kp and kd of every active DOF, else kp only
  /// Range of the derivative time kd / (kp dt) in iterations that the search may reach; a
  /// negative one averages the last two errors (a lag), 0 is a pure P law.
  double minDerivativeTime = 0.0, maxDerivativeTime = 100.0;
};

struct ServoScenario {
  std::string name;
  std::string description;
  double desiredDistance = 0.5;  ///< m, desired camera to the poster / the box's front face
  Eigen::Vector3d startOffset = Eigen::Vector3d::Zero();       ///< m, desired camera's axes
  Eigen::Vector3d startRotationDeg = Eigen::Vector3d::Zero();  ///< Rx(a) Ry(b) Rz(c)
  std::string scene = "poster";                                ///< poster | cuboid
  double posterWidth = 0.6, posterHeight = 0.4;
  int features = 300;  ///< poster features, or features per cuboid face
  Eigen::Vector3d sceneCentre = Eigen::Vector3d::Zero();  ///< poster centre offset in its plane
  Eigen::Vector3d cuboidSize{0.2, 0.15, 0.08};
  std::uint64_t sceneSeed = 7;
  geometry::CameraIntrinsics camera;  ///< 640x480, f = 600 unless given
  sim::FeatureNoise noise{0.3, 0.5, 0.01};
  std::uint64_t seed = 1;              ///< noise stream of the camera
  std::string controller = "moments";  ///< moments | ibvs | virtual-plane
  std::string ibvsDepth = "current";   ///< desired | current | mean
  int momentDofs = 6;                  ///< 4 or 6
  std::string centroid = "decoupled";  ///< decoupled | conventional
  /// f_z of the moments controller: mean_scale (eq. 5.6) | mean_distance (f_zd, eq. 5.7)
  std::string depthMoment = "mean_scale";
  servo::MomentGains gains;  ///< moments and virtual-plane
  double ibvsGain = 2.0;
  servo::VelocityLimits limits;
  sim::ServoEpisodeSettings episode;
  /// What carries the camera: free | arm6 | katana5 (sim/arm_models.h); an arm is mounted so that
  /// its home configuration is the desired pose and moved to the start pose by position IK.
  std::string mount = "free";
  sim::ArmSettings arm;
  ServoTuningSpec tuning;
};

/// The scenario with the defaults (camera, noise, saturation, protocol).
ServoScenario defaultServoScenario();
/// Reads and checks `file`; throws std::runtime_error("FILE: field 'a.b': ...").
ServoScenario loadServoScenario(const std::filesystem::path& file);

/// The controller the scenario names (moments | ibvs | virtual-plane); IBVS is wrapped so its
/// trace carries the six generic moment errors too (observed, not used by its law).
std::unique_ptr<servo::VisualServoController> makeServoController(const ServoScenario& s);

struct ServoScenarioRun {
  std::string scenario;
  std::string controller;
  std::vector<std::string> errorNames;
  sim::ServoEpisodeResult result;
  double msPerIteration = 0.0;  ///< whole simulated cycle: projection, matching, law
  double lawMsPerIteration = 0.0;
  std::string mount = "free";
  /// The start pose the carrier reached vs the scenario's (an arm may not reach it exactly).
  double startErrorMm = 0.0, startErrorDeg = 0.0;
};

ServoScenarioRun runServoScenario(const ServoScenario& s);
/// The same from another start than the scenario's.
ServoScenarioRun runServoScenario(const ServoScenario& s, const ServoStart& start);
/// converged, iterations, residual_mm, residual_deg, max_distance_growth, ..., and with
/// `trace` the per-iteration record (docs/servo-scenarios.md).
nlohmann::json servoRunJson(const ServoScenarioRun& run, bool trace);

}  // namespace visnav::bench
