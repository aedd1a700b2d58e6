// The reactive layers on synthetic perception frames (no rendering): side-wall memory persists
// exactly n cycles and keeps obstacle avoidance off the wall's side (negative control: n = 0
// turns toward the wall at once), the textureless-plane memory is forgotten when confident cells
// reappear there, the door node's obstacle avoidance ignores the posts (negative control: the
// corridor one stops for them), the layer stacks per node type (fig. 3.6, sec. 4.5), corridor
// centering's sign on synthetic peripheral flow, and the navigation schedule's checks.

#include <QtTest>
#include <cmath>
#include <numbers>

#include "navigation_schedule.h"
#include "visnav/navigation/layer_stacks.h"
#include "visnav/vision/perception_pipeline.h"

using namespace visnav;
using namespace visnav::navigation;
using namespace std::chrono_literals;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// A 10 x 5 grid over the 200 x 90 frontal view (column c looks at atan((cx - u) / fx)); every
/// cell of column c has ttc[c] and confidence conf[c]. Enough frontal flow vectors ahead that
/// the view is not textureless.
std::shared_ptr<vision::PerceptionFrame> frame(std::uint64_t number, const std::vector<double>& ttc,
                                               const std::vector<double>& conf,
                                               bool sideWallRight = false) {
  auto m = std::make_shared<vision::MotionProducts>();
  m->omni = true;
  m->frontalK = {200, 90, 130.3, 130.3, 99.5, 44.5};
  auto& f = m->ttc;
  f.rows = 5, f.cols = 10;
  f.cells.resize(50);
  f.columnTtc = ttc;
  f.columnConfidence = conf;
  f.excluded.assign(10, 0);
  for (int c = 0; c < 10; ++c) {
    f.columnDirectionRad.push_back(std::atan((99.5 - ((c + 0.5) * 20 - 0.5)) / 130.3));
    for (int r = 0; r < 5; ++r)
      f.cells[std::size_t(r * 10 + c)] = {ttc[std::size_t(c)], conf[std::size_t(c)]};
  }
  if (sideWallRight) {
    f.sideWallRight = true;
    for (int c = 4; c < 10; ++c) f.excluded[std::size_t(c)] = 1;
  }
  m->frontalFlow.dt = 0.2;
  for (int i = 0; i < 40; ++i)
    m->frontalFlow.vectors.push_back({{99.5f + float(i % 8), 40.f}, {99.5f + float(i % 8), 41.f}});
  auto p = std::make_shared<vision::PerceptionFrame>();
  p->number = number;
  p->motion = std::move(m);
  return p;
}

BehaviourInput input(std::shared_ptr<vision::PerceptionFrame> f, double t) {
  BehaviourInput in;
  in.time = t;
  in.velocity = {0.3, 0.0};
  in.perception = std::move(f);
  return in;
}

class Named final : public Behaviour {
 public:
  explicit Named(std::string n) : n_(std::move(n)) {}
  std::string name() const override { return n_; }
  BehaviourOutput step(const BehaviourInput&) override { return {}; }

 private:
  std::string n_;
};

/// Runs `cycles` frames: a side wall on the right for the first 3, then none; the obstacle ahead
/// (ttc 2 s in the middle) stays; the right side is the more attractive one once the wall is
/// gone. Returns per frame whether the memory holds the wall and the heading obstacle avoidance
/// chose (+ = left).
std::vector<std::pair<bool, double>> sideWallRun(int n, int cycles) {
  ReactiveMemorySettings ms;
  ms.sideWallCycles = n;
  auto memory = std::make_shared<ReactiveMemory>(ms);
  TurnAround turn({}, memory);
  ObstacleAvoidance oa({}, memory);
  std::vector<std::pair<bool, double>> out;
  // Columns 0..9 from left to right; 4, 5 in the path. The left is fine, the right better.
  const std::vector<double> ttc = {6, 6, 6, 6, 2, 2, 12, 12, 12, 12};
  const std::vector<double> withWall = {6, 6, 6, 6, 2, 0, 0, 0, 0, 0};
  const std::vector<double> conf = {0.6, 0.6, 0.6, 0.6, 0.8, 0.8, 0.9, 0.9, 0.9, 0.9};
  const std::vector<double> wallConf = {0.6, 0.6, 0.6, 0.6, 0.8, 0, 0, 0, 0, 0};
  for (int i = 0; i < cycles; ++i) {
    const bool wall = i < 3;
    auto in = input(
        frame(std::uint64_t(i + 1), wall ? withWall : ttc, wall ? wallConf : conf, wall), 0.1 * i);
    turn.step(in);
    const auto o = oa.step(in);
    out.emplace_back(memory->sideWallRight(), o.twist.omega);
  }
  return out;
}

}  // namespace

