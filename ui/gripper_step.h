#pragma once
// The mission console's mobile-manipulation step (issue 8 item 7, docs/mobile-manipulation.md)
// on a worker thread, so the window stays responsive: teach the workcell's products where the
// robot stands (app::teachWorkcellObjects, about half a minute of training), and after a run
// has docked, align the gripper with one of them (app::alignAfterRun: the result line in the
// run's log, the numbers in the store, the run failed when the arm did not align). One job at a
// time; results come back as signals on the UI thread. Simulation only: both take the robot's
// true pose, which places the simulated workcell and arm (no controller reads it).

#include <QObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "visnav/geometry/robot_pose.h"

namespace visnav::ui {

class GripperStep : public QObject {
  Q_OBJECT
 public:
  explicit GripperStep(QObject* parent = nullptr);
  /// Stops teaching at its next training run and waits for the worker.
  ~GripperStep() override;

  bool busy() const { return busy_; }

  /// Teaches every known product into map `mapId` of `database` with `placement` (the robot's
  /// true pose now) as where the workcell stands; replaces earlier sets of the same names.
  /// Refused (false) while a job runs.
  bool teachProducts(const std::filesystem::path& database, std::int64_t mapId,
                     const geometry::RobotPose& placement);
  /// Aligns the gripper with `object` after run `runId` ended Done with the robot at `robot`.
  bool align(const std::filesystem::path& database, std::int64_t mapId, std::int64_t runId,
             const std::string& object, const geometry::RobotPose& robot);
  /// Ends teaching at its next training run (nothing of it is stored).
  void stop() { stop_ = true; }

 signals:
  void busyChanged(bool busy);
  void progress(int done, int total);
  /// Teaching finished: one line per product ("'cereal box': 55 views, cost model r 0.78").
  void taught(const QStringList& lines);
  /// The step's line (gripperAlignmentLine) and whether the arm aligned.
  void aligned(const QString& line, bool ok);
  void failed(const QString& why);

 private:
  bool start(std::function<void()> job);

  std::thread worker_;
  std::atomic<bool> stop_{false};
  bool busy_ = false;
};

}  // namespace visnav::ui
