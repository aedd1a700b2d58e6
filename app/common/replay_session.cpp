#include "replay_session.h"

namespace visnav::app {

using namespace std::chrono_literals;

void ReplaySession::stop() {
  if (clock) clock->close();
  if (engine) engine->stop();
}

ReplaySession openReplaySession(const ReplaySessionOptions& options) {
  ReplaySession s;
  s.recording = recording::Recording::open(options.folder);
  const auto& rec = *s.recording;
  s.start = rec.start();
  if (options.seek && !rec.odometry().empty()) {
    // Seek by time: the newest recorded cycle at or before it (binary search on the index).
    const auto i = recording::sampleAt(rec.odometry(), *options.seek);
    s.start = rec.odometry()[i.value_or(0)].t;
  } else if (options.seek) {
    s.start = std::max(rec.start(), *options.seek);
  }
  s.provider = std::make_shared<recording::ReplayProvider>(s.recording);
  s.clock = std::make_shared<recording::ReplayClock>(
      options.speed ? recording::ReplayClock::Mode::Paced : recording::ReplayClock::Mode::LockStep,
      s.start, options.speed.value_or(1.0));
  // Paused at once, before the engine is built: a paced clock runs from its construction, and
  // the set-up below took longer than a cycle on a loaded machine (the replay panel's seek).
  if (options.paused) s.clock->pause();
  auto config = options.engine;
  if (config.period == 0ns) config.period = rec.manifest().period;
  if (config.period <= 0ns) config.period = 33'333'333ns;
  // Run exactly the recorded cycles: the last one precedes the final zero command at end().
  if (!config.stopAfter) config.stopAfter = rec.end() + 1ms - 1ns;
  config.realtimePriority = false;
  auto devices = engine::DeviceSet::fromProvider(s.provider);
  auto perception = perceptionConfigFor(devices);
  perception.motionPeriod = options.perceptionPeriod;
  perception.featurePeriod = options.featurePeriod;
  s.engine = std::make_unique<engine::Engine>(config, s.clock, std::move(devices));
  s.perception = std::make_shared<PerceptionControl>(options.perception);
  addPerceptionTasks(*s.engine, perception, s.perception);
  return s;
}

}  // namespace visnav::app
