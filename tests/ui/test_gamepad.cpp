// Gamepad teleoperation end to end on an SDL virtual game controller (no hardware): GamepadInput
// sees it plugged in, GamepadTeleop drives the engine's base only while the dead-man (LB) is
// held, stops at once on release, latches the e-stop on B, does not restart after a resume while
// LB is still held, and stops the robot when the pad is unplugged mid-drive.

#include <SDL2/SDL.h>

#include <QSignalSpy>
#include <QtTest>
#include <mutex>

#include "engine_bridge.h"
#include "gamepad_input.h"
#include "gamepad_teleop.h"

using namespace visnav;
using hardware::GamepadButton;

namespace {

class LastTwistBase final : public hardware::MobileBase {
 public:
  std::string name() const override { return "base"; }
  void setTwist(const geometry::Twist2D& cmd, hardware::Time) override {
    std::lock_guard lock(mutex_);
    last_ = cmd;
  }
  hardware::Odometry readOdometry(hardware::Time t) override { return {t, {}, {}, false}; }
  hardware::BaseLimits limits() const override { return {}; }
  geometry::Twist2D last() {
    std::lock_guard lock(mutex_);
    return last_;
  }

 private:
  std::mutex mutex_;
  geometry::Twist2D last_;
};

}  // namespace

class TestGamepad : public QObject {
  Q_OBJECT
  std::shared_ptr<LastTwistBase> base_ = std::make_shared<LastTwistBase>();
  std::unique_ptr<ui::EngineBridge> bridge_;
  std::unique_ptr<ui::GamepadInput> input_;
  std::unique_ptr<ui::GamepadTeleop> teleop_;
  int device_ = -1;
  SDL_Joystick* joystick_ = nullptr;

  void set(GamepadButton b, bool down) {
    SDL_JoystickSetVirtualButton(joystick_, static_cast<int>(b), down ? 1 : 0);
  }
  void stick(hardware::GamepadAxis a, double value) {
    SDL_JoystickSetVirtualAxis(joystick_, static_cast<int>(a), static_cast<Sint16>(value * 32767));
  }
  void attach() {
    SDL_VirtualJoystickDesc d;
    SDL_zero(d);
    d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    d.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
    d.naxes = SDL_CONTROLLER_AXIS_MAX;
    d.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
    d.name = "Virtual test pad";
    device_ = SDL_JoystickAttachVirtualEx(&d);
    QVERIFY2(device_ >= 0, SDL_GetError());
    joystick_ = SDL_JoystickOpen(device_);
    QVERIFY(joystick_);
  }

 private slots:
  void initTestCase() {
    engine::DeviceSet d;
    d.base = base_;
    engine::EngineConfig cfg;
    cfg.realtimePriority = false;
    bridge_ = std::make_unique<ui::EngineBridge>(
        std::make_unique<engine::Engine>(cfg, std::make_shared<hardware::WallClock>(), d));
    input_ = std::make_unique<ui::GamepadInput>();  // initialises SDL's game-controller part
    QVERIFY2(input_->available(), qPrintable(input_->error()));
    teleop_ = std::make_unique<ui::GamepadTeleop>(*bridge_);
    teleop_->setLimits({0.4, 1.0});
    connect(input_.get(), &ui::GamepadInput::stateChanged, teleop_.get(),
            &ui::GamepadTeleop::apply);
    connect(bridge_.get(), &ui::EngineBridge::heldInputDropped, teleop_.get(),
            &ui::GamepadTeleop::dropHeld);
    bridge_->start();
  }

  void cleanupTestCase() {
    if (joystick_) SDL_JoystickClose(joystick_);
    teleop_.reset();
    input_.reset();
    bridge_.reset();
  }

  void hotPlugAndDeadMan() {
    QSignalSpy plugged(input_.get(), &ui::GamepadInput::connectionChanged);
    attach();
    QTRY_VERIFY_WITH_TIMEOUT(input_->state().connected, 2000);
    QCOMPARE(plugged.count(), 1);
    QCOMPARE(plugged.at(0).at(0).toString(), QString("Virtual test pad"));

    stick(hardware::GamepadAxis::LeftY, -1.0);  // full forward, no dead-man
    QTest::qWait(300);
    QCOMPARE(base_->last().v, 0.0);  // negative control: the stick alone does not drive
    set(GamepadButton::LeftShoulder, true);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(base_->last().v - 0.2) < 1e-9, 1000);  // slow: 0.5 x 0.4
    set(GamepadButton::RightShoulder, true);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(base_->last().v - 0.4) < 1e-9, 1000);
    QElapsedTimer t;
    t.start();
    set(GamepadButton::LeftShoulder, false);
    QTRY_COMPARE_WITH_TIMEOUT(base_->last().v, 0.0, 1000);
    QVERIFY2(t.elapsed() < 200, qPrintable(QString::number(t.elapsed())));  // not the dead-man
  }

  void estopLatchesAndHeldPadDoesNotRestart() {
    set(GamepadButton::LeftShoulder, true);
    QTRY_VERIFY_WITH_TIMEOUT(base_->last().v > 0.1, 1000);
    set(GamepadButton::B, true);
    QTRY_VERIFY_WITH_TIMEOUT(bridge_->snapshot()->emergencyStop, 1000);
    QCOMPARE(base_->last().v, 0.0);
    set(GamepadButton::B, false);
    bridge_->resume();
    QTRY_VERIFY_WITH_TIMEOUT(!bridge_->snapshot()->emergencyStop, 1000);
    QTest::qWait(400);
    QCOMPARE(base_->last().v, 0.0);  // LB still held since the stop: no restart
    set(GamepadButton::LeftShoulder, false);
    QTest::qWait(100);
    set(GamepadButton::LeftShoulder, true);  // fresh input drives again
    QTRY_VERIFY_WITH_TIMEOUT(base_->last().v > 0.1, 1000);
  }

  void unplugMidDriveStops() {
    QVERIFY(base_->last().v > 0.1);
    QSignalSpy plugged(input_.get(), &ui::GamepadInput::connectionChanged);
    SDL_JoystickClose(joystick_);
    joystick_ = nullptr;
    QVERIFY(SDL_JoystickDetachVirtual(device_) == 0);
    QTRY_COMPARE_WITH_TIMEOUT(base_->last().v, 0.0, 1000);
    QTRY_COMPARE_WITH_TIMEOUT(plugged.count(), 1, 1000);
    QVERIFY(plugged.at(0).at(0).toString().isEmpty());
    QVERIFY(!input_->state().connected);
  }
};

QTEST_MAIN(TestGamepad)
#include "test_gamepad.moc"
