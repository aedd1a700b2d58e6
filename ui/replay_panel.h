#pragma once
// The replay panel (issue 9, docs/recording.md, docs/user-guide.md "Replay"): open a recording
// and replay it as hardware with two controllers side by side — A with the recorded gains, B
// with gains the operator changes — each recomputing on the recorded inputs; their outputs
// (the turn rate ω commanded at every navigation step) plotted overlaid against recorded time.
// Transport: play / pause, step (one engine cycle of both), speed 0.25x-8x or lock-step, seek by
// time with a slider in seconds (to the first recorded frame at or after the time).

#include <QWidget>
#include <memory>

#include "replay_run.h"
#include "visnav/recording/recording.h"

class QChart;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineSeries;
class QPushButton;
class QSlider;
class QValueAxis;

namespace visnav::ui {

class ReplayPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ReplayPanel(QWidget* parent = nullptr);
  ~ReplayPanel() override;

  /// How runs are made (app/gui); without it Open is disabled.
  void setRunFactory(ReplayRunFactory factory);

  /// Open a recording (paused at its start); false with the reason in lastError().
  bool openRecording(const std::filesystem::path& folder);
  void play();
  void pause();
  /// One engine cycle of both controllers (pauses first).
  void step();
  /// 0.25-8, or 0 for lock-step.
  void setSpeed(double speed);
  /// Restart both controllers at the first recorded frame at or after `seconds` (recorded
  /// clock time from the recording's start); keeps the paused / playing state.
  void seekTo(double seconds);
  /// Restart B with these two gains (ReplayRun::gain; A as recorded) from the current seek
  /// point.
  void setGainsB(double gain0, double gain1);

  /// Where the runs started (recorded clock time) after the last seek.
  hardware::Time seekTime() const { return seekTime_; }
  /// Recorded clock time of run A now.
  hardware::Time timeNow() const;
  bool isPaused() const { return paused_; }
  ReplayRun* runA() const { return a_.get(); }
  ReplayRun* runB() const { return b_.get(); }
  std::shared_ptr<const recording::Recording> recording() const { return recording_; }
  QString lastError() const { return error_; }
  /// Controller A's gains as shown, with where they come from.
  QString gainsText() const;
  /// The plotted series (ω of A and B): points as (recorded s, rad/s).
  QLineSeries* seriesA() const { return seriesA_; }
  QLineSeries* seriesB() const { return seriesB_; }
  /// Refresh the plot, slider and readouts now (a timer does it 10 times a second).
  void refresh();

 private:
  void buildUi();
  /// A run of `folder` from `seek` at the panel's speed (controller A's gains).
  ReplayRequest request(const std::filesystem::path& folder, hardware::Time seek,
                        bool paused) const;
  /// New runs A and B from seekTime_ (A may be made already: openRecording's).
  void restartRuns(std::unique_ptr<ReplayRun> preparedA = nullptr);
  void updateTransport();
  void openDialog();

  ReplayRunFactory factory_;
  std::shared_ptr<const recording::Recording> recording_;
  std::unique_ptr<ReplayRun> a_, b_;
  hardware::Time seekTime_{0};
  double speed_ = 1.0;  ///< 0 = lock-step
  bool paused_ = true;
  std::array<double, 2> gainsB_{};
  bool gainsBSet_ = false;
  QString error_;

  QPushButton *open_, *play_, *step_, *applyB_;
  QComboBox* speedBox_;
  QSlider* slider_;
  QLabel *file_, *time_, *gainsA_, *difference_, *message_;
  std::array<QDoubleSpinBox*, 2> gainB_{};
  std::array<QLabel*, 2> gainBLabel_{};
  QChart* chart_;
  QLineSeries *seriesA_, *seriesB_;
  QValueAxis *xAxis_, *yAxis_;
  class QTimer* timer_;
  bool sliderHeld_ = false;
};

}  // namespace visnav::ui
