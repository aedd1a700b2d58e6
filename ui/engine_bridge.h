#pragma once
// The one object of the UI that touches the engine (docs/architecture.md, "Threads"). Commands
// go in through Engine::post / Engine::emergencyStop; telemetry comes out as the engine's
// latest immutable snapshot, taken on a timer at display rate (~30 Hz); snapshots published
// in between are dropped. The engine runs in its own thread on the wall clock and never waits
// for the UI.
//
// Held teleop input (keys, joystick, pan-tilt) is resent every 50 ms because the engine's
// dead-man lapses a command 250 ms after the last one. Releasing sends zero once and stops
// resending; if the UI thread freezes, resending stops and the robot stops by itself.

#include <QObject>
#include <QTimer>
#include <array>
#include <memory>
#include <optional>

#include "telemetry_ptr.h"
#include "visnav/engine/engine.h"
#include "visnav/teach/teach_session.h"

namespace visnav::app {
class PerceptionControl;
class MissionHost;
}  // namespace visnav::app

namespace visnav::ui {

/// Who holds a base twist. While several are held: joystick, then gamepad, then keys.
enum class TwistSource { Keyboard = 0, Joystick = 1, Gamepad = 2 };
/// Who holds pan-tilt rates. While several are held: keys, then gamepad, then the sliders.
enum class PanTiltSource { Slider = 0, Keyboard = 1, Gamepad = 2 };

struct PanTiltRatesHeld {
  double pan = 0.0, tilt = 0.0;  ///< rad/s
};

class EngineBridge : public QObject {
  Q_OBJECT
 public:
  static constexpr int kTelemetryPeriodMs = 33;
  static constexpr int kResendPeriodMs = 50;

  explicit EngineBridge(std::unique_ptr<engine::Engine> engine, QObject* parent = nullptr);
  /// Stops the engine (its loop commands zero to every actuator first).
  ~EngineBridge() override;

  /// Start the engine thread and the telemetry timer.
  void start();
  /// The switch and settings of the engine's perception tasks (null when the session has none).
  void setPerception(std::shared_ptr<app::PerceptionControl> control) {
    perception_ = std::move(control);
  }
  const std::shared_ptr<app::PerceptionControl>& perception() const { return perception_; }
  /// Missions: the engine's MissionHost task (null when the session runs no missions).
  void setMissionHost(std::shared_ptr<app::MissionHost> host) { missionHost_ = std::move(host); }
  const std::shared_ptr<app::MissionHost>& missionHost() const { return missionHost_; }
  /// The last snapshot emitted by telemetryUpdated (never null).
  TelemetryPtr latest() const { return latest_; }
  /// The engine's newest snapshot right now, without emitting anything.
  TelemetryPtr snapshot() const { return engine_->telemetry(); }
  /// The engine's nominal cycle rate (1 / EngineConfig::period).
  double nominalRateHz() const { return 1.0 / hardware::toSeconds(engine_->config().period); }
  /// The engine clock's time now (thread-safe; for latency readouts).
  hardware::Time engineTime() const { return engine_->clock().now(); }
  /// The twist sent with every resend (zero when nothing is held).
  geometry::Twist2D heldTwist() const;
  bool isSendingTeleop() const { return resend_.isActive(); }
  /// An emergency or safe stop is latched (or an e-stop was just requested): held input is
  /// dropped and new input ignored until the engine reports the stop cleared.
  bool stopped() const { return stopped_; }

  // Teach mode: the session's TeachSession (its task runs in the engine). Its status arrives
  // with telemetry (products "teach"); these forward the operator's requests to it.
  void setTeachSession(std::shared_ptr<teach::TeachSession> teach) { teach_ = std::move(teach); }
  bool canTeach() const { return teach_ != nullptr; }
  /// The database teach mode writes (empty without teach mode).
  std::filesystem::path teachDatabasePath() const;
  void startTeaching(teach::TeachStart start);
  void stopTeaching();
  /// 0 without teach mode; else the request id TeachStatus::lastCapture will carry.
  std::uint64_t captureWaypoint(teach::CaptureRequest request);
  void setTeachThresholds(const teach::QualityThresholds& thresholds);

 public slots:
  void holdTwist(visnav::ui::TwistSource source, visnav::geometry::Twist2D twist);
  void releaseTwist(visnav::ui::TwistSource source);
  void holdPanTiltRates(visnav::ui::PanTiltSource source, double panRate, double tiltRate);
  void releasePanTilt(visnav::ui::PanTiltSource source);
  /// Latch the emergency stop (honoured within the current engine cycle) and drop every held
  /// input, so nothing moves after a resume until the operator gives fresh input.
  void emergencyStop();
  /// The explicit operator action that clears a latched emergency or safe stop.
  void resume();

 signals:
  void telemetryUpdated(visnav::ui::TelemetryPtr telemetry);
  /// On an emergency or safe stop: input widgets forget what they held, so nothing moves after
  /// a resume until the operator gives fresh input.
  void heldInputDropped();

 private:
  void pollTelemetry();
  void sendHeld();
  void updateResendTimer(bool sendZeroWhenIdle);
  void dropHeldInput();

  std::unique_ptr<engine::Engine> engine_;
  std::shared_ptr<app::PerceptionControl> perception_;
  std::shared_ptr<app::MissionHost> missionHost_;
  std::shared_ptr<teach::TeachSession> teach_;
  QTimer poll_, resend_;
  TelemetryPtr latest_;
  std::array<std::optional<geometry::Twist2D>, 3> twists_;
  std::array<std::optional<PanTiltRatesHeld>, 3> rates_;
  bool anyTwist() const;
  bool anyRates() const;
  bool twistWasSent_ = false, ratesWereSent_ = false;
  bool stopped_ = false, awaitingStop_ = false;
};

}  // namespace visnav::ui
