#pragma once
// Mobile manipulation (issue 8 item 7, docs/mobile-manipulation.md): the step "align the gripper
// with object O" after the robot has docked. A 5-DOF arm (katana5, sim/arm_models.h) on the
// robot's top plate looks at a table in front of the docking station; the object there is
// recognised from the stored reference-view sets of the known objects (the localization rule of
// sec. 3.1 on the share of matched features), then global servoing (ORVS, sec. 6.3) over O's
// view graph takes the camera to the pre-grasp view straight above O.
//
// The workcell frame D is the robot's frame at the taught docking pose, x forward, y left, z up,
// its origin on the floor (docs/frames.md). The table and its objects are fixed in D; after a
// mission the robot stands where the docking controller left it, so the arm's base, and with it
// every camera pose, is off by the docking error. The controllers never see that error: it
// reaches them only through the images.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "global_servo_episode.h"
#include "viewgraph_scenario.h"
#include "visnav/geometry/robot_pose.h"

namespace visnav::bench {

/// The products the demo knows; "tea box" shares a printed logo (a fifth of every face's
/// features, the same points) with "cereal box".
inline constexpr const char* kWorkcellObjects[] = {"cereal box", "tea box"};

/// Where the table and the product stand. The default: the table top 0.28 m above the floor,
/// the product (5 x 9 x 4 cm, lying flat) 0.38 m ahead of the robot (0.28 m ahead of the arm's
/// base) on its axis, so that the pre-grasp view stays within reach (elbow bent 60°-90°) for
/// docking errors of several centimetres.
struct WorkcellPlacement {
  double ahead = 0.38;     ///< m, the product's centre ahead of the robot's origin
  double tableTop = 0.28;  ///< m above the floor
};

/// The object `name` standing on the table (world frame D); std::invalid_argument naming the
/// known ones otherwise.
sim::FeatureScene workcellObject(const std::string& name, const WorkcellPlacement& placement = {});

/// The arm's base on the robot, robot frame in the D axes (x forward, y left, z up).
Eigen::Isometry3d armMount();

/// The arm's base in D when the robot stands at `robot` (planar, the taught docking pose's
/// frame: relativePose(taught, actual)).
Eigen::Isometry3d armBaseInWorkcell(const geometry::RobotPose& robot);

/// The reference views of `object` captured with the robot at the taught docking pose, as an
/// operator jogs the arm: views of the object's centre from 50°-90° of elevation at 15 and 20 cm
/// in the arm's vertical plane (the only views of it a 5-DOF arm reaches exactly; those it
/// reaches within 5 mm and 2°, 60°-90° here), from each the base turned by +-12° and the wrist
/// rolled by +-20°, and the look view. The goal is the pre-grasp view 15 cm straight above the
/// object. trainingStart and carrier drive the same arm on the same base; `start` is the arm's
/// look pose (60°, 22 cm).
ViewGraphScenario workcellScenario(const std::string& object, std::uint64_t seed = 1,
                                   const WorkcellPlacement& placement = {});

/// What the arm's camera sees after the robot docked at `robot` (relative to the taught docking
/// pose) with `onTable` on the table (empty: nothing): the camera on the arm's look joints on
/// the displaced base. No views (they come from the map).
ViewGraphScenario dockedScenario(const geometry::CameraIntrinsics& camera,
                                 const geometry::RobotPose& robot, const std::string& onTable,
                                 const WorkcellPlacement& placement = {});

/// The negative control of the step: no vision, the arm replays the joints the pre-grasp view
/// was captured at, on the base where the robot docked. Its error against the pre-grasp view is
/// the docking error carried to the camera (the step's servoing has to remove it).
sim::TaskSpaceError preGraspJointReplay(const geometry::RobotPose& robot,
                                        const WorkcellPlacement& placement = {});

/// A stored object: its name and its reference views (from the map's object sets).
struct KnownObject {
  std::string name;
  std::vector<viewgraph::ReferenceView> views;
};

struct ObjectRecognition {
  std::string recognised;  ///< empty: no known object recognised
  /// Per known object, the best share over its views of the current image's features matched.
  std::vector<std::pair<std::string, double>> similarity;
  std::string describe() const;  ///< "cereal box 0.87, tea box 0.21"
};

/// Recognises the object in `current` among `known` (navigation::recognise's rule).
ObjectRecognition recogniseObject(const viewgraph::ViewImage& current,
                                  const std::vector<KnownObject>& known);

struct AlignmentResult {
  bool aligned = false;  ///< recognised O and converged on its pre-grasp view
  ObjectRecognition recognition;
  GlobalServoResult servo;                         ///< empty when recognition failed
  double finalErrorMm = 0.0, finalErrorDeg = 0.0;  ///< oracle: camera against the pre-grasp view
  std::string failure;
};

/// The step: look (the arm at its look joints), recognise, and when the recognised object is
/// `object`, servo globally (settings.switching, ORVS by default) to its pre-grasp view over
/// `graph`/`model` (planned to `goal`). `docked` from dockedScenario.
AlignmentResult alignGripper(const std::string& object, const ViewGraphScenario& docked,
                             const std::vector<KnownObject>& known,
                             const viewgraph::ReferenceViewGraph& graph,
                             const viewgraph::CostModel& model, int goal,
                             const GlobalServoSettings& settings = {});

}  // namespace visnav::bench
