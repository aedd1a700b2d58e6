#include "panel_layout.h"

#include <QBoxLayout>
#include <QScrollArea>

namespace visnav::ui {

QScrollArea* addControlsColumn(QBoxLayout* layout, QWidget* controls, QWidget* parent) {
  auto* scroll = new QScrollArea(parent);
  scroll->setWidget(controls);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(scroll->widget()->sizeHint().width() + 20);
  layout->addWidget(scroll);
  return scroll;
}

}  // namespace visnav::ui
