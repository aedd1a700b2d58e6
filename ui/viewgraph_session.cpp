#include "viewgraph_session.h"

#include <QMetaObject>
#include <QThread>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace visnav::ui {

namespace {

/// Thrown by the training's progress callback when Stop was pressed.
struct Stopped : std::runtime_error {
  Stopped() : std::runtime_error("stopped") {}
};

constexpr auto kUpdatePeriod = std::chrono::milliseconds(33);
constexpr auto kPacedIteration = std::chrono::milliseconds(40);

}  // namespace

ViewGraphSession::ViewGraphSession(QObject* parent)
    : QObject(parent), stop_(std::make_shared<std::atomic<bool>>(false)) {
  qRegisterMetaType<ViewGraphScenePtr>();
  qRegisterMetaType<ViewGraphModelPtr>();
  qRegisterMetaType<GlobalServoUpdatePtr>();
  thread_ = new QThread(this);
  thread_->setObjectName("viewgraph");
  context_ = new QObject;
  context_->moveToThread(thread_);
  connect(thread_, &QThread::finished, context_, &QObject::deleteLater);
  // emitted on the worker, delivered here on the UI thread
  connect(this, &ViewGraphSession::workerIdle, this, [this] {
    if (--pending_ == 0) emit busyChanged(false);
  });
  thread_->start(QThread::LowPriority);
}

ViewGraphSession::~ViewGraphSession() {
  stop_->store(true);
  thread_->quit();
  thread_->wait();
}

void ViewGraphSession::post(std::function<void()> job) {
  if (pending_++ == 0) emit busyChanged(true);
  QMetaObject::invokeMethod(
      context_,
      [this, job = std::move(job)] {
        try {
          job();
        } catch (const Stopped&) {
          emit failed(tr("Stopped."));
        } catch (const std::exception& e) {
          emit failed(QString::fromUtf8(e.what()));
        }
        emit workerIdle();
      },
      Qt::QueuedConnection);
}

void ViewGraphSession::loadScene(const QString& name) {
  stop_->store(false);
  post([this, name = name.toStdString()] {
    model_.reset();
    scene_ = std::make_shared<const bench::ViewGraphScenario>(bench::scenarioByName(name));
    emit sceneReady(scene_);
  });
}

void ViewGraphSession::train(int runs) {
  stop_->store(false);
  post([this, runs] {
    if (!scene_) throw std::runtime_error("no scene loaded");
    auto m = std::make_shared<ViewGraphModel>();
    m->scenario = scene_;
    bench::CostModelTrainingOptions o;
    o.runs.runs = runs;
    o.progress = [this](int done, int total) {
      if (stop_->load()) throw Stopped();
      emit trainingProgress(done, total);
    };
    m->training = bench::trainCostModel(*scene_, o);
    if (stop_->load()) throw Stopped();
    emit trainingProgress(runs, runs);
    m->graph = bench::viewGraph(*scene_, m->training.withCriteria);
    m->plan = viewgraph::planToGoal(m->graph, scene_->goal);
    model_ = m;
    emit trained(model_);
  });
}

void ViewGraphSession::run(viewgraph::SwitchStrategy strategy, bool paced) {
  stop_->store(false);
  post([this, strategy, paced] {
    if (!model_) throw std::runtime_error("train the cost model first");
    runEpisode(*model_, strategy, paced);
  });
}

void ViewGraphSession::stop() {
  stop_->store(true);
}

void ViewGraphSession::runEpisode(const ViewGraphModel& m, viewgraph::SwitchStrategy strategy,
                                  bool paced) {
  using Clock = std::chrono::steady_clock;
  auto pendingUpdate = std::make_shared<GlobalServoUpdate>();
  pendingUpdate->strategy = strategy;
  auto lastEmit = Clock::now() - kUpdatePeriod;
  auto nextSlot = Clock::now();
  bool hadReference = false;
  int switches = 0;
  bench::GlobalServoSettings s;
  s.switching.strategy = strategy;
  s.observer = [&](const bench::GlobalServoStep& step) {
    GlobalServoSample sample{step.iteration, step.reference, false, step.pose};
    if (step.switched) {
      sample.switched = hadReference;
      switches += hadReference ? 1 : 0;
      hadReference = true;
    }
    auto& u = *pendingUpdate;
    u.samples.push_back(sample);
    u.iteration = step.iteration;
    u.reference = step.reference;
    u.switches = switches;
    if (step.lastEvaluation) {
      u.candidates = step.lastEvaluation->candidates;
      u.evaluationCycle = step.lastEvaluation->cycle;
    }
    if (Clock::now() - lastEmit >= kUpdatePeriod) {
      lastEmit = Clock::now();
      auto next = std::make_shared<GlobalServoUpdate>(u);
      next->samples.clear();
      emit updated(std::move(pendingUpdate));
      pendingUpdate = std::move(next);
    }
    if (paced) {
      nextSlot += kPacedIteration;
      while (Clock::now() < nextSlot && !stop_->load())
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return !stop_->load();
  };
  const auto result =
      bench::runGlobalServo(*m.scenario, m.graph, m.plan, m.training.withCriteria, s);
  pendingUpdate->finished = true;
  pendingUpdate->result = result;
  emit updated(std::move(pendingUpdate));
}

}  // namespace visnav::ui
