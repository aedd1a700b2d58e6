#pragma once
// The reference view (left) and the current view (right) side by side, their features as
// circles (radius = keypoint scale) and a line per match between them. Without images (the
// projected-feature camera) the features are drawn on a grey canvas of the image's size.

#include <vector>

#include "image_view.h"
#include "visnav/vision/augmented_feature.h"
#include "visnav/vision/matcher.h"

namespace visnav::ui {

class ServoMatchView : public ImageView {
  Q_OBJECT
 public:
  explicit ServoMatchView(QWidget* parent = nullptr);

  void setReference(const cv::Mat& image, const vision::FeatureSet& features, QSize imageSize);
  void setCurrent(const cv::Mat& image, const vision::FeatureSet& features,
                  const std::vector<vision::FeatureMatch>& matches);
  int matchCount() const { return int(matches_.size()); }

 private:
  void compose();
  void paintFeatures(QPainter& p) const;

  QImage reference_, current_;
  QSize size_{640, 480};
  std::vector<QPointF> refPoints_, curPoints_;
  std::vector<double> refRadii_, curRadii_;
  std::vector<std::pair<int, int>> matches_;  ///< (current, reference)
};

}  // namespace visnav::ui
