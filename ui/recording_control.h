#pragma once
// Recording in the operator window (issue 9, docs/recording.md): the Record action (Ctrl+R,
// toolbar and File menu) records the running session to a new folder under the recordings
// folder — every device call of the engine through the session's RecordingSwitch — and a
// readout beside it shows the folder's size in MB, the frames written and dropped and the time
// while recording; the same action stops (the recording is closed: its "end" line written).

#include <QObject>
#include <QString>
#include <QTimer>
#include <filesystem>
#include <memory>

#include "visnav/recording/recording_switch.h"

class QAction;
class QLabel;

namespace visnav::ui {

class RecordingControl : public QObject {
  Q_OBJECT
 public:
  /// `recordings`: the folder new recordings go into (one sub-folder per recording, named by
  /// its start time).
  RecordingControl(std::shared_ptr<recording::RecordingSwitch> recordSwitch,
                   std::filesystem::path recordings, QObject* parent = nullptr);
  /// Stops a running recording (closed, readable).
  ~RecordingControl() override;

  QAction* action() const { return action_; }
  /// The readout ("● REC 12.3 MB · 120 frames · 0 dropped · 0:12"; the last folder when off).
  QLabel* readout() const { return readout_; }

  /// Start recording into `folder` (default: a new one under the recordings folder); false
  /// with the reason in lastError() when the folder is refused.
  bool start(const std::filesystem::path& folder = {});
  void stop();
  bool recording() const;
  std::filesystem::path folder() const { return folder_; }
  QString lastError() const { return error_; }
  /// Refresh the readout now (the timer does it 4 times a second).
  void refresh();

 signals:
  void message(const QString& text);  ///< for the status bar

 private:
  std::shared_ptr<recording::RecordingSwitch> switch_;
  std::filesystem::path recordings_, folder_;
  QAction* action_;
  QLabel* readout_;
  QTimer timer_;
  qint64 startedMs_ = 0;
  QString error_;
};

}  // namespace visnav::ui
