#include "gui_options.h"

#include <QCommandLineParser>

namespace visnav::app {

std::optional<GuiOptions> parseGuiOptions(const QStringList& arguments, QString& error) {
  QCommandLineParser p;
  p.setApplicationDescription(
      "VisNav operator window: drive the robot, watch its cameras and the 3D scene.\n"
      "The headless jobs (demo, bench) are in visnav-cli.");
  p.addHelpOption();
  p.addVersionOption();
  const QCommandLineOption world("world", "World file to simulate (default: the default world).",
                                 "FILE");
  const QCommandLineOption database("database",
                                    "Operator database (default: "
                                    "$XDG_DATA_HOME/VisNav/visnav/visnav.db).",
                                    "FILE");
  const QCommandLineOption profile("profile",
                                   "Hardware profile naming the plugin of each device "
                                   "(docs/hardware.md; default: the simulator).",
                                   "FILE");
  const QCommandLineOption seed("seed", "Seed of the simulator's noise (default 1).", "N", "1");
  const QCommandLineOption screenshot("screenshot",
                                      "Save a PNG of the window after a few seconds "
                                      "and quit.",
                                      "FILE");
  const QCommandLineOption delay("screenshot-delay", "Seconds before the screenshot (default 6).",
                                 "S", "6");
  const QCommandLineOption servo("servo",
                                 "Show the visual-servoing panel, load this servo scenario "
                                 "(resources/scenarios) and start it; with --screenshot the "
                                 "panel is floated and grabbed alone.",
                                 "FILE");
  const QCommandLineOption viewgraph(
      "viewgraph",
      "Show the global-servoing panel, train this scene's cost model (globe, cylinder, cuboid) "
      "and run global servoing (--viewgraph-strategy); with --screenshot the panel is floated "
      "and grabbed alone, --screenshot-delay seconds after the run ended.",
      "SCENE");
  const QCommandLineOption viewgraphStrategy(
      "viewgraph-strategy", "The --viewgraph run's strategy: orvs (default), fcrvs or dbrvs.",
      "NAME", "orvs");
  const QCommandLineOption missionGoal(
      "mission-goal",
      "Show the mission console and launch a mission to this node of the map shown in the map "
      "dock; with --screenshot the console is floated and grabbed alone.",
      "NODE");
  const QCommandLineOption missionAlign(
      "mission-align",
      "With --mission-goal: after arriving, align the gripper with this product of the map "
      "(mobile manipulation, simulator only).",
      "OBJECT");
  const QCommandLineOption replay(
      "replay",
      "Open this recording in the Replay panel and play it in lock-step (controller B with "
      "--replay-lateral-gain); with --screenshot the panel is floated and grabbed alone.",
      "FOLDER");
  const QCommandLineOption replayGain(
      "replay-lateral-gain",
      "Controller B's first gain in the --replay: k_y (corridor centering) or k1 (docking); "
      "default: recorded.",
      "K");
  const QCommandLineOption connectDialog(
      "connect-dialog",
      "Open the connection dialog at start; with --screenshot it is grabbed alone.");
  const QCommandLineOption record(
      "record", "Start recording the session at once (as File > Record does; Ctrl+R stops).");
  p.addOptions({world, profile, database, seed, screenshot, delay, servo, viewgraph,
                viewgraphStrategy, missionGoal, missionAlign, replay, replayGain, connectDialog,
                record});
  p.process(arguments);  // --help / --version exit here; unknown options print and exit 1

  GuiOptions o;
  o.world = p.value(world);
  o.database = p.value(database);
  o.profile = p.value(profile);
  if (!o.profile.isEmpty() && !o.world.isEmpty()) {
    error =
        QStringLiteral("--world and --profile exclude each other: a profile names its own world");
    return std::nullopt;
  }
  o.screenshot = p.value(screenshot);
  o.servoScenario = p.value(servo);
  o.viewgraphScene = p.value(viewgraph);
  if (!o.viewgraphScene.isEmpty() &&
      !QStringList{"globe", "cylinder", "cuboid"}.contains(o.viewgraphScene)) {
    error = QStringLiteral("--viewgraph wants globe, cylinder or cuboid, not \"%1\"")
                .arg(o.viewgraphScene);
    return std::nullopt;
  }
  o.viewgraphStrategy = p.value(viewgraphStrategy);
  if (!QStringList{"orvs", "fcrvs", "dbrvs"}.contains(o.viewgraphStrategy)) {
    error = QStringLiteral("--viewgraph-strategy wants orvs, fcrvs or dbrvs, not \"%1\"")
                .arg(o.viewgraphStrategy);
    return std::nullopt;
  }
  bool ok = false;
  if (p.isSet(missionGoal)) {
    o.missionGoal = p.value(missionGoal).toLongLong(&ok);
    if (!ok || o.missionGoal <= 0) {
      error = QStringLiteral("--mission-goal wants a node id (> 0), not \"%1\"")
                  .arg(p.value(missionGoal));
      return std::nullopt;
    }
  }
  o.missionAlign = p.value(missionAlign);
  if (!o.missionAlign.isEmpty() && o.missionGoal <= 0) {
    error = QStringLiteral("--mission-align needs --mission-goal");
    return std::nullopt;
  }
  o.replay = p.value(replay);
  o.connectDialog = p.isSet(connectDialog);
  o.record = p.isSet(record);
  if (p.isSet(replayGain)) {
    o.replayLateralGain = p.value(replayGain).toDouble(&ok);
    if (!ok || o.replayLateralGain <= 0) {
      error = QStringLiteral("--replay-lateral-gain wants a gain > 0, not \"%1\"")
                  .arg(p.value(replayGain));
      return std::nullopt;
    }
  }
  o.seed = p.value(seed).toULongLong(&ok);
  if (!ok) {
    error = QStringLiteral("--seed wants a non-negative integer, not \"%1\"").arg(p.value(seed));
    return std::nullopt;
  }
  o.screenshotDelayS = p.value(delay).toDouble(&ok);
  if (!ok || o.screenshotDelayS < 0) {
    error = QStringLiteral("--screenshot-delay wants seconds, not \"%1\"").arg(p.value(delay));
    return std::nullopt;
  }
  if (!p.positionalArguments().isEmpty()) {
    error = QStringLiteral("unexpected argument \"%1\"").arg(p.positionalArguments().first());
    return std::nullopt;
  }
  return o;
}

}  // namespace visnav::app
