#pragma once
// Command line of the visnav GUI.

#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>

namespace visnav::app {

struct GuiOptions {
  QString world;     ///< empty = the default world
  QString profile;   ///< hardware profile (docs/hardware.md); empty = the simulator
  QString database;  ///< empty = store::defaultDatabasePath()
  std::uint64_t seed = 1;
  QString screenshot;  ///< grab the window into this PNG and quit
  double screenshotDelayS = 6.0;
  QString servoScenario;         ///< open the servo panel on this scenario and start it
  std::int64_t missionGoal = 0;  ///< > 0: launch a mission to this node at start
  QString missionAlign;          ///< with missionGoal: align the gripper with it after arriving
  QString replay;                ///< open this recording in the Replay panel and play it
  double replayLateralGain = 0;  ///< > 0: controller B's k_y in that replay
  bool connectDialog = false;    ///< open File > Connect to hardware… at start
  bool record = false;           ///< start recording at start (as Record does)
  /// Open the global-servoing panel, train this scene and run global servoing.
  QString viewgraphScene;
  QString viewgraphStrategy = QStringLiteral("orvs");  ///< the strategy of that run
};

/// Parses QCoreApplication's arguments; prints help/version and exits for --help/--version.
/// Returns nullopt with `error` set for bad input.
std::optional<GuiOptions> parseGuiOptions(const QStringList& arguments, QString& error);

}  // namespace visnav::app
