#include "mission_behaviours.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "app_paths.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/corridor_centering.h"
#include "visnav/navigation/corridor_frame_alignment.h"
#include "visnav/navigation/docking_behaviour.h"
#include "visnav/navigation/docking_template.h"
#include "visnav/navigation/door_passing.h"
#include "visnav/navigation/homing_layer.h"
#include "visnav/navigation/node_zone_gate.h"
#include "visnav/navigation/obstacle_avoidance.h"
#include "visnav/navigation/place_loader.h"
#include "visnav/navigation/taught_course.h"
#include "visnav/navigation/turn_around.h"
#include "visnav/navigation/visual_homing.h"
#include "visnav/sim/world_loader.h"
#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/view_repository.h"

namespace visnav::app {
namespace {

/// What the makers share: the taught views per node, loaded once.
struct TaughtViews {
  std::map<std::int64_t, navigation::HomingReference> references;  ///< by node id
  /// Docking references by node id, found lazily (nullopt = the node does not see the template).
  std::map<std::int64_t, std::optional<std::array<navigation::PlanePoint, 4>>> docking;
  std::map<std::int64_t, double> dockingPan, dockingTilt;
  std::map<std::int64_t, store::OdometryPose> poses;  ///< taught odometry pose per node
};

TaughtViews loadTaughtViews(const MissionBehaviourContext& c) {
  auto db = store::Database::open(c.database, store::OpenMode::MustExist);
  TaughtViews out;
  for (const auto& n : store::MapRepository(db).graph(c.mapId).nodes) out.poses[n.id] = n.pose;
  for (auto& place : navigation::loadPlaces(db, c.mapId).places) {
    navigation::HomingReference ref;
    for (auto& v : place.views) {
      auto set = std::make_shared<const vision::FeatureSet>(std::move(v.features));
      if (v.camera == store::CameraKind::Mono && !ref.view) {
        ref.view = std::move(set);
        ref.pan = v.pan;
        ref.tilt = v.tilt;
      } else if (v.camera == store::CameraKind::Omni && !ref.omni) {
        ref.omni = std::move(set);
      }
    }
    if (ref.view) out.references.emplace(place.nodeId, std::move(ref));
  }
  return out;
}

geometry::RobotPose taughtPose(const store::OdometryPose& p) {
  return {p.x, p.z, p.theta};
}

/// The taught odometry poses of a leg's start and target nodes (both, or nothing: the final
/// homing has no leg, a node may have no pose).
struct TaughtLeg {
  geometry::RobotPose from, to;
  double length() const { return std::hypot(to.x - from.x, to.z - from.z); }
};
std::optional<TaughtLeg> taughtLeg(const TaughtViews& v, const mission::BehaviourRequest& r) {
  if (!r.leg) return std::nullopt;
  const auto from = v.poses.find(r.leg->from), to = v.poses.find(r.target.id);
  if (from == v.poses.end() || to == v.poses.end()) return std::nullopt;
  return TaughtLeg{taughtPose(from->second), taughtPose(to->second)};
}

/// The docking reference of a node: the template found in its taught pan-tilt image.
const std::optional<std::array<navigation::PlanePoint, 4>>& dockingReference(
    const MissionBehaviourContext& c, TaughtViews& views, std::int64_t node) {
  if (auto it = views.docking.find(node); it != views.docking.end()) return it->second;
  auto& slot = views.docking[node];
  if (!c.dockingTemplate) return slot;
  auto db = store::Database::open(c.database, store::OpenMode::MustExist);
  const navigation::DockingMarkerDetector detector(*c.dockingTemplate, c.panTilt);
  for (const auto& v : store::ViewRepository(db).viewsOfNode(node, store::WithImages::Yes)) {
    if (v.camera != store::CameraKind::Mono || v.image.empty()) continue;
    const cv::Mat bytes(1, int(v.image.size()), CV_8UC1, const_cast<std::byte*>(v.image.data()));
    const cv::Mat image = cv::imdecode(bytes, cv::IMREAD_COLOR);
    if (image.empty()) continue;
    auto ref = navigation::captureDockingReference(detector, image, v.pan, v.tilt);
    if (ref && navigation::templateDepth(*c.dockingTemplate, *ref) <= c.maxDockingDepth) {
      slot = ref;
      views.dockingPan[node] = v.pan;
      views.dockingTilt[node] = v.tilt;
      break;
    }
  }
  return slot;
}

/// The homing layer of a stack: controller (a) on the docking template for a final homing at a
/// node that sees it, else visual homing on the node's taught pan-tilt view (null: no view).
std::shared_ptr<navigation::Behaviour> homingLayer(const MissionBehaviourContext& c,
                                                   TaughtViews& views,
                                                   const mission::BehaviourRequest& r) {
  if (r.finalHoming) {
    if (const auto& dock = dockingReference(c, views, r.target.id)) {
      navigation::DockingBehaviourSettings ds;  // controller (a) on the template
      ds.searchPan = views.dockingPan[r.target.id];
      ds.searchTilt = views.dockingTilt[r.target.id];
      ds.minTilt = c.minTilt;
      ds.maxTilt = c.maxTilt;
      return std::make_shared<navigation::DockingBehaviour>(
          navigation::DockingMarkerDetector(*c.dockingTemplate, c.panTilt),
          navigation::JacobianHomingController(*c.dockingTemplate), *dock, ds);
    }
  }
  const auto it = views.references.find(r.target.id);
  if (it == views.references.end() || !c.perception) return nullptr;
  navigation::VisualHomingSettings hs;
  hs.camera = c.panTilt;
  hs.compensateAge = c.homingCompensateAge;
  auto homing = std::make_shared<navigation::VisualHoming>(
      navigation::makeHomingControl(c.homingController), hs);
  auto ref = it->second;
  ref.name = r.target.name;
  homing->setReferences({ref});
  navigation::HomingLayerSettings ls;
  // On every leg (not the final homing) homing waits until its view is matched: 15
  // matches AND a quarter of the view's features, so the layers below drive until the
  // view can be homed on. A view down the corridor is matched by a few far features
  // from anywhere in it, and the docking station's view by a few dozen from the doorway;
  // homing (b) on those drove the robot backwards / wandered (docs/missions.md).
  ls.engageMatches = r.finalHoming ? 0 : c.engageMatches;
  ls.engageFraction = c.engageFraction;
  // Near the end of the taught edge (0.8 of its length driven) the matches alone engage.
  if (const auto leg = taughtLeg(views, r))
    ls.fractionUntilDistance = 0.8 * std::max(0.1, leg->length());
  auto perception = c.perception;
  return std::make_shared<navigation::HomingLayer>(
      std::move(homing),
      [perception](std::shared_ptr<const vision::FeatureSet> view) {
        perception->setReference(std::move(view));
      },
      ls);
}

/// A leg's layer gated by the zone around its target node (node_zone_gate.h): homing acts only
/// in the zone where localization may end the leg; centering and turn-around yield in a wider
/// one, where the taught course brings the robot onto the node (and obstacle avoidance near a
/// docking node, `minRadius`). The final homing is not gated.
std::shared_ptr<navigation::Behaviour> nearNode(
    const MissionBehaviourContext& c, const TaughtViews& views, const mission::BehaviourRequest& r,
    std::shared_ptr<navigation::Behaviour> layer, navigation::NodeZone mode,
    std::function<bool()> busy = {}, double minRadius = 0.0) {
  const auto leg = taughtLeg(views, r);
  const auto node = views.poses.find(r.target.id);
  if (!layer || !leg || !r.course || node == views.poses.end()) return layer;
  const double share = c.nodeZoneShare * leg->length();
  const double radius = std::max(minRadius, mode == navigation::NodeZone::ActiveInside
                                                ? std::max(c.homingZoneMetres, share)
                                                : std::max(c.yieldZoneMetres, share));
  return std::make_shared<navigation::NodeZoneGate>(
      std::move(layer), r.course, taughtPose(node->second), radius, mode, std::move(busy));
}

}  // namespace

MissionBehaviourContext missionBehaviourContext(const std::filesystem::path& world,
                                                const std::filesystem::path& database,
                                                std::int64_t mapId,
                                                std::shared_ptr<PerceptionControl> perception) {
  const auto w = sim::loadWorld(world.empty() ? defaultWorldFile() : world);
  MissionBehaviourContext c;
  c.database = database;
  c.mapId = mapId;
  c.panTilt = w.robot.perspective;
  c.omni = w.robot.omni;
  c.omniHeight = w.robot.omniHeight;
  c.minTilt = w.robot.minTilt;
  c.maxTilt = w.robot.maxTilt;
  c.perception = std::move(perception);
  if (!w.docks.empty()) {
    std::vector<navigation::PlanePoint> m;
    for (const auto& p : w.docks.front().markers) m.push_back({p.x(), p.y()});
    c.dockingTemplate = navigation::DockingTemplate::fromMarkers(m, w.docks.front().markerRadius);
  }
  return c;
}

BehaviourRegistration missionBehaviours(const MissionBehaviourContext& context) {
  auto views = std::make_shared<TaughtViews>(loadTaughtViews(context));
  const auto c = std::make_shared<const MissionBehaviourContext>(context);
  return [c, views](mission::RegistryBehaviourFactory& f) {
    auto add = [&](const std::string& name, mission::BehaviourMaker maker) {
      if (!c->leaveOut.count(name)) f.add(name, std::move(maker));
    };
    // The route planner's and the teach mode's name of the same layer (layer_stacks.h).
    // On a corridor edge its wall fits also keep the course frame on the corridor
    // (corridor_frame_alignment.h; `--without corridor_alignment` leaves that out).
    for (const char* name : {"corridor_following", "corridor_centering"})
      add(name, [c, views](const mission::BehaviourRequest& r) {
        auto centering =
            std::make_shared<navigation::CorridorCentering>(c->reactive.corridorCentering);
        std::shared_ptr<navigation::Behaviour> layer = centering;
        const auto leg = taughtLeg(*views, r);
        if (leg && r.course && r.leg->type == store::EdgeType::Corridor &&
            !c->leaveOut.count("corridor_alignment"))
          layer = std::make_shared<navigation::CorridorFrameAlignment>(centering, r.course,
                                                                       leg->from, leg->to);
        return nearNode(*c, *views, r, std::move(layer), navigation::NodeZone::PassiveInside);
      });
    // Constant velocity along the taught edge: towards the target node's taught pose relative
    // to the start node's, then its taught heading (taught_course.h).
    add("constant_velocity", [c, views](const mission::BehaviourRequest& r) {
      navigation::TaughtCourseSettings ts;
      ts.speed = c->reactive.corridorCentering.speed;
      // Into a docking node the course ends short, where the final docking starts.
      if (dockingReference(*c, *views, r.target.id)) {
        ts.standoff = c->dockingStandoff;
        ts.doneAtEnd = true;
      }
      if (const auto leg = taughtLeg(*views, r))
        return std::make_shared<navigation::TaughtCourse>(leg->from, leg->to, ts, r.course);
      return std::make_shared<navigation::TaughtCourse>(std::nullopt, std::nullopt, ts);
    });
    add("turn_around",
        [c, views](const mission::BehaviourRequest& r) -> std::shared_ptr<navigation::Behaviour> {
          auto turn = std::make_shared<navigation::TurnAround>(c->reactive.turnAround, r.memory);
          return nearNode(*c, *views, r, turn, navigation::NodeZone::PassiveInside,
                          [turn] { return turn->turning(); });
        });
    add("obstacle_avoidance",
        [c, views](const mission::BehaviourRequest& r) -> std::shared_ptr<navigation::Behaviour> {
          auto s = c->reactive.obstacleAvoidance;
          // sec. 4.5: towards a door "the door posts represent no obstacles"; that avoidance
          // looks at the opening only, without the side-wall memory.
          const bool door = r.target.type == store::NodeType::Door;
          if (door) s.ignorePosts = true;
          auto avoidance = std::make_shared<navigation::ObstacleAvoidance>(
              s, door ? nullptr : std::shared_ptr<const navigation::ReactiveMemory>(r.memory));
          // Near the leg's node the taught course places the robot; avoidance, steering "back
          // to the course" with no usable column, drove it on across the corridor into the
          // plain wall after door 0 (seed 1004). Into a docking node the station ahead is the
          // goal, not an obstacle: there it yields from farther, and the taught course stops at
          // its standoff (seed 1002: avoidance drove into the station; docs/missions.md).
          const bool docking = r.leg && dockingReference(*c, *views, r.target.id);
          return nearNode(*c, *views, r, std::move(avoidance), navigation::NodeZone::PassiveInside,
                          {}, docking ? c->dockingStandoff + c->dockingAvoidanceMargin : 0.0);
        });
    add("door_passing",
        [c, views](const mission::BehaviourRequest& r) -> std::shared_ptr<navigation::Behaviour> {
          // sec. 3.2: the door is expected where the taught odometry poses of the edge's nodes
          // put it, seen from the start node's taught heading (bearing + left, distance).
          navigation::DoorPassingSettings ds;
          if (const auto leg = taughtLeg(*views, r)) {
            const double dx = leg->to.x - leg->from.x, dz = leg->to.z - leg->from.z;
            ds.expectedBearing = geometry::wrapAngle(std::atan2(dx, dz) - leg->from.theta);
            ds.expectedDistance = leg->length();
          }
          const auto pose = views->poses.find(r.target.id);
          const auto door =
              r.course && r.target.type == store::NodeType::Door && pose != views->poses.end()
                  ? std::optional(taughtPose(pose->second))
                  : std::nullopt;
          // With the mission's course frame placed, the door node's taught pose through it.
          if (door && r.course->placed()) ds.expectedDoorAt = r.course->toSession(*door);
          auto passing = std::make_shared<navigation::DoorPassing>(c->omni, c->omniHeight, ds);
          if (!door) return passing;
          // Through a door node's doorway, the door places the mission's course frame.
          return std::make_shared<navigation::PlaceFrameThroughDoor>(std::move(passing), r.course,
                                                                     *door);
        });
    // Homing arriving at a node places the mission's course frame there (course_frame.h).
    add("homing",
        [c, views](const mission::BehaviourRequest& r) -> std::shared_ptr<navigation::Behaviour> {
          auto homing = homingLayer(*c, *views, r);
          const auto pose = views->poses.find(r.target.id);
          if (!homing || !r.course || pose == views->poses.end()) return homing;
          // On a leg (engaging on the view, not always active), only near its node.
          if (c->engageMatches > 0)
            homing = nearNode(*c, *views, r, std::move(homing), navigation::NodeZone::ActiveInside);
          return std::make_shared<navigation::PlaceFrameOnArrival>(std::move(homing), r.course,
                                                                   taughtPose(pose->second));
        });
  };
}

}  // namespace visnav::app
