// The mission's behaviour plumbing without rendering: the homing layer hands its reference view
// to perception (first step, after reset, not again while unchanged) and engages on a corridor
// edge only once the view is matched; the mission factory takes its layer order from
// navigation::layerPriority (layer_stacks.h) and gives each stack one ReactiveMemory shared by
// turn_around and obstacle_avoidance.
#include <QtTest>

#include "visnav/mission/registry_behaviour_factory.h"
#include "visnav/navigation/homing_layer.h"
#include "visnav/navigation/layer_stacks.h"
#include "visnav/vision/perception_pipeline.h"

using namespace visnav;

namespace {

std::shared_ptr<vision::FeatureSet> featureSet(int n) {
  auto s = std::make_shared<vision::FeatureSet>();
  for (int i = 0; i < n; ++i) {
    vision::AugmentedFeature f;
    f.u = 40.0 + 10.0 * (i % 20);
    f.v = 40.0 + 12.0 * (i / 20);
    f.sigma = 2.0;
    s->features.push_back(f);
  }
  return s;
}

/// A perception frame whose features matched `matches` of `reference`.
std::shared_ptr<const vision::PerceptionFrame> frameAgainst(
    std::shared_ptr<const vision::FeatureSet> reference, int matches) {
  auto fp = std::make_shared<vision::FeatureProducts>();
  fp->features = *featureSet(matches);
  fp->reference = std::move(reference);
  for (int i = 0; i < matches; ++i) fp->matches.push_back({i, i, 10.f, 40.f});
  auto f = std::make_shared<vision::PerceptionFrame>();
  f->number = 1;
  f->features = std::move(fp);
  return f;
}

class CountingBehaviour final : public navigation::Behaviour {
 public:
  explicit CountingBehaviour(std::string n) : n_(std::move(n)) {}
  std::string name() const override { return n_; }
  navigation::BehaviourOutput step(const navigation::BehaviourInput&) override { return {}; }
  std::string n_;
};

store::NodeRecord node(std::int64_t id, store::NodeType type) {
  store::NodeRecord n;
  n.id = id;
  n.mapId = 1;
  n.type = type;
  n.name = "n" + std::to_string(id);
  return n;
}

}  // namespace

class TestMissionBehaviours : public QObject {
  Q_OBJECT
 private slots:
  void homingLayerHandsItsReferenceToPerception() {
    auto view = featureSet(30);
    navigation::VisualHomingSettings hs;
    auto homing = std::make_shared<navigation::VisualHoming>(
        navigation::makeHomingControl(navigation::HomingController::Moments), hs);
    homing->setReferences({{view, 0.0, 0.0, nullptr, "corridor z 9"}});
    std::vector<const vision::FeatureSet*> handed;
    navigation::HomingLayer layer(
        homing, [&](std::shared_ptr<const vision::FeatureSet> v) { handed.push_back(v.get()); });
    navigation::BehaviourInput in;
    auto out = layer.step(in);
    QCOMPARE(handed.size(), std::size_t(1));
    QCOMPARE(handed[0], view.get());
    QVERIFY(out.active);  // holds: no features yet
    in.time = 0.1;
    in.perception = frameAgainst(view, 30);
    layer.step(in);
    layer.step(in);
    QCOMPARE(handed.size(), std::size_t(1));  // unchanged: not handed again
    layer.reset();
    layer.step(in);
    QCOMPARE(handed.size(), std::size_t(2));  // a new stack: handed again
    QCOMPARE(layer.handovers(), 2);
  }

  void homingLayerEngagesOnlyWhenTheViewIsMatched() {
    auto view = featureSet(30);
    navigation::VisualHomingSettings hs;
    auto homing = std::make_shared<navigation::VisualHoming>(
        navigation::makeHomingControl(navigation::HomingController::Moments), hs);
    homing->setReferences({{view, 0.0, 0.0, nullptr, "corridor z 9"}});
    navigation::HomingLayer layer(homing, [](std::shared_ptr<const vision::FeatureSet>) {}, {15});
    navigation::BehaviourInput in;
    in.perception = frameAgainst(view, 5);
    auto out = layer.step(in);
    QVERIFY2(!out.active, out.reason.c_str());  // corridor centering below drives
    QVERIFY(out.reason.find("5 matches < 15") != std::string::npos);
    // Matches against another view do not count.
    in.perception = frameAgainst(featureSet(30), 30);
    QVERIFY(!layer.step(in).active);
    in.perception = frameAgainst(view, 20);
    out = layer.step(in);
    QVERIFY2(out.active, out.reason.c_str());
    QVERIFY(layer.engaged());
    in.perception = frameAgainst(view, 9);  // hysteresis: above half of 15
    QVERIFY(layer.step(in).active);
    in.perception = frameAgainst(view, 3);
    QVERIFY(!layer.step(in).active);
    // Negative control: without engageMatches the layer is always active (holds the robot).
    navigation::HomingLayer always(homing, [](std::shared_ptr<const vision::FeatureSet>) {}, {0});
    in.perception = frameAgainst(view, 3);
    QVERIFY(always.step(in).active);
  }

