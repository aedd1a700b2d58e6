#pragma once
// The perception settings page: extractor (SIFT / ORB / AKAZE), feature count, ratio test,
// cross-check, ttc grid size and flow baseline. Values persist in QSettings under
// "perception/v1/..." and every change is emitted at once (the engine applies it at its next
// perception run), so the page needs no OK button.

#include <QWidget>

#include "visnav/vision/perception_pipeline.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSettings;
class QSpinBox;

namespace visnav::ui {

class PerceptionSettingsPage : public QWidget {
  Q_OBJECT
 public:
  explicit PerceptionSettingsPage(QSettings& settings, QWidget* parent = nullptr);

  /// What the widgets show.
  vision::PerceptionSettings value() const;
  void setValue(const vision::PerceptionSettings& s);

  /// The saved settings (defaults for missing or unusable entries).
  static vision::PerceptionSettings load(QSettings& settings);
  static void save(QSettings& settings, const vision::PerceptionSettings& s);

  QComboBox* extractorBox() const { return extractor_; }
  QSpinBox* featuresBox() const { return features_; }
  QDoubleSpinBox* ratioBox() const { return ratio_; }
  QSpinBox* colsBox() const { return cols_; }
  QSpinBox* rowsBox() const { return rows_; }

 signals:
  void settingsChanged(const visnav::vision::PerceptionSettings& settings);

 private:
  void changed();

  QSettings& settings_;
  QComboBox* extractor_;
  QSpinBox *features_, *cols_, *rows_, *baseline_;
  QDoubleSpinBox* ratio_;
  QCheckBox* crossCheck_;
  bool loading_ = false;
};

}  // namespace visnav::ui
