#pragma once
// The waypoint-quality thresholds of teach mode (issue 6): a waypoint is weak below
// `minFeatures` features, E_u or E_v below `minEntropy` (eq. 6.3-6.4 on one view), or fewer
// than `minShared` features shared with the previous waypoint. Values persist in QSettings
// under "teach/v1/..." and every change is emitted at once (the teach session re-assesses the
// live view at its next cycle), so the page needs no OK button.

#include <QWidget>

#include "visnav/teach/waypoint_quality.h"

class QDoubleSpinBox;
class QSettings;
class QSpinBox;

namespace visnav::ui {

class TeachThresholdsPage : public QWidget {
  Q_OBJECT
 public:
  explicit TeachThresholdsPage(QSettings& settings, QWidget* parent = nullptr);

  teach::QualityThresholds value() const;
  void setValue(const teach::QualityThresholds& t);

  /// The saved thresholds (the defaults for missing or unusable entries).
  static teach::QualityThresholds load(QSettings& settings);
  static void save(QSettings& settings, const teach::QualityThresholds& t);

  QSpinBox* minFeaturesBox() const { return features_; }
  QDoubleSpinBox* minEntropyBox() const { return entropy_; }
  QSpinBox* minSharedBox() const { return shared_; }

 signals:
  void thresholdsChanged(const visnav::teach::QualityThresholds& thresholds);

 private:
  void changed();

  QSettings& settings_;
  QSpinBox *features_, *shared_;
  QDoubleSpinBox* entropy_;
  bool loading_ = false;
};

}  // namespace visnav::ui
