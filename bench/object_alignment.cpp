#include "object_alignment.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "visnav/navigation/recognition_rule.h"
#include "visnav/sim/arm_models.h"
#include "visnav/sim/view_hemisphere.h"

namespace visnav::bench {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector3d kBoxSize(0.05, 0.09, 0.04);
constexpr double kPreGraspDistance = 0.15, kLookElevation = 60.0, kLookDistance = 0.22;
constexpr int kFeaturesPerFace = 400;
constexpr int kLogoPerFace = 80;  // the tea box's features that are the cereal box's logo
// The arm reaches a view when it gets this close (else the view is not captured).
constexpr double kReachMm = 5.0, kReachDeg = 2.0;

Eigen::Vector3d objectCentre(const WorkcellPlacement& p) {
  return {p.ahead, 0.0, p.tableTop + 0.5 * kBoxSize.z()};
}

Eigen::Isometry3d onTable(const WorkcellPlacement& p) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = objectCentre(p);
  return m;
}

sim::EyeInHandArm armAt(const Eigen::Isometry3d& wMb, const Eigen::VectorXd& q) {
  return sim::EyeInHandArm(sim::katana5Chain(), wMb, q);
}

/// The camera looking at the object's centre from `distance`, `elevationDeg` above the table,
/// from the arm's side in the vertical plane through the arm's base axis and the object.
Eigen::Isometry3d inPlaneView(const WorkcellPlacement& p, double elevationDeg, double distance) {
  return sim::hemisphereCamera({180.0, elevationDeg, distance}, objectCentre(p));
}

/// The joints of the look pose: 60° above the object, 0.22 m from it.
Eigen::VectorXd lookJoints(const WorkcellPlacement& p) {
  auto arm = armAt(armMount(), sim::homeJoints(sim::katana5Chain()));
  arm.moveTowards(inPlaneView(p, kLookElevation, kLookDistance));
  return arm.joints();
}

}  // namespace

sim::FeatureScene workcellObject(const std::string& name, const WorkcellPlacement& placement) {
  auto cereal = sim::texturedCuboid(kBoxSize, kFeaturesPerFace, 11, onTable(placement));
  cereal.maxIncidenceDeg = 60.0;
  if (name == "cereal box") return cereal;
  if (name == "tea box") {
    auto tea = sim::texturedCuboid(kBoxSize, kFeaturesPerFace, 12, onTable(placement));
    tea.maxIncidenceDeg = 60.0;
    for (std::size_t i = 0; i < tea.features.size(); ++i) {
      if (int(i) % kFeaturesPerFace < kLogoPerFace)
        tea.features[i] = cereal.features[i];  // the shared logo: the same printed points
      else
        tea.features[i].id += 100000;
    }
    return tea;
  }
  throw std::invalid_argument("unknown object '" + name + "' (known: cereal box, tea box)");
}

Eigen::Isometry3d armMount() {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = Eigen::Vector3d(0.10, 0.0, 0.30);  // the top plate, ahead of the axle
  return m;
}