class TestReactiveLayers : public QObject {
  Q_OBJECT
 private slots:
  void sideWallMemoryPersistsNCycles() {
    const int n = 5;
    const auto run = sideWallRun(n, 12);
    for (std::size_t i = 0; i < run.size(); ++i)
      qInfo() << "cycle" << i << "remembered" << run[i].first << "omega" << run[i].second;
    for (int i = 0; i < 12; ++i) {
      const bool expected = i < 3 + n;  // seen in cycles 0..2, remembered in the next n
      QCOMPARE(run[std::size_t(i)].first, expected);
      if (i >= 3 && i < 3 + n)
        QVERIFY2(run[std::size_t(i)].second >= 0.0, "turned toward the remembered wall");
    }
    QVERIFY2(run[3 + n].second < 0.0, "the free right side not chosen after the memory lapsed");
  }

  void withoutMemoryItTurnsTowardTheWallAtOnce() {
    const auto run = sideWallRun(0, 5);
    QVERIFY(!run[3].first);
    QVERIFY2(run[3].second < 0.0, qPrintable(QString::number(run[3].second)));
  }

  void texturelessPlaneForgottenWhenTextureReturns() {
    ReactiveMemorySettings ms;
    ms.texturelessPlaneCycles = 4;
    ReactiveMemory memory(ms);
    memory.rememberTexturelessPlane(0.0, 37.5 * kDeg);
    QVERIFY(memory.intoTexturelessPlane(10 * kDeg));
    QVERIFY(!memory.intoTexturelessPlane(60 * kDeg));
    const std::vector<double> none(10, 0.0), some(10, 0.5);
    auto empty = frame(1, none, none);
    memory.update(empty->motion->ttc, 0.0);
    QVERIFY(memory.intoTexturelessPlane(0.0));
    // Facing away (yaw 180 deg) nothing is seen of it: it decays after n cycles.
    for (int i = 0; i < 2; ++i) memory.update(frame(2, some, some)->motion->ttc, std::numbers::pi);
    QVERIFY(memory.intoTexturelessPlane(0.0));
    memory.update(frame(3, some, some)->motion->ttc, std::numbers::pi);
    QVERIFY(!memory.intoTexturelessPlane(0.0));
    // Confident cells where it was: forgotten at once.
    memory.rememberTexturelessPlane(0.0, 37.5 * kDeg);
    memory.update(frame(4, some, some)->motion->ttc, 0.0);
    QVERIFY(!memory.intoTexturelessPlane(0.0));
  }

  void doorAvoidanceIgnoresThePosts() {
    // The posts: near (ttc 1.2 s) and confident in the columns 15-30 deg either side; the opening
    // in the middle is clear.
    const std::vector<double> ttc = {9, 1.2, 1.2, 9, 9, 9, 9, 1.2, 1.2, 9};
    const std::vector<double> conf(10, 0.8);
    ObstacleAvoidanceSettings door;
    door.ignorePosts = true;
    door.pathHalfAngleDeg = 25.0;
    ObstacleAvoidanceSettings corridor;
    corridor.pathHalfAngleDeg = 25.0;
    ObstacleAvoidance doorOa(door), corridorOa(corridor);
    const auto in = input(frame(1, ttc, conf), 0.0);
    QVERIFY2(!doorOa.step(in).active, "the door node's obstacle avoidance stopped for the posts");
    QVERIFY(corridorOa.step(in).active);  // negative control: the posts are obstacles otherwise
  }

