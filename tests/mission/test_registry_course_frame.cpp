// The course frame the RegistryBehaviourFactory keeps for a mission run (course_frame.h): where
// the run's localization orients it at the start node, how it sees the next node for the
// executor's arrival gate, and how a heading measured at a node nearby turns it. Controls: no
// measured heading places nothing; a turning robot, a far node and an old localization step
// leave the frame as it is.
#include <QtTest>
#include <cmath>

#include "mission_doubles.h"
#include "visnav/mission/registry_behaviour_factory.h"

using namespace visnav;
using namespace visnav::mission;
using mission::testing::lineMap;

namespace {

navigation::LocalizationStatus atNode(std::int64_t node, double heading, std::uint64_t seq) {
  navigation::LocalizationStatus s;
  s.state = navigation::LocalizationState::AtNode;
  s.node = node;
  s.headingToNode = heading;
  s.sequence = seq;
  return s;
}

}  // namespace

class TestRegistryCourseFrame : public QObject {
  Q_OBJECT
 private slots:
  void orientsAtTheStartAndSeesTheNode() {
    // lineMap: node 2 taught 2 m ahead (+z) of node 1. The robot is recognised at node 1 at
    // odometry (5, 1) heading 0.3 rad.
    RegistryBehaviourFactory f{navigation::TopologicalGraph(lineMap(3))};
    const geometry::RobotPose start{5.0, 1.0, 0.3};
    QVERIFY(!f.nodeSeenFrom(2, start));  // no frame yet: the executor keeps its own gate
    f.localizedAt(1, start, 0.0);
    auto seen = *f.nodeSeenFrom(2, start);  // as if it stood on node 1's pose: 2 m ahead
    QVERIFY(std::abs(seen.x) < 1e-9 && std::abs(seen.z - 2.0) < 1e-9 &&
            std::abs(seen.theta) < 1e-9);
    // Measured 0.3 rad left of node 1's heading: the taught +z is this session's +z, so node 2
    // lies at (5, 3), to the robot's right, its heading 0.3 rad right of the robot's.
    f.beginRun();
    f.localizedAt(1, start, 0.3);
    seen = *f.nodeSeenFrom(2, start);
    QVERIFY(std::abs(std::hypot(seen.x, seen.z) - 2.0) < 1e-9);
    QVERIFY(std::abs(std::atan2(seen.x, seen.z) + 0.3) < 1e-9 && std::abs(seen.theta + 0.3) < 1e-9);
    // Control: without a measured heading nothing is placed.
    f.beginRun();
    f.localizedAt(1, start, std::nullopt);
    QVERIFY(!f.nodeSeenFrom(2, start));
  }

  void aHeadingMeasuredNearANodeTurnsTheFrameAboutTheRobot() {
    // The frame was placed with 0.05 rad of heading error; the robot, driving straight, is 1 m
    // before node 2 and measures its heading there: 0.05 rad left of node 2's (which is 0).
    RegistryBehaviourFactory f{navigation::TopologicalGraph(lineMap(3))};
    f.localizedAt(1, {0.0, 0.0, 0.0}, -0.05);  // wrong by 0.05 rad
    const geometry::RobotPose here{0.0, 1.0, 0.05};
    for (int i = 0; i < 12; ++i) f.localizationSeen(atNode(1, 0.0, 1), here, 0.1 * i);  // steady
    const auto before = *f.nodeSeenFrom(2, here);
    const auto turn = f.localizationSeen(atNode(2, 0.05, 2), here, 1.2);
    QVERIFY(turn && std::abs(*turn + 0.3 * 0.05) < 1e-9);  // a share of the error at a time
    for (std::uint64_t k = 3; k < 30; ++k) f.localizationSeen(atNode(2, 0.05, k), here, 1.2);
    const auto after = *f.nodeSeenFrom(2, here);
    qInfo("node 2 seen %.3f m / %.4f rad before, %.3f m / %.4f rad after", before.x, before.theta,
          after.x, after.theta);
    QVERIFY(std::abs(after.theta + 0.05) < 1e-4);  // the node's heading 0.05 rad right of the robot
    QVERIFY(std::abs(std::hypot(after.x, after.z) - std::hypot(before.x, before.z)) < 1e-9);
    QVERIFY(std::abs(before.theta) < 1e-9);  // before: the node's heading the robot's
    // Controls: the same step again (an old localization), an outlier, a turning robot, a node
    // too far.
    QVERIFY(!f.localizationSeen(atNode(2, 0.3, 29), here, 1.3));
    QVERIFY(!f.localizationSeen(atNode(2, 0.3, 30), here, 1.3));  // 0.25 rad off: an outlier
    QVERIFY(std::abs(f.nodeSeenFrom(2, here)->theta - after.theta) < 1e-12);
    RegistryBehaviourFactory turning{navigation::TopologicalGraph(lineMap(3))};
    turning.localizedAt(1, {0.0, 0.0, 0.0}, -0.05);
    for (int i = 0; i < 12; ++i)
      turning.localizationSeen(atNode(1, 0.0, 1), {0.0, 1.0, 0.05 + 0.05 * (11 - i)}, 0.1 * i);
    QVERIFY(!turning.localizationSeen(atNode(2, 0.05, 2), here, 1.2));
    RegistryBehaviourFactory far{navigation::TopologicalGraph(lineMap(3))};
    far.localizedAt(1, {0.0, 0.0, 0.0}, -0.05);
    const geometry::RobotPose back{0.0, -1.0, 0.05};  // 3 m from node 2
    for (int i = 0; i < 12; ++i) far.localizationSeen(atNode(1, 0.0, 1), back, 0.1 * i);
    QVERIFY(!far.localizationSeen(atNode(2, 0.05, 2), back, 1.2));
  }
};

QTEST_GUILESS_MAIN(TestRegistryCourseFrame)
#include "test_registry_course_frame.moc"
