#pragma once
// Missions in a long-running session (the GUI): engine tasks must be registered before the
// engine starts, but the map to run missions on is chosen later. MissionHost is that one task
// ("mission", 100 ms): it holds the installed mission setup (LocalizationTask on the map's
// places at 200 ms, a BehaviourTask, the MissionTask) and runs it each call; install() swaps
// in a new setup from any thread.
//
//   auto host = std::make_shared<MissionHost>(engine);
//   MissionHost::addTask(host, engine);                  // before engine.start()
//   host->install(missionSetupFor(dbPath, mapId, {}));    // any thread, later
//   host->mission()->launch({goal});

#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>

#include "mission_task.h"
#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/mission/registry_behaviour_factory.h"
#include "visnav/navigation/localizer.h"
#include "visnav/navigation/place.h"

namespace visnav::app {

struct MissionSetup {
  store::MapGraph map;
  /// The map's places for localization; empty = no LocalizationTask (a test publishes its own
  /// "localization" product).
  std::vector<navigation::Place> places;
  std::shared_ptr<mission::EdgeBehaviourFactory> factory;
  /// The omni camera: localization then measures the heading at a recognised node, which
  /// orients the mission's course frame at the start (omni_heading.h). Nullopt: the host's.
  std::optional<geometry::ParabolicOmniModel> omni;
  std::filesystem::path database;  ///< runs are stored here; empty = not stored
  mission::MissionSettings settings;
};

/// The setup for map `mapId` of `database`: its graph and places, a RegistryBehaviourFactory with
/// what `registration` adds (nothing = the behaviours this build lacks make every edge fail
/// with their names), runs stored in the same database. StoreError / NavigationError.
MissionSetup missionSetupFor(
    const std::filesystem::path& database, std::int64_t mapId,
    const std::function<void(mission::RegistryBehaviourFactory&)>& registration);

/// Localization for a mission on `map`: measures the heading at a recognised node when `omni`
/// is known (LocalizerSettings::omni).
navigation::Localizer missionLocalizer(const store::MapGraph& map,
                                       std::vector<navigation::Place> places,
                                       std::optional<geometry::ParabolicOmniModel> omni);

/// Where a long-running session gets the behaviour registration for a map (the GUI:
/// missionBehaviours on its world, mission_behaviours.h).
using RegistrationSource = std::function<std::function<void(mission::RegistryBehaviourFactory&)>(
    const std::filesystem::path& database, std::int64_t mapId)>;

class MissionHost {
 public:
  explicit MissionHost(engine::Engine& engine) : engine_(engine) {}
  static void addTask(const std::shared_ptr<MissionHost>& host, engine::Engine& engine);

  /// Set before the first install (any thread). Empty = no behaviours (every edge fails).
  void setRegistrationSource(RegistrationSource source);
  /// The omni camera of the session, for setups that do not name one (any thread).
  void setOmniCamera(std::optional<geometry::ParabolicOmniModel> omni);
  /// The registration for a map from the source (empty without one). Throws what it throws.
  std::function<void(mission::RegistryBehaviourFactory&)> registrationFor(
      const std::filesystem::path& database, std::int64_t mapId) const;

  /// Any thread. A running mission of the previous setup is aborted first (its run is stored
  /// as aborted at the next step). Throws what the recorder's database open throws.
  void install(MissionSetup setup);
  /// The installed mission task (null before install); commands go here.
  std::shared_ptr<MissionTask> mission() const;

  void operator()(const engine::CycleContext& c);

 private:
  struct Installed {
    std::shared_ptr<LocalizationTask> localization;
    std::shared_ptr<BehaviourTask> behaviour;
    std::shared_ptr<MissionTask> mission;
    double lastLocalization = -1e9;
  };
  engine::Engine& engine_;
  mutable std::mutex mutex_;
  RegistrationSource source_;
  std::optional<geometry::ParabolicOmniModel> omni_;
  std::shared_ptr<Installed> installed_, retiring_;
};

}  // namespace visnav::app
