#include "mission_host.h"

#include "visnav/navigation/place_loader.h"
#include "visnav/store/map_repository.h"

namespace visnav::app {

MissionSetup missionSetupFor(
    const std::filesystem::path& database, std::int64_t mapId,
    const std::function<void(mission::RegistryBehaviourFactory&)>& registration) {
  auto db = store::Database::open(database, store::OpenMode::MustExist);
  MissionSetup s;
  s.map = store::MapRepository(db).graph(mapId);
  s.places = navigation::loadPlaces(db, mapId).places;
  auto factory =
      std::make_shared<mission::RegistryBehaviourFactory>(navigation::TopologicalGraph(s.map));
  if (registration) registration(*factory);
  s.factory = std::move(factory);
  s.database = database;
  return s;
}

void MissionHost::addTask(const std::shared_ptr<MissionHost>& host, engine::Engine& engine) {
  engine.addTask("mission", std::chrono::milliseconds(100),
                 [host](const engine::CycleContext& c) { (*host)(c); });
}

void MissionHost::setRegistrationSource(RegistrationSource source) {
  std::lock_guard lock(mutex_);
  source_ = std::move(source);
}

void MissionHost::setOmniCamera(std::optional<geometry::ParabolicOmniModel> omni) {
  std::lock_guard lock(mutex_);
  omni_ = omni;
}

navigation::Localizer missionLocalizer(const store::MapGraph& map,
                                       std::vector<navigation::Place> places,
                                       std::optional<geometry::ParabolicOmniModel> omni) {
  navigation::LocalizerSettings s;
  s.omni = omni;
  return navigation::Localizer(navigation::TopologicalGraph(map), std::move(places), s);
}

std::function<void(mission::RegistryBehaviourFactory&)> MissionHost::registrationFor(
    const std::filesystem::path& database, std::int64_t mapId) const {
  RegistrationSource source;
  {
    std::lock_guard lock(mutex_);
    source = source_;
  }
  return source ? source(database, mapId) : nullptr;
}

void MissionHost::install(MissionSetup setup) {
  auto in = std::make_shared<Installed>();
  const auto mapId = setup.map.map.id;
  if (!setup.places.empty()) {
    std::optional<geometry::ParabolicOmniModel> omni = setup.omni;
    if (!omni) {
      std::lock_guard lock(mutex_);
      omni = omni_;
    }
    in->localization = std::make_shared<LocalizationTask>(
        missionLocalizer(setup.map, std::move(setup.places), omni));
    in->localization->setLockStep(engine_.clock().isSimulated());
  }
  in->behaviour = std::make_shared<BehaviourTask>(
      engine_, std::make_shared<navigation::SubsumptionArbiter>(), "mission");
  std::unique_ptr<mission::MissionRunRecorder> recorder;
  if (!setup.database.empty())
    recorder = std::make_unique<mission::MissionRunRecorder>(
        store::Database::open(setup.database, store::OpenMode::MustExist), mapId);
  in->mission = std::make_shared<MissionTask>(
      engine_, in->behaviour, in->localization,
      std::make_unique<mission::MissionExecutor>(navigation::TopologicalGraph(std::move(setup.map)),
                                                 setup.factory, setup.settings),
      std::move(recorder));
  std::lock_guard lock(mutex_);
  if (installed_) {
    installed_->mission->abort("another map was opened for missions");
    retiring_ = installed_;
  }
  installed_ = std::move(in);
}

std::shared_ptr<MissionTask> MissionHost::mission() const {
  std::lock_guard lock(mutex_);
  return installed_ ? installed_->mission : nullptr;
}

void MissionHost::operator()(const engine::CycleContext& c) {
  std::shared_ptr<Installed> in, old;
  {
    std::lock_guard lock(mutex_);
    in = installed_;
    old = std::move(retiring_);
    retiring_.reset();
  }
  if (old) (*old->mission)(c);  // one last step: ends (and stores) its run as aborted
  if (!in) return;
  const double t = hardware::toSeconds(c.now);
  if (in->localization) {
    if (t - in->lastLocalization >= 0.2 - 1e-9) {
      in->lastLocalization = t;
      (*in->localization)(c);
    }
    in->localization->collect(c);  // lock-step: this cycle's status; wall clock: once done
  }
  (*in->behaviour)(c);
  (*in->mission)(c);
}

}  // namespace visnav::app
