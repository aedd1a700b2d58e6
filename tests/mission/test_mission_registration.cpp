// The real registration of a mission's behaviours (app/common/mission_behaviours.h): every layer
// the stacks of sec. 4.5 name is registered, so an edge towards a door node gets a stack with
// door passing; negative control: left out, the stack is refused naming it.
#include <QtTest>

#include "chain_map.h"
#include "mission_behaviours.h"
#include "visnav/mission/registry_behaviour_factory.h"
#include "visnav/navigation/layer_stacks.h"
#include "visnav/navigation/topological_graph.h"
#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"

using namespace visnav;

class TestMissionRegistration : public QObject {
  Q_OBJECT
 private slots:
  void everyStackLayerIsRegistered() {
    QTemporaryDir dir;
    const std::filesystem::path path = dir.filePath("map.db").toStdString();
    std::int64_t mapId = 0;
    std::vector<std::int64_t> nodes;
    {
      auto db = store::Database::open(path);
      mapId = mission::testing::makeChainMap(db, "doors", nodes, 3, 2.0);
      // b is a door 2 m ahead of a: the edge a -> b is a door edge.
      store::MapRepository(db).setNodeType(nodes[1], store::NodeType::Door);
    }
    auto context = app::missionBehaviourContext({}, path, mapId, nullptr);
    auto db = store::Database::open(path, store::OpenMode::MustExist);
    const auto graph = store::MapRepository(db).graph(mapId);
    mission::RegistryBehaviourFactory f{navigation::TopologicalGraph(graph)};
    app::missionBehaviours(context)(f);
    const auto names = f.names();
    for (auto type : {store::NodeType::Corridor, store::NodeType::Door, store::NodeType::Room})
      for (const auto& layer : navigation::layerNames(type))
        QVERIFY2(std::find(names.begin(), names.end(), layer) != names.end(), layer.c_str());

    navigation::RouteLeg toDoor;
    toDoor.from = nodes[0];
    toDoor.to = nodes[1];
    toDoor.type = store::EdgeType::Door;
    toDoor.behaviours = {"obstacle_avoidance", "door_passing"};
    const auto stack = f.edgeStack(toDoor, store::NodeType::Door);
    QVERIFY2(stack.arbiter, stack.reason.c_str());
    QCOMPARE(stack.arbiter->layers().size(), std::size_t(2));

    context.leaveOut = {"door_passing"};
    mission::RegistryBehaviourFactory without{navigation::TopologicalGraph(graph)};
    app::missionBehaviours(context)(without);
    const auto refused = without.edgeStack(toDoor, store::NodeType::Door);
    QVERIFY(!refused.arbiter);
    QVERIFY2(refused.reason.find("door_passing") != std::string::npos, refused.reason.c_str());
  }
};

QTEST_GUILESS_MAIN(TestMissionRegistration)
#include "test_mission_registration.moc"
