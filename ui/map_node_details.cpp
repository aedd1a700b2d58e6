#include "map_node_details.h"

#include <QCheckBox>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>

#include "image_view.h"
#include "map_document.h"
#include "visnav/store/database.h"
#include "visnav/store/view_repository.h"

namespace visnav::ui {

namespace {
QString degrees(double rad) {
  return QString::number(rad * 180.0 / std::numbers::pi, 'f', 1) + QChar(0xb0);
}
}  // namespace

MapNodeDetails::MapNodeDetails(QWidget* parent) : QWidget(parent) {
  setObjectName("mapNodeDetails");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  header_ = new QLabel(this);
  header_->setObjectName("mapDetailsHeader");
  header_->setWordWrap(true);
  header_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  header_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  layout->addWidget(header_);
  list_ = new QListWidget(this);
  list_->setObjectName("mapDetailsViews");
  list_->setMaximumHeight(fontMetrics().height() * 5);
  list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  list_->setWordWrap(true);
  layout->addWidget(list_);
  image_ = new ImageView(this);
  image_->setObjectName("mapDetailsImage");
  image_->setMinimumSize(160, 120);
  layout->addWidget(image_, 1);
  auto* row = new QHBoxLayout;
  showFeatures_ = new QCheckBox(tr("Show features"), this);
  showFeatures_->setChecked(true);
  featureInfo_ = new QLabel(this);
  row->addWidget(showFeatures_);
  row->addWidget(featureInfo_, 1);
  layout->addLayout(row);

  image_->addOverlay([this](QPainter& p, const ImageOverlayContext& ctx) {
    if (!showFeatures_->isChecked()) return;
    const double lw = 1.5 / std::max(ctx.scale, 1e-3);  // ~1.5 screen pixels
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(0x00, 0xe6, 0x76), lw));
    p.setBrush(Qt::NoBrush);
    for (const auto& k : keypoints_) {
      const QPointF c(k[0], k[1]);
      const double r = std::max<double>(k[3], 2.0);
      p.drawEllipse(c, r, r);
      // phi in degrees, clockwise on screen (OpenCV, docs/frames.md).
      const double a = k[2] * std::numbers::pi / 180.0;
      p.drawLine(c, c + QPointF(std::cos(a), std::sin(a)) * r);
    }
  });
  connect(list_, &QListWidget::currentRowChanged, this, &MapNodeDetails::showView);
  connect(showFeatures_, &QCheckBox::toggled, image_, qOverload<>(&QWidget::update));
  clear();
}

void MapNodeDetails::clear() {
  db_ = nullptr;
  views_.clear();
  keypoints_.clear();
  drawnFeatures_ = 0;
  header_->setText(tr("Click a node to see its views and features, or an edge for its type."));
  list_->clear();
  list_->setVisible(false);
  image_->setPlaceholder({});
  image_->setVisible(false);
  showFeatures_->setVisible(false);
  featureInfo_->clear();
}

QString MapNodeDetails::headerText() const {
  return header_->text();
}

