// Gamepad mapping: dead zone with rescaling, dead-man, e-stop, speed scaling, directions
// (stick up = forward, stick left = turn left), pan-tilt on the right stick, bad settings.

#include <QtTest>
#include <limits>

#include "visnav/hardware/gamepad_mapping.h"

using namespace visnav::hardware;

namespace {

GamepadState pad(std::initializer_list<std::pair<GamepadAxis, double>> axes,
                 std::initializer_list<GamepadButton> buttons) {
  GamepadState s;
  s.connected = true;
  s.name = "test pad";
  for (const auto& [a, v] : axes) s.axes[static_cast<std::size_t>(a)] = v;
  for (const auto b : buttons) s.buttons |= 1u << static_cast<unsigned>(b);
  return s;
}

}  // namespace

class TestGamepadMapping : public QObject {
  Q_OBJECT
 private slots:
  void deadZoneRescales() {
    QCOMPARE(applyDeadZone(0.1, 0.15), 0.0);
    QCOMPARE(applyDeadZone(-0.15, 0.15), 0.0);
    QVERIFY(std::abs(applyDeadZone(0.575, 0.15) - 0.5) < 1e-12);  // halfway past the edge
    QCOMPARE(applyDeadZone(1.0, 0.15), 1.0);
    QCOMPARE(applyDeadZone(-3.0, 0.15), -1.0);  // out of range: clamped
    QCOMPARE(applyDeadZone(std::numeric_limits<double>::quiet_NaN(), 0.15), 0.0);
  }

  void deadManGatesMotion() {
    const GamepadMapping m;
    const auto up = pad({{GamepadAxis::LeftY, -1.0}}, {});
    auto c = mapGamepad(up, m, 0.4, 1.0);
    QVERIFY(c.connected && !c.deadMan);
    QCOMPARE(c.twist.v, 0.0);  // negative control: the stick alone does nothing
    c = mapGamepad(pad({{GamepadAxis::LeftY, -1.0}}, {GamepadButton::LeftShoulder}), m, 0.4, 1.0);
    QVERIFY(c.deadMan);
    QCOMPARE(c.twist.v, 0.2);  // slow scale 0.5 without RB
    c = mapGamepad(pad({{GamepadAxis::LeftY, -1.0}},
                       {GamepadButton::LeftShoulder, GamepadButton::RightShoulder}),
                   m, 0.4, 1.0);
    QCOMPARE(c.twist.v, 0.4);  // full speed with RB
    c = mapGamepad(pad({{GamepadAxis::LeftX, -1.0}}, {GamepadButton::LeftShoulder}), m, 0.4, 1.0);
    QCOMPARE(c.twist.omega, 0.5);  // stick left turns left (+omega)
    QCOMPARE(c.twist.v, 0.0);
    c = mapGamepad(pad({{GamepadAxis::RightX, -1.0}, {GamepadAxis::RightY, -1.0}},
                       {GamepadButton::LeftShoulder}),
                   m, 0.4, 1.0);
    QCOMPARE(c.panRate, m.maxPanRate);
    QCOMPARE(c.tiltRate, m.maxTiltRate);
  }

  void emergencyStopWinsAndDisconnectStops() {
    const GamepadMapping m;
    auto c = mapGamepad(
        pad({{GamepadAxis::LeftY, -1.0}}, {GamepadButton::LeftShoulder, GamepadButton::B}), m, 0.4,
        1.0);
    QVERIFY(c.emergencyStop && !c.deadMan);
    QCOMPARE(c.twist.v, 0.0);
    auto gone = pad({{GamepadAxis::LeftY, -1.0}}, {GamepadButton::LeftShoulder});
    gone.connected = false;
    c = mapGamepad(gone, m, 0.4, 1.0);
    QVERIFY(!c.connected && !c.deadMan);
    QCOMPARE(c.twist.v, 0.0);
  }

  void badMappingNamesTheField() {
    GamepadMapping m;
    QVERIFY(m.validate().empty());
    m.deadZone = 1.0;
    QVERIFY(QString::fromStdString(m.validate()).startsWith("deadZone"));
    m = {};
    m.emergencyStop = m.deadMan;
    QVERIFY(QString::fromStdString(m.validate()).startsWith("deadMan"));
    m = {};
    m.slowScale = 0.0;
    QVERIFY(QString::fromStdString(m.validate()).startsWith("slowScale"));
  }
};

QTEST_GUILESS_MAIN(TestGamepadMapping)
#include "test_gamepad_mapping.moc"
