#include "servo_session.h"

#include <QMetaObject>
#include <QThread>

#include "servo_worker.h"

namespace visnav::ui {

ServoWorker::ServoWorker(RendererFactory factory, std::filesystem::path textureDir,
                         std::shared_ptr<std::atomic<bool>> stopRequested)
    : loop_(std::move(factory), std::move(textureDir)), stopRequested_(std::move(stopRequested)) {
  timer_.setParent(this);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (stopRequested_->load()) return stop();
    stepOnce();
  });
}

void ServoWorker::start(bool paced) {
  if (!loaded_) return emit failed(tr("Load a scenario first."));
  if (loop_.finished()) {  // a new run from where the camera is: fresh plots
    loop_.restart();
    publishSetup();
  }
  stopRequested_->store(false);
  timer_.setInterval(paced ? int(loop_.scenario().episode.dt * 1000.0) : 0);
  timer_.start();
  emit runningChanged(true);
}

void ServoWorker::stop() {
  const bool wasRunning = timer_.isActive();
  timer_.stop();
  if (wasRunning) emit runningChanged(false);
}

void ServoWorker::stepOnce() {
  if (!loaded_) return emit failed(tr("Load a scenario first."));
  try {
    if (loop_.finished()) {
      stop();
      return;
    }
    auto u = std::make_shared<ServoUpdate>();
    u->frame = loop_.step();
    u->summary = loop_.summary();
    emit updated(u);
    if (u->summary.finished) stop();
  } catch (const std::exception& e) {
    stop();
    emit failed(QString::fromUtf8(e.what()));
  }
}

void ServoWorker::publishSetup() {
  auto s = std::make_shared<ServoSetup>();
  s->source = loop_.source();
  s->renderNote = loop_.renderNote();
  s->controllerName = loop_.controllerName();
  s->errorNames = loop_.errorNames();
  s->reference = loop_.reference();
  s->scenario = loop_.scenario();
  emit setupChanged(s);
}

void ServoWorker::publishPreview() {
  auto u = std::make_shared<ServoUpdate>();
  u->frame = loop_.preview();
  u->summary = loop_.summary();
  emit updated(u);
}

ServoSession::ServoSession(RendererFactory factory, std::filesystem::path textureDir,
                           QObject* parent)
    : QObject(parent), stopRequested_(std::make_shared<std::atomic<bool>>(false)) {
  qRegisterMetaType<ServoSetupPtr>();
  qRegisterMetaType<ServoUpdatePtr>();
  qRegisterMetaType<ReferenceCapturePtr>();
  thread_ = new QThread(this);
  thread_->setObjectName("servo");
  worker_ = new ServoWorker(std::move(factory), std::move(textureDir), stopRequested_);
  worker_->moveToThread(thread_);
  connect(thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &ServoWorker::setupChanged, this, &ServoSession::setupChanged);
  connect(worker_, &ServoWorker::updated, this, &ServoSession::updated);
  connect(worker_, &ServoWorker::captured, this, &ServoSession::captured);
  connect(worker_, &ServoWorker::failed, this, &ServoSession::failed);
  connect(worker_, &ServoWorker::runningChanged, this, [this](bool r) {
    running_ = r;
    emit runningChanged(r);
  });
  thread_->start();
}

ServoSession::~ServoSession() {
  stopRequested_->store(true);
  thread_->quit();
  thread_->wait();
}

void ServoSession::post(std::function<void(ServoWorker&)> f) {
  QMetaObject::invokeMethod(
      worker_,
      [w = worker_, f = std::move(f)] {
        try {
          f(*w);
        } catch (const std::exception& e) {
          w->stop();
          emit w->failed(QString::fromUtf8(e.what()));
        }
      },
      Qt::QueuedConnection);
}

void ServoSession::load(const bench::ServoScenario& scenario) {
  stopRequested_->store(true);
  post([scenario](ServoWorker& w) {
    w.stop();
    w.loop().load(scenario);
    w.setLoaded();
    w.publishSetup();
    w.publishPreview();
  });
}

void ServoSession::configure(const bench::ServoScenario& fields) {
  post([fields](ServoWorker& w) {
    if (!w.loaded()) return;
    w.stop();
    w.loop().configure(fields);
    w.publishSetup();
  });
}

void ServoSession::start(bool paced) {
  stopRequested_->store(false);
  post([paced](ServoWorker& w) { w.start(paced); });
}

void ServoSession::stop() {
  stopRequested_->store(true);  // honoured by the next tick even before this reaches the worker
  post([](ServoWorker& w) { w.stop(); });
}

void ServoSession::step() {
  post([](ServoWorker& w) {
    w.stop();
    w.stepOnce();
  });
}

void ServoSession::restart() {
  post([](ServoWorker& w) {
    w.stop();
    w.loop().restart();
    w.publishSetup();
  });
}

void ServoSession::jog(const Eigen::Vector3d& translation, const Eigen::Vector3d& rotation) {
  post([translation, rotation](ServoWorker& w) {
    if (!w.loaded()) return;
    w.stop();
    w.loop().jog(translation, rotation);
    w.publishPreview();
  });
}

void ServoSession::moveToDisplacedStart() {
  post([](ServoWorker& w) {
    if (!w.loaded()) return;
    w.stop();
    w.loop().moveToDisplacedStart();
    w.publishSetup();
    w.publishPreview();
  });
}

void ServoSession::capture(double spacingDeg, int auxiliaryViews) {
  post([spacingDeg, auxiliaryViews](ServoWorker& w) {
    if (!w.loaded()) return emit w.failed(tr("Load a scenario first."));
    w.stop();
    auto c =
        std::make_shared<ReferenceCapture>(w.loop().captureReference(spacingDeg, auxiliaryViews));
    emit w.captured(c);
  });
}

void ServoSession::setReference(const ReferenceCapturePtr& views) {
  post([views](ServoWorker& w) {
    if (!w.loaded()) return;
    w.stop();
    w.loop().setReference(*views);
    w.publishSetup();
    w.publishPreview();
  });
}

}  // namespace visnav::ui
