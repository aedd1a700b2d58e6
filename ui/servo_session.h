#pragma once
// Runs a ServoLoop on its own worker thread so the window stays responsive: commands are queued
// to the worker, results come back as signals carrying immutable snapshots. Start runs one
// iteration per timer tick (every dt = 40 ms when paced, back to back otherwise) until the run
// finishes or Stop; Step runs exactly one.

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>

#include "servo_loop.h"

class QThread;

namespace visnav::ui {

/// The reference and how the camera sees, after load / capture / setReference / configure.
struct ServoSetup {
  ServoImageSource source = ServoImageSource::ProjectedFeatures;
  std::string renderNote;
  std::string controllerName;
  std::vector<std::string> errorNames;
  ServoReference reference;
  bench::ServoScenario scenario;
};

/// One iteration (or preview) and the run's numbers so far.
struct ServoUpdate {
  ServoFrame frame;
  ServoSummary summary;
};

using ServoSetupPtr = std::shared_ptr<const ServoSetup>;
using ServoUpdatePtr = std::shared_ptr<const ServoUpdate>;
using ReferenceCapturePtr = std::shared_ptr<const ReferenceCapture>;

class ServoWorker;

class ServoSession : public QObject {
  Q_OBJECT
 public:
  explicit ServoSession(RendererFactory factory, std::filesystem::path textureDir,
                        QObject* parent = nullptr);
  ~ServoSession() override;

  bool running() const { return running_; }

 public slots:
  void load(const bench::ServoScenario& scenario);
  /// Controller, gains and saturation from these scenario fields; restarts the run.
  void configure(const bench::ServoScenario& fields);
  void start(bool paced);
  void stop();
  void step();
  void restart();
  void jog(const Eigen::Vector3d& translation, const Eigen::Vector3d& rotation);
  void moveToDisplacedStart();
  void capture(double spacingDeg, int auxiliaryViews);
  void setReference(const ReferenceCapturePtr& views);

 signals:
  void setupChanged(const visnav::ui::ServoSetupPtr& setup);
  void updated(const visnav::ui::ServoUpdatePtr& update);
  void captured(const visnav::ui::ReferenceCapturePtr& capture);
  void runningChanged(bool running);
  void failed(const QString& what);

 private:
  void post(std::function<void(ServoWorker&)> f);

  QThread* thread_ = nullptr;
  ServoWorker* worker_ = nullptr;
  std::shared_ptr<std::atomic<bool>> stopRequested_;
  bool running_ = false;
};

}  // namespace visnav::ui

Q_DECLARE_METATYPE(visnav::ui::ServoSetupPtr)
Q_DECLARE_METATYPE(visnav::ui::ServoUpdatePtr)
Q_DECLARE_METATYPE(visnav::ui::ReferenceCapturePtr)
