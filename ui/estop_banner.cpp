#include "estop_banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>

#include "status_colours.h"
#include "themed_icon.h"

namespace visnav::ui {

EStopBanner::EStopBanner(QWidget* parent)
    : QFrame(parent), text_(new QLabel(this)), resume_(new QPushButton(this)) {
  setObjectName("estopBanner");
  // A style sheet, not the palette: inside a toolbar the palette is the toolbar's.
  setStyleSheet(QStringLiteral("QFrame#estopBanner { background-color: %1; border-radius: %3px; }"
                               "QFrame#estopBanner > QLabel { color: %2; }")
                    .arg(status::emergencyRed().name(), status::badgeText().name())
                    .arg(fontMetrics().height() / 4));
  QFont f = text_->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.15);
  text_->setFont(f);
  text_->setTextFormat(Qt::PlainText);

  resume_->setText(tr("Resume"));
  resume_->setIcon(themedIcon(":/icons/resume.svg"));
  resume_->setToolTip(tr("Clear the stop. The robot stays still until you drive again."));
  resume_->setFocusPolicy(Qt::NoFocus);  // never triggered by the keyboard, only by a click
  resume_->setAutoDefault(false);
  resume_->setMinimumHeight(fontMetrics().height() * 2);
  resume_->setMinimumWidth(fontMetrics().horizontalAdvance(resume_->text()) +
                           fontMetrics().height() * 4);

  auto* layout = new QHBoxLayout(this);
  const int m = fontMetrics().height() / 2;
  layout->setContentsMargins(m * 2, m, m, m);
  layout->addWidget(text_, 1);
  layout->addWidget(resume_);
  connect(resume_, &QPushButton::clicked, this, &EStopBanner::resumeRequested);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

bool EStopBanner::showTelemetry(const TelemetryPtr& t) {
  if (!t) return false;
  if (t->emergencyStop)
    text_->setText(
        tr("EMERGENCY STOP — the robot is halted. Nothing moves until you click Resume."));
  else if (t->safeStop) {
    QString reason = QString::fromStdString(t->stopReason);
    reason.remove(QRegularExpression("^safe stop: "));
    text_->setText(tr("SAFE STOP — %1. Fix the cause, then click Resume.").arg(reason));
  }
  return t->emergencyStop || t->safeStop;
}

}  // namespace visnav::ui
