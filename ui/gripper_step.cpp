#include "gripper_step.h"

#include <QMetaObject>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gripper_alignment.h"
#include "visnav/mission/mission_run_recorder.h"
#include "visnav/store/database.h"

namespace visnav::ui {

namespace {

/// Thrown by the training's progress callback when Stop was pressed.
struct Stopped : std::runtime_error {
  Stopped() : std::runtime_error("stopped; nothing was stored") {}
};

}  // namespace

GripperStep::GripperStep(QObject* parent) : QObject(parent) {}

GripperStep::~GripperStep() {
  stop_ = true;
  if (worker_.joinable()) worker_.join();
}

bool GripperStep::start(std::function<void()> job) {
  if (busy_) return false;
  if (worker_.joinable()) worker_.join();  // the previous job has ended (busy_ is false)
  busy_ = true;
  stop_ = false;
  emit busyChanged(true);
  worker_ = std::thread([this, job = std::move(job)] {
    QString error;
    try {
      job();
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
    // Delivered on the UI thread; dropped if this object is gone (the destructor joins first).
    QMetaObject::invokeMethod(
        this,
        [this, error] {
          busy_ = false;
          if (!error.isEmpty()) emit failed(error);
          emit busyChanged(false);
        },
        Qt::QueuedConnection);
  });
  return true;
}

bool GripperStep::teachProducts(const std::filesystem::path& database, std::int64_t mapId,
                                const geometry::RobotPose& placement) {
  return start([this, database, mapId, placement] {
    auto db = store::Database::open(database, store::OpenMode::MustExist);
    const auto products = app::teachWorkcellObjects(db, mapId, placement, 1, [this](int d, int t) {
      if (stop_) throw Stopped();
      QMetaObject::invokeMethod(
          this, [this, d, t] { emit progress(d, t); }, Qt::QueuedConnection);
    });
    QStringList lines;
    for (const auto& p : products)
      lines << tr("'%1': %2 reference views with the arm, cost model r %3 on held-out runs")
                   .arg(QString::fromStdString(p.name))
                   .arg(p.views)
                   .arg(p.rWithCriteria, 0, 'f', 3);
    QMetaObject::invokeMethod(
        this, [this, lines] { emit taught(lines); }, Qt::QueuedConnection);
  });
}

bool GripperStep::align(const std::filesystem::path& database, std::int64_t mapId,
                        std::int64_t runId, const std::string& object,
                        const geometry::RobotPose& robot) {
  return start([this, database, mapId, runId, object, robot] {
    mission::MissionRunRecorder recorder(
        store::Database::open(database, store::OpenMode::MustExist), mapId);
    app::GripperAlignmentOptions o;
    o.object = object;
    const auto a = app::alignAfterRun(recorder, runId, o, robot);
    const QString line = QString::fromStdString(app::gripperAlignmentLine(a));
    const bool ok = a.at("outcome") == "aligned";
    QMetaObject::invokeMethod(
        this, [this, line, ok] { emit aligned(line, ok); }, Qt::QueuedConnection);
  });
}

}  // namespace visnav::ui
