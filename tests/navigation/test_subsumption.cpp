// Subsumption arbiter (fig. 3.6): the highest claiming layer holds the motors, every layer is
// stepped each cycle, a non-finite command from any layer stops the robot and names the layer.

#include <QtTest>
#include <limits>

#include "visnav/navigation/subsumption_arbiter.h"

using namespace visnav;
using namespace visnav::navigation;

namespace {

/// A layer that claims the motors when `claim` is set, counting its steps.
class Scripted : public Behaviour {
 public:
  Scripted(std::string name, double v) : name_(std::move(name)), v_(v) {}
  std::string name() const override { return name_; }
  BehaviourOutput step(const BehaviourInput&) override {
    ++steps;
    BehaviourOutput o;
    o.active = claim;
    o.twist = {v_, 0.1};
    o.reason = claim ? name_ + " wants it" : "idle";
    return o;
  }
  void reset() override { steps = 0; }
  bool claim = false;
  int steps = 0;

 private:
  std::string name_;
  double v_;
};

}  // namespace

class TestSubsumption : public QObject {
  Q_OBJECT
 private slots:
  void highestClaimingLayerWins() {
    auto top = std::make_shared<Scripted>("turn-around", 0.0);
    auto mid = std::make_shared<Scripted>("obstacle avoidance", 0.1);
    auto low = std::make_shared<Scripted>("corridor centering", 0.4);
    SubsumptionArbiter arbiter({top, mid, low});
    low->claim = true;
    auto d = arbiter.step({});
    QCOMPARE(d.winner, 2);
    QCOMPARE(d.output.twist.v, 0.4);
    mid->claim = true;
    d = arbiter.step({});
    QCOMPARE(d.winner, 1);
    QCOMPARE(d.output.twist.v, 0.1);
    QVERIFY(d.layers[1].winner && !d.layers[2].winner && d.layers[2].active);
    QCOMPARE(QString::fromStdString(d.describe()),
             QString("obstacle avoidance: obstacle avoidance wants it"));
    QCOMPARE(top->steps, 2);  // every layer stepped every cycle, winner or not
    QCOMPARE(low->steps, 2);
    mid->claim = low->claim = false;
    d = arbiter.step({});
    QCOMPARE(d.winner, -1);
    QCOMPARE(d.output.twist.v, 0.0);
    QCOMPARE(QString::fromStdString(d.describe()), QString("no layer active"));
    arbiter.reset();
    QCOMPARE(top->steps, 0);
  }

  void nonFiniteCommandStopsAndNamesTheLayer() {
    auto top = std::make_shared<Scripted>("homing", std::numeric_limits<double>::quiet_NaN());
    auto low = std::make_shared<Scripted>("corridor centering", 0.4);
    SubsumptionArbiter arbiter({top, low});
    top->claim = low->claim = true;
    const auto d = arbiter.step({});
    QCOMPARE(d.winner, -1);
    QCOMPARE(d.output.twist.v, 0.0);
    QCOMPARE(d.output.twist.omega, 0.0);
    QVERIFY(!d.output.active);
    QCOMPARE(QString::fromStdString(d.describe()), QString("homing: non-finite command, stopping"));
    // Negative control: the same stack without the broken layer lets the lower one drive.
    top->claim = false;
    QCOMPARE(arbiter.step({}).output.twist.v, 0.4);
  }
};

QTEST_GUILESS_MAIN(TestSubsumption)
#include "test_subsumption.moc"
