#include "teach_thresholds_page.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>

namespace visnav::ui {

namespace {
const QString kPrefix = QStringLiteral("teach/v1/");
constexpr int kMaxFeatures = 5000;  // the extractor keeps at most 1000; room for other settings
constexpr int kMaxShared = 1000;
}  // namespace

TeachThresholdsPage::TeachThresholdsPage(QSettings& settings, QWidget* parent)
    : QWidget(parent),
      settings_(settings),
      features_(new QSpinBox(this)),
      shared_(new QSpinBox(this)),
      entropy_(new QDoubleSpinBox(this)) {
  setObjectName("teachThresholdsPage");
  features_->setObjectName("teachMinFeatures");
  features_->setRange(0, kMaxFeatures);
  features_->setSingleStep(10);
  features_->setToolTip(tr("A view with fewer features is weak"));
  entropy_->setObjectName("teachMinEntropy");
  entropy_->setRange(0.0, 1.0);
  entropy_->setSingleStep(0.05);
  entropy_->setDecimals(2);
  entropy_->setToolTip(
      tr("A view whose features crowd into few of the 10 columns (E_u) or rows (E_v) is weak; "
         "1 = spread evenly (eq. 6.3, 6.4)"));
  shared_->setObjectName("teachMinShared");
  shared_->setRange(0, kMaxShared);
  shared_->setToolTip(
      tr("A view sharing fewer ratio-test matches with the previous waypoint's view is weak: "
         "localization may not link the two"));

  auto* form = new QFormLayout(this);
  form->addRow(tr("Minimum &features:"), features_);
  form->addRow(tr("Minimum &entropy E_u, E_v:"), entropy_);
  form->addRow(tr("Minimum &shared with the previous:"), shared_);
  auto* note = new QLabel(
      tr("A weak waypoint is captured only after a second press of C. Changes apply at once "
         "and are saved."),
      this);
  note->setWordWrap(true);
  note->setEnabled(false);
  form->addRow(note);

  setValue(load(settings_));
  for (auto* s : {features_, shared_})
    connect(s, &QSpinBox::valueChanged, this, &TeachThresholdsPage::changed);
  connect(entropy_, &QDoubleSpinBox::valueChanged, this, &TeachThresholdsPage::changed);
}

teach::QualityThresholds TeachThresholdsPage::value() const {
  teach::QualityThresholds t;
  t.minFeatures = static_cast<std::size_t>(features_->value());
  t.minEntropy = entropy_->value();
  t.minShared = static_cast<std::size_t>(shared_->value());
  return t;
}

void TeachThresholdsPage::setValue(const teach::QualityThresholds& t) {
  loading_ = true;
  features_->setValue(static_cast<int>(t.minFeatures));
  entropy_->setValue(t.minEntropy);
  shared_->setValue(static_cast<int>(t.minShared));
  loading_ = false;
}

teach::QualityThresholds TeachThresholdsPage::load(QSettings& q) {
  const teach::QualityThresholds d;
  bool okF = false, okE = false, okS = false;
  const int f = q.value(kPrefix + "minFeatures", int(d.minFeatures)).toInt(&okF);
  const double e = q.value(kPrefix + "minEntropy", d.minEntropy).toDouble(&okE);
  const int s = q.value(kPrefix + "minShared", int(d.minShared)).toInt(&okS);
  teach::QualityThresholds t = d;  // an unusable entry in the file: that threshold's default
  if (okF && f >= 0 && f <= kMaxFeatures) t.minFeatures = static_cast<std::size_t>(f);
  if (okE && e >= 0.0 && e <= 1.0) t.minEntropy = e;
  if (okS && s >= 0 && s <= kMaxShared) t.minShared = static_cast<std::size_t>(s);
  return t;
}

void TeachThresholdsPage::save(QSettings& q, const teach::QualityThresholds& t) {
  q.setValue(kPrefix + "minFeatures", int(t.minFeatures));
  q.setValue(kPrefix + "minEntropy", t.minEntropy);
  q.setValue(kPrefix + "minShared", int(t.minShared));
}

void TeachThresholdsPage::changed() {
  if (loading_) return;
  const auto t = value();
  save(settings_, t);
  emit thresholdsChanged(t);
}

}  // namespace visnav::ui