void MapNodeDetails::showNode(store::Database& db, const store::NodeRecord& node) {
  const int keepRow =
      (db_ == &db && !views_.empty() && header_->property("node") == qint64(node.id))
          ? std::max(list_->currentRow(), 0)
          : 0;
  clear();
  db_ = &db;
  header_->setProperty("node", qint64(node.id));
  QString text = tr("<b>%1</b> &nbsp;(node %2, %3)<br>")
                     .arg(nodeLabel(node).toHtmlEscaped())
                     .arg(node.id)
                     .arg(nodeTypeLabel(node.type).toLower());
  text += tr("odometry x %1 m, z %2 m, θ %3")
              .arg(node.pose.x, 0, 'f', 2)
              .arg(node.pose.z, 0, 'f', 2)
              .arg(degrees(node.pose.theta));
  if (node.display)
    text += tr("<br>drawn at x %1 m, z %2 m (moved)")
                .arg(node.display->x, 0, 'f', 2)
                .arg(node.display->z, 0, 'f', 2);
  text += tr("<br>taught %1").arg(QString::fromStdString(node.createdAt));
  if (node.damaged)
    text += tr("<br><span style='color:#c62828'><b>damaged:</b> %1</span>")
                .arg(QString::fromStdString(node.damageReason).toHtmlEscaped());
  try {
    views_ = store::viewsOfNodeForDisplay(db, node.id);
  } catch (const std::exception& e) {
    text += tr("<br><span style='color:#c62828'>its views cannot be read: %1</span>")
                .arg(QString::fromUtf8(e.what()).toHtmlEscaped());
  }
  header_->setText(text);
  list_->setVisible(true);
  image_->setVisible(true);
  showFeatures_->setVisible(true);
  for (const auto& nv : views_) {
    const auto& v = nv.view;
    QString line = tr("view %1 · %2 %3×%4")
                       .arg(v.id)
                       .arg(v.camera == store::CameraKind::Omni ? tr("omni") : tr("pan-tilt"))
                       .arg(v.intrinsics.width)
                       .arg(v.intrinsics.height);
    if (v.camera == store::CameraKind::Mono)
      line += tr(" · pan %1 tilt %2").arg(degrees(v.pan), degrees(v.tilt));
    if (!nv.featureProblem.empty())
      line += tr(" · features damaged");
    else if (v.features)
      line += tr(" · %1 %2 features")
                  .arg(v.features->count)
                  .arg(QString::fromStdString(v.features->extractor));
    else
      line += tr(" · no features");
    list_->addItem(line);
  }
  if (views_.empty()) {
    image_->setPlaceholder(tr("This node has no views."));
  } else {
    list_->setCurrentRow(std::min<int>(keepRow, int(views_.size()) - 1));
  }
}

void MapNodeDetails::showEdge(const store::EdgeRecord& edge, const QString& fromLabel,
                              const QString& toLabel) {
  clear();
  QString behaviours;
  for (const auto& b : edge.behaviours)
    behaviours += (behaviours.isEmpty() ? "" : ", ") + QString::fromStdString(b);
  header_->setText(tr("<b>Edge %1</b>: %2 → %3<br>type %4, cost %5<br>behaviours: %6<br>"
                      "on failure: %7")
                       .arg(edge.id)
                       .arg(fromLabel.toHtmlEscaped(), toLabel.toHtmlEscaped(),
                            edgeTypeLabel(edge.type).toLower())
                       .arg(edge.cost)
                       .arg(behaviours.isEmpty() ? tr("(default of its type)") : behaviours)
                       .arg(failurePolicyLabel(edge.failurePolicy).toHtmlEscaped()));
}

int MapNodeDetails::currentView() const {
  return list_->currentRow();
}

void MapNodeDetails::setCurrentView(int row) {
  list_->setCurrentRow(row);
}

void MapNodeDetails::showView(int row) {
  keypoints_.clear();
  drawnFeatures_ = 0;
  featureInfo_->clear();
  if (!db_ || row < 0 || row >= int(views_.size())) return;
  const auto& nv = views_[std::size_t(row)];
  QImage img;
  try {
    const auto bytes = store::ViewRepository(*db_).image(nv.view.id);
    if (!bytes.empty())
      img = QImage::fromData(reinterpret_cast<const uchar*>(bytes.data()), int(bytes.size()));
  } catch (const std::exception& e) {
    image_->setPlaceholder(tr("The image cannot be read: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  if (!nv.featureProblem.empty()) {
    featureInfo_->setText(tr("features damaged"));
    featureInfo_->setToolTip(QString::fromStdString(nv.featureProblem));
  } else if (nv.view.features) {
    try {
      keypoints_ = store::unpackKeypoints(nv.view.features->keypoints);
    } catch (const std::exception& e) {
      featureInfo_->setToolTip(QString::fromUtf8(e.what()));
    }
    drawnFeatures_ = int(keypoints_.size());
    featureInfo_->setText(tr("%1 features").arg(drawnFeatures_));
  } else {
    featureInfo_->setText(tr("no features stored"));
  }
  if (img.isNull()) {
    image_->setPlaceholder(nv.view.imageFormat == store::ImageFormat::None
                               ? tr("No image stored for this view.")
                               : tr("The stored image cannot be decoded."));
  } else {
    image_->setImage(std::move(img));
  }
}

}  // namespace visnav::ui
