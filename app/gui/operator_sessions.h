#pragma once
// The operator window's sessions (issue 9, docs/hardware.md): a simulator or a hardware
// profile's devices, opened (OpenedSession: the engine, not started, and what the window needs)
// and then running (the engine behind its bridge and the window on it). File > Connect to
// hardware… shows the connection dialog; a profile that opens replaces the running session once
// the dialog has closed: the old window, renderer and engine (every actuator at zero) go first.
// A profile that cannot be opened leaves the running session as it was, the reason in the dialog.

#include <QObject>
#include <QString>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "about_dialog.h"
#include "visnav/hardware/hardware_profile.h"

class QSettings;

namespace visnav {
namespace engine {
class Engine;
}
namespace app {
class PerceptionControl;
}
namespace teach {
class TeachSession;
}
namespace sim {
class RenderBackend;
}
namespace recording {
class RecordingSwitch;
}
namespace store {
class Database;
}
namespace ui {
class EngineBridge;
class MainWindow;
}  // namespace ui
}  // namespace visnav

namespace visnav::app {

/// A session opened and not yet shown.
struct OpenedSession {
  OpenedSession();
  OpenedSession(OpenedSession&&) noexcept;
  OpenedSession& operator=(OpenedSession&&) noexcept;
  ~OpenedSession();

  std::unique_ptr<engine::Engine> engine;
  std::shared_ptr<PerceptionControl> perception;
  std::shared_ptr<teach::TeachSession> teach;
  std::shared_ptr<sim::RenderBackend> renderer;
  std::shared_ptr<recording::RecordingSwitch> recordSwitch;
  ui::SessionInfo info;
};

/// The simulator on `world`, on the wall clock (the operator drives); teach mode writes `db`.
OpenedSession openSimulator(const std::filesystem::path& world, std::uint64_t seed,
                            const std::filesystem::path& db);
/// Real (or mixed) hardware: the devices the profile names, on the wall clock. Throws naming
/// `origin` (the profile's file) and the device that failed.
OpenedSession openProfile(hardware::HardwareProfile profile, const std::string& origin,
                          const std::filesystem::path& db);

struct OperatorSessionsOptions {
  std::vector<std::filesystem::path> profileFolders;  ///< listed in the connection dialog
  std::filesystem::path saveFolder;                   ///< where its "Save as" writes
  std::vector<std::string> plugins;                   ///< installed plugins' names
  std::filesystem::path recordingsFolder;             ///< Record (Ctrl+R) writes sub-folders here
};

class OperatorSessions {
 public:
  OperatorSessions(QSettings& settings, store::Database& database, OperatorSessionsOptions options);
  ~OperatorSessions();
  OperatorSessions(const OperatorSessions&) = delete;
  OperatorSessions& operator=(const OperatorSessions&) = delete;

  /// Shows `opened` in a new window and starts its engine; the running session goes first.
  void start(OpenedSession opened);
  /// The connection dialog (modal); a profile it connects replaces the session afterwards.
  void openDialog();
  /// The dialog's connector: opens the profile's devices, kept until the dialog has closed;
  /// returns an empty string, or what went wrong (the running session is untouched).
  QString connect(const hardware::HardwareProfile& profile, const QString& origin);

  ui::MainWindow* window() const;
  ui::EngineBridge* bridge() const;
  int sessionsStarted() const { return started_; }

 private:
  struct Running;
  void switchToPending();

  QSettings& settings_;
  store::Database& database_;
  OperatorSessionsOptions options_;
  std::unique_ptr<Running> running_;
  std::optional<OpenedSession> pending_;
  int started_ = 0;
  QObject context_;  ///< the deferred switch's receiver: it dies with this object
};

}  // namespace visnav::app
