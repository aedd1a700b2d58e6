#pragma once
// The details pane of the map view: the selected node's record (type, name, odometry pose,
// display position, damage), its views from the store, and the selected view's image decoded
// from its stored bytes with the view's features drawn on it (circle of radius sigma and a line
// along phi for each), or an edge's record.

#include <QWidget>
#include <array>
#include <cstdint>
#include <vector>

#include "visnav/store/node_views.h"

class QCheckBox;
class QLabel;
class QListWidget;

namespace visnav::store {
class Database;
struct EdgeRecord;
struct NodeRecord;
}  // namespace visnav::store

namespace visnav::ui {

class ImageView;

class MapNodeDetails : public QWidget {
  Q_OBJECT
 public:
  explicit MapNodeDetails(QWidget* parent = nullptr);

  /// Show `node` and load its views from `db`.
  void showNode(store::Database& db, const store::NodeRecord& node);
  void showEdge(const store::EdgeRecord& edge, const QString& fromLabel, const QString& toLabel);
  void clear();

  /// For tests: the views listed, the one shown, and how many features are drawn on it.
  const std::vector<store::NodeView>& views() const { return views_; }
  int currentView() const;
  void setCurrentView(int row);
  int drawnFeatures() const { return drawnFeatures_; }
  const ImageView* imageView() const { return image_; }
  QString headerText() const;

 private:
  void showView(int row);

  store::Database* db_ = nullptr;
  std::vector<store::NodeView> views_;
  QLabel* header_ = nullptr;
  QListWidget* list_ = nullptr;
  ImageView* image_ = nullptr;
  QCheckBox* showFeatures_ = nullptr;
  QLabel* featureInfo_ = nullptr;
  std::vector<std::array<float, 4>> keypoints_;
  int drawnFeatures_ = 0;
};

}  // namespace visnav::ui