  void layerStacksPerNodeType() {
    auto homing = std::make_shared<Named>("homing");
    auto door = std::make_shared<Named>("door passing");
    QCOMPARE(
        QString::fromStdString(describeLayerStack(
            store::NodeType::Corridor, *makeLayerStack(store::NodeType::Corridor, homing, door))),
        QString("corridor: turn around > obstacle avoidance > homing > corridor centering"));
    QCOMPARE(QString::fromStdString(describeLayerStack(
                 store::NodeType::Door, *makeLayerStack(store::NodeType::Door, homing, door))),
             QString("door: obstacle avoidance (door) > door passing"));
    QCOMPARE(QString::fromStdString(describeLayerStack(
                 store::NodeType::Room, *makeLayerStack(store::NodeType::Room, homing, door))),
             QString("room: turn around > obstacle avoidance > homing"));
    // Null homing / door passing are left out.
    QCOMPARE(QString::fromStdString(
                 describeLayerStack(store::NodeType::Corridor,
                                    *makeLayerStack(store::NodeType::Corridor, nullptr, nullptr))),
             QString("corridor: turn around > obstacle avoidance > corridor centering"));
    QCOMPARE(makeLayerStack(store::NodeType::Door, nullptr, nullptr)->layers().size(),
             std::size_t(1));
  }

  void centeringTurnsAwayFromTheNearerWall() {
    // Synthetic peripheral flow of two parallel walls, 0.6 m left and 1.8 m right, v = 0.3 m/s:
    // a wall point at bearing phi moves at phi_dot = v sin^2(phi) / d.
    auto make = [](double dLeft, double dRight, std::uint64_t number) {
      auto m = std::make_shared<vision::MotionProducts>();
      m->omni = true;
      m->leftK = m->rightK = {200, 90, 130.3, 130.3, 99.5, 44.5};
      const double dt = 0.2, v = 0.3;
      for (int side = 0; side < 2; ++side) {
        auto& flow = side == 0 ? m->leftFlow : m->rightFlow;
        const double a0 = side == 0 ? 75 * kDeg : -75 * kDeg, d = side == 0 ? dLeft : dRight;
        flow.dt = dt;
        for (double phi = 48 * kDeg; phi < 110 * kDeg; phi += 4 * kDeg) {
          const double phi1 = phi + v * std::sin(phi) * std::sin(phi) / d * dt;
          auto px = [&](double az) {  // azimuth = a0 - atan((u - cx) / fx)
            const double signedAz = side == 0 ? az : -az;
            return float(99.5 + 130.3 * std::tan(a0 - signedAz));
          };
          flow.vectors.push_back({{px(phi), 40.f}, {px(phi1), 40.f}});
        }
      }
      auto p = std::make_shared<vision::PerceptionFrame>();
      p->number = number;
      p->motion = std::move(m);
      return p;
    };
    CorridorCenteringSettings s;
    CorridorCentering cc(s);
    const auto o = cc.step(input(make(0.6, 1.8, 1), 0.0));
    qInfo() << "nearness left" << cc.left().nearness << "right" << cc.right().nearness << "omega"
            << o.twist.omega;
    QVERIFY(o.active);
    QVERIFY(std::abs(cc.left().nearness - 0.3 / 0.6) < 0.02);
    QVERIFY(std::abs(cc.right().nearness - 0.3 / 1.8) < 0.02);
    QVERIFY2(o.twist.omega < -0.05, "does not turn right, away from the nearer left wall");
    s.flipSign = true;  // negative control
    CorridorCentering flipped(s);
    QVERIFY(flipped.step(input(make(0.6, 1.8, 1), 0.0)).twist.omega > 0.05);
    CorridorCentering centred;
    QVERIFY(std::abs(centred.step(input(make(1.2, 1.2, 1), 0.0)).twist.omega) < 0.01);
  }

  void scheduleChecksItsRates() {
    app::NavigationSchedule s;
    QVERIFY(s.validate().empty());
    s.behaviours = 200ms;
    QVERIFY(s.validate().find("'behaviours'") != std::string::npos);
    s = {};
    s.localization = 1s;
    QVERIFY(s.validate().find("'localization'") != std::string::npos);
    s = {};
    s.perception = 200ms;
    QVERIFY(s.validate().find("'perception'") != std::string::npos);
  }
};

QTEST_MAIN(TestReactiveLayers)
#include "test_reactive_layers.moc"