Eigen::Isometry3d armBaseInWorkcell(const geometry::RobotPose& robot) {
  // RobotPose: x lateral (left), z forward, theta from forward towards left (docs/frames.md).
  Eigen::Isometry3d dMr = Eigen::Isometry3d::Identity();
  dMr.translation() = Eigen::Vector3d(robot.z, robot.x, 0.0);
  dMr.linear() = Eigen::AngleAxisd(robot.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return dMr * armMount();
}

ViewGraphScenario workcellScenario(const std::string& object, std::uint64_t seed,
                                   const WorkcellPlacement& placement) {
  ViewGraphScenario s;
  s.name = object;
  s.camera = geometry::CameraIntrinsics::centred(640, 480, 600.0);
  s.scene = workcellObject(object, placement);
  sim::ProjectedFeatureCamera capture(s.camera, s.scene, s.noise, seed + 1000);
  const Eigen::VectorXd look = lookJoints(placement);
  // A 5-DOF arm reaches a view of the object's centre only from the vertical plane through its
  // base axis and the object: views there (elevation, distance), then the base turned and the
  // wrist rolled from each (the object off-centre, the image rotated), as an operator would jog.
  const auto sweep = [&](int e, double r, int yaw, int roll) {
    auto arm = armAt(armMount(), look);
    const auto err = arm.moveTowards(inPlaneView(placement, e, r));
    if (1000.0 * err.translationNorm() > kReachMm || err.angle() / kDeg > kReachDeg) return;
    Eigen::VectorXd q = arm.joints();
    q[0] += yaw * kDeg;
    q[4] += roll * kDeg;
    if (!arm.chain().withinLimits(q)) return;
    arm.setJoints(q);
    viewgraph::ReferenceView v;
    v.name = std::to_string(e) + "deg " + std::to_string(int(std::lround(100 * r))) + "cm " +
             std::to_string(yaw) + "/" + std::to_string(roll);
    v.pose = arm.pose();
    v.image = viewImage(capture.view(*v.pose));
    if (v.image.features.size() < 20) return;
    if (e == 90 && yaw == 0 && roll == 0 && r == kPreGraspDistance) {
      v.name = "pre-grasp";
      s.goal = int(s.views.size());
    }
    s.views.push_back(std::move(v));
    s.sparse.push_back(false);
  };
  for (const int e : {50, 60, 70, 80, 90})
    for (const double r : {kPreGraspDistance, kPreGraspDistance + 0.05})
      for (const int yaw : {-12, 0, 12})
        for (const int roll : {-20, 0, 20}) sweep(e, r, yaw, roll);
  {  // and the view the arm looks from when it arrives (the operator's first capture)
    viewgraph::ReferenceView v;
    v.name = "look";
    v.pose = armAt(armMount(), look).pose();
    v.image = viewImage(capture.view(*v.pose));
    s.views.push_back(std::move(v));
    s.sparse.push_back(false);
  }
  if (s.goal < 0) throw std::logic_error("workcell: the arm does not reach the pre-grasp view");
  s.start = armAt(armMount(), look).pose();
  s.trainingRuns = 200;
  // Each view's neighbours: the views one jog step away (<= 5.5 cm and 25°), the moves global
  // servoing makes between references.
  std::vector<std::vector<int>> near(s.views.size());
  for (std::size_t i = 0; i < s.views.size(); ++i)
    for (std::size_t j = 0; j < s.views.size(); ++j) {
      const auto e = sim::taskSpaceError(*s.views[i].pose, *s.views[j].pose);
      if (i != j && e.translationNorm() <= 0.055 && e.angle() <= 25.0 * kDeg)
        near[i].push_back(int(j));
    }
  const auto views = s.views;
  s.trainingStart = [views, near](int v, std::mt19937_64& rng) {
    // Half the runs start at a neighbour of view v (within 1 cm and 4°), so that the cost
    // model's ranges cover the moves between neighbouring references however the runs come
    // out; the others anywhere within 5 cm and 16° of v. The arm gets as near as it can.
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto& around = near.at(std::size_t(v));
    const bool fromNeighbour = !around.empty() && u(rng) < 0.5;
    const double dMax = fromNeighbour ? 0.01 : 0.05, aMax = fromNeighbour ? 4.0 : 16.0;
    std::uniform_real_distribution<double> d(-dMax, dMax), a(-aMax, aMax);
    const int from =
        fromNeighbour ? around[std::size_t(u(rng) * double(around.size())) % around.size()] : v;
    Eigen::Isometry3d m = *views.at(std::size_t(from)).pose;
    m.translation() += Eigen::Vector3d(d(rng), d(rng), d(rng));
    m.linear() = m.linear() * (Eigen::AngleAxisd(a(rng) * kDeg, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(a(rng) * kDeg, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(a(rng) * kDeg, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    return m;
  };
  s.carrier = [look](const Eigen::Isometry3d& start) -> std::unique_ptr<sim::CameraCarrier> {
    auto arm = std::make_unique<sim::EyeInHandArm>(armAt(armMount(), look));
    arm->moveTowards(start);
    return arm;
  };
  return s;
}

ViewGraphScenario dockedScenario(const geometry::CameraIntrinsics& camera,
                                 const geometry::RobotPose& robot, const std::string& onTableNow,
                                 const WorkcellPlacement& placement) {
  ViewGraphScenario s;
  s.name = onTableNow.empty() ? "empty table" : onTableNow;
  s.camera = camera;
  s.scene = onTableNow.empty() ? sim::FeatureScene{} : workcellObject(onTableNow, placement);
  s.scene.centre = objectCentre(placement);
  const Eigen::Isometry3d wMb = armBaseInWorkcell(robot);
  const Eigen::VectorXd look = lookJoints(placement);
  s.start = armAt(wMb, look).pose();
  s.carrier = [wMb, look](const Eigen::Isometry3d&) -> std::unique_ptr<sim::CameraCarrier> {
    return std::make_unique<sim::EyeInHandArm>(armAt(wMb, look));
  };
  return s;
}

sim::TaskSpaceError preGraspJointReplay(const geometry::RobotPose& robot,
                                        const WorkcellPlacement& placement) {
  auto taught = armAt(armMount(), lookJoints(placement));
  taught.moveTowards(inPlaneView(placement, 90.0, kPreGraspDistance));
  const auto replay = armAt(armBaseInWorkcell(robot), taught.joints());
  return sim::taskSpaceError(taught.pose(), replay.pose());
}

std::string ObjectRecognition::describe() const {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  for (std::size_t i = 0; i < similarity.size(); ++i)
    o << (i ? ", " : "") << similarity[i].first << " " << similarity[i].second;
  return o.str();
}

ObjectRecognition recogniseObject(const viewgraph::ViewImage& current,
                                  const std::vector<KnownObject>& known) {
  ObjectRecognition r;
  const auto matcher = viewgraph::labelMatcher();
  std::vector<navigation::Activation> activations;
  for (std::size_t k = 0; k < known.size(); ++k) {
    double best = 0.0;
    if (!current.features.empty())
      for (const auto& v : known[k].views)
        best = std::max(best,
                        double(matcher(current, v.image).size()) / double(current.features.size()));
    r.similarity.emplace_back(known[k].name, best);
    activations.push_back({std::int64_t(k), best});
  }
  if (const auto id = navigation::recognise(activations))
    r.recognised = known[std::size_t(*id)].name;
  return r;
}

AlignmentResult alignGripper(const std::string& object, const ViewGraphScenario& docked,
                             const std::vector<KnownObject>& known,
                             const viewgraph::ReferenceViewGraph& graph,
                             const viewgraph::CostModel& model, int goal,
                             const GlobalServoSettings& settings) {
  AlignmentResult r;
  sim::ProjectedFeatureCamera camera(docked.camera, docked.scene, docked.noise, settings.seed + 17);
  r.recognition = recogniseObject(viewImage(camera.view(docked.start)), known);
  if (r.recognition.recognised != object) {
    r.failure =
        "object '" + object + "' not recognised: " +
        (r.recognition.recognised.empty() ? std::string("no known object")
                                          : "the view shows '" + r.recognition.recognised + "'") +
        " (similarity " + r.recognition.describe() + ")";
    return r;
  }
  ViewGraphScenario s = docked;
  s.goal = goal;
  s.sparse.assign(graph.size(), false);
  r.servo = runGlobalServo(s, graph, viewgraph::planToGoal(graph, goal), model, settings);
  r.finalErrorMm = r.servo.residualMm;
  r.finalErrorDeg = r.servo.residualDeg;
  r.aligned = r.servo.converged;
  if (!r.aligned) r.failure = r.servo.failure;
  return r;
}

}  // namespace visnav::bench
