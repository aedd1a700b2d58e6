#include "perception_settings_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>

namespace visnav::ui {

namespace {
const QString kPrefix = QStringLiteral("perception/v1/");
}

PerceptionSettingsPage::PerceptionSettingsPage(QSettings& settings, QWidget* parent)
    : QWidget(parent),
      settings_(settings),
      extractor_(new QComboBox(this)),
      features_(new QSpinBox(this)),
      cols_(new QSpinBox(this)),
      rows_(new QSpinBox(this)),
      baseline_(new QSpinBox(this)),
      ratio_(new QDoubleSpinBox(this)),
      crossCheck_(new QCheckBox(tr("Cross-check (keep mutual best matches only)"), this)) {
  setObjectName("perceptionSettingsPage");
  extractor_->setObjectName("perceptionExtractor");
  extractor_->addItem(tr("SIFT (thesis default)"), "sift");
  extractor_->addItem(tr("ORB (fast, binary)"), "orb");
  extractor_->addItem(tr("AKAZE (binary)"), "akaze");
  features_->setObjectName("perceptionFeatures");
  features_->setRange(50, 5000);
  features_->setSingleStep(50);
  features_->setToolTip(tr("Keep at most this many features (strongest first)"));
  ratio_->setObjectName("perceptionRatio");
  ratio_->setRange(0.5, 1.0);
  ratio_->setSingleStep(0.05);
  ratio_->setDecimals(2);
  ratio_->setToolTip(tr("Lowe's ratio test: keep a match when best < ratio × second best"));
  cols_->setObjectName("perceptionGridCols");
  cols_->setRange(2, 40);
  rows_->setObjectName("perceptionGridRows");
  rows_->setRange(1, 20);
  baseline_->setObjectName("perceptionBaseline");
  baseline_->setRange(1, 30);
  baseline_->setToolTip(tr("Flow between frames this many perception runs apart"));

  auto* form = new QFormLayout(this);
  form->addRow(tr("&Extractor:"), extractor_);
  form->addRow(tr("&Feature count:"), features_);
  form->addRow(tr("&Ratio:"), ratio_);
  form->addRow(QString(), crossCheck_);
  form->addRow(tr("ttc grid &columns:"), cols_);
  form->addRow(tr("ttc grid &rows:"), rows_);
  form->addRow(tr("Flow &baseline (runs):"), baseline_);
  auto* note = new QLabel(tr("Changes apply at the next perception run and are saved."), this);
  note->setWordWrap(true);
  note->setEnabled(false);
  form->addRow(note);

  setValue(load(settings_));
  connect(extractor_, &QComboBox::currentIndexChanged, this, &PerceptionSettingsPage::changed);
  for (auto* s : {features_, cols_, rows_, baseline_})
    connect(s, &QSpinBox::valueChanged, this, &PerceptionSettingsPage::changed);
  connect(ratio_, &QDoubleSpinBox::valueChanged, this, &PerceptionSettingsPage::changed);
  connect(crossCheck_, &QCheckBox::toggled, this, &PerceptionSettingsPage::changed);
}

vision::PerceptionSettings PerceptionSettingsPage::value() const {
  vision::PerceptionSettings s;
  s.extractor = vision::parseExtractorKind(extractor_->currentData().toString().toStdString());
  s.maxFeatures = features_->value();
  s.matcher.ratio = ratio_->value();
  s.matcher.crossCheck = crossCheck_->isChecked();
  s.ttcCols = cols_->value();
  s.ttcRows = rows_->value();
  s.flowBaselineFrames = baseline_->value();
  return s;
}

void PerceptionSettingsPage::setValue(const vision::PerceptionSettings& s) {
  loading_ = true;
  extractor_->setCurrentIndex(
      std::max(0, extractor_->findData(QString::fromStdString(vision::toString(s.extractor)))));
  features_->setValue(s.maxFeatures);
  ratio_->setValue(s.matcher.ratio);
  crossCheck_->setChecked(s.matcher.crossCheck);
  cols_->setValue(s.ttcCols);
  rows_->setValue(s.ttcRows);
  baseline_->setValue(s.flowBaselineFrames);
  loading_ = false;
}

vision::PerceptionSettings PerceptionSettingsPage::load(QSettings& q) {
  vision::PerceptionSettings d, s;
  try {
    s.extractor = vision::parseExtractorKind(
        q.value(kPrefix + "extractor", QString::fromStdString(vision::toString(d.extractor)))
            .toString()
            .toStdString());
  } catch (const std::exception&) {
    s.extractor = d.extractor;  // an unknown name in the file: the default
  }
  s.maxFeatures = q.value(kPrefix + "maxFeatures", d.maxFeatures).toInt();
  s.matcher.ratio = q.value(kPrefix + "ratio", d.matcher.ratio).toDouble();
  s.matcher.crossCheck = q.value(kPrefix + "crossCheck", d.matcher.crossCheck).toBool();
  s.ttcCols = q.value(kPrefix + "ttcCols", d.ttcCols).toInt();
  s.ttcRows = q.value(kPrefix + "ttcRows", d.ttcRows).toInt();
  s.flowBaselineFrames = q.value(kPrefix + "flowBaselineFrames", d.flowBaselineFrames).toInt();
  return s.validate().empty() ? s : d;
}

void PerceptionSettingsPage::save(QSettings& q, const vision::PerceptionSettings& s) {
  q.setValue(kPrefix + "extractor", QString::fromStdString(vision::toString(s.extractor)));
  q.setValue(kPrefix + "maxFeatures", s.maxFeatures);
  q.setValue(kPrefix + "ratio", s.matcher.ratio);
  q.setValue(kPrefix + "crossCheck", s.matcher.crossCheck);
  q.setValue(kPrefix + "ttcCols", s.ttcCols);
  q.setValue(kPrefix + "ttcRows", s.ttcRows);
  q.setValue(kPrefix + "flowBaselineFrames", s.flowBaselineFrames);
}

void PerceptionSettingsPage::changed() {
  if (loading_) return;
  const auto s = value();
  save(settings_, s);
  emit settingsChanged(s);
}

}  // namespace visnav::ui