  void homingLayerWaitsForAShareOfTheView() {
    // A view down a corridor: 30 of its 857 features match from 7 m (measured, docs/missions.md);
    // that is no view to home on yet. The share rule keeps the layer passive until a quarter of
    // the view is matched, and holds it down to an eighth once engaged.
    auto view = featureSet(857);
    navigation::VisualHomingSettings hs;
    auto homing = std::make_shared<navigation::VisualHoming>(
        navigation::makeHomingControl(navigation::HomingController::Moments), hs);
    homing->setReferences({{view, 0.0, 0.0, nullptr, "corridor z 9"}});
    navigation::HomingLayerSettings ls;
    ls.engageMatches = 15;
    ls.engageFraction = 0.25;
    navigation::HomingLayer layer(
        homing, [](std::shared_ptr<const vision::FeatureSet>) {}, ls);
    navigation::BehaviourInput in;
    in.perception = frameAgainst(view, 30);
    auto out = layer.step(in);
    QVERIFY2(!out.active, out.reason.c_str());
    QVERIFY2(out.reason.find("30 matches of 857 (4 % < 25 %)") != std::string::npos,
             out.reason.c_str());
    in.perception = frameAgainst(view, 220);  // 26 %
    QVERIFY(layer.step(in).active);
    in.perception = frameAgainst(view, 120);  // 14 %: above half of 25 %
    QVERIFY(layer.step(in).active);
    in.perception = frameAgainst(view, 100);  // 12 %
    QVERIFY(!layer.step(in).active);
    // Negative control: the count alone (as before) engages on the 30 far matches.
    navigation::HomingLayer countOnly(homing, [](std::shared_ptr<const vision::FeatureSet>) {},
                                      {15});
    in.perception = frameAgainst(view, 30);
    QVERIFY(countOnly.step(in).active);

    // Near the end of the taught edge (fractionUntilDistance driven) the matches alone engage.
    ls.fractionUntilDistance = 5.6;
    navigation::HomingLayer nearEnd(
        homing, [](std::shared_ptr<const vision::FeatureSet>) {}, ls);
    in.perception = frameAgainst(view, 30);
    for (double z : {0.0, 2.0, 5.5}) {
      in.odometry = {0.0, z, 0.0};
      QVERIFY2(!nearEnd.step(in).active, qPrintable(QString::number(z)));
    }
    in.odometry = {0.0, 5.7, 0.0};
    QVERIFY(nearEnd.step(in).active);
    in.perception = frameAgainst(view, 5);  // below half the count: passive again
    QVERIFY(!nearEnd.step(in).active);
  }

  void factoryOrderComesFromTheLayerStacks() {
    store::MapGraph g;
    g.map.id = 1;
    g.nodes = {node(1, store::NodeType::Corridor), node(2, store::NodeType::Corridor),
               node(3, store::NodeType::Door)};
    mission::RegistryBehaviourFactory f{navigation::TopologicalGraph(g)};
    navigation::RouteLeg corridor;
    corridor.from = 1;
    corridor.to = 2;
    corridor.behaviours = {"corridor_following", "obstacle_avoidance", "turn_around"};
    QCOMPARE(f.layersFor(corridor, store::NodeType::Corridor),
             navigation::layerNames(store::NodeType::Corridor));
    navigation::RouteLeg door;
    door.from = 2;
    door.to = 3;
    door.behaviours = {"door_passing", "obstacle_avoidance"};
    QCOMPARE(f.layersFor(door, store::NodeType::Door),
             navigation::layerNames(store::NodeType::Door));
    QVERIFY(navigation::layerPriority("turn_around") <
            navigation::layerPriority("corridor_following"));
    QVERIFY(navigation::layerPriority("no such behaviour") >
            navigation::layerPriority("constant_velocity"));
    // The teach mode's names (teach edge_rules.h) sort into the same order.
    navigation::RouteLeg taught = corridor;
    taught.behaviours = {"obstacle_avoidance", "constant_velocity", "corridor_centering"};
    QCOMPARE(f.layersFor(taught, store::NodeType::Corridor),
             (std::vector<std::string>{"turn_around", "obstacle_avoidance", "homing",
                                       "corridor_centering", "constant_velocity"}));
  }

  void oneReactiveMemoryPerStack() {
    store::MapGraph g;
    g.map.id = 1;
    g.nodes = {node(1, store::NodeType::Corridor), node(2, store::NodeType::Corridor)};
    mission::RegistryBehaviourFactory f{navigation::TopologicalGraph(g)};
    std::vector<std::pair<std::string, navigation::ReactiveMemory*>> seen;
    for (const char* n : {"corridor_following", "obstacle_avoidance", "turn_around", "homing"})
      f.add(n, [&seen, n](const mission::BehaviourRequest& r) {
        seen.push_back({n, r.memory.get()});
        return std::make_shared<CountingBehaviour>(n);
      });
    navigation::RouteLeg leg;
    leg.from = 1;
    leg.to = 2;
    leg.behaviours = {"corridor_following", "obstacle_avoidance", "turn_around"};
    QVERIFY(f.edgeStack(leg, store::NodeType::Corridor).arbiter);
    QCOMPARE(seen.size(), std::size_t(4));
    QVERIFY(seen[0].second != nullptr);
    for (const auto& s : seen) QCOMPARE(s.second, seen[0].second);
    auto* first = seen[0].second;
    seen.clear();
    auto second = f.edgeStack(leg, store::NodeType::Corridor);
    QVERIFY(second.arbiter);
    QVERIFY(seen[0].second != first || seen[0].second == nullptr);
    // Negative control: a missing maker names itself.
    mission::RegistryBehaviourFactory bare{navigation::TopologicalGraph(g)};
    const auto none = bare.edgeStack(leg, store::NodeType::Corridor);
    QVERIFY(!none.arbiter);
    QVERIFY(none.reason.find("corridor_following") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestMissionBehaviours)
#include "test_mission_behaviours.moc"
