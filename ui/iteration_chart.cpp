#include "iteration_chart.h"

#include <QChart>
#include <QLegend>
#include <QObject>
#include <QValueAxis>

namespace visnav::ui {

QChart* iterationChart(const QString& title, const QString& yTitle, IterationAxes& axes) {
  auto* c = new QChart;
  c->setTitle(title);
  c->legend()->setAlignment(Qt::AlignTop);
  c->setMargins(QMargins(2, 2, 2, 2));
  axes.x = new QValueAxis;
  axes.x->setTitleText(QObject::tr("iteration"));
  axes.x->setLabelFormat("%d");
  axes.y = new QValueAxis;
  axes.y->setTitleText(yTitle);
  c->addAxis(axes.x, Qt::AlignBottom);
  c->addAxis(axes.y, Qt::AlignLeft);
  return c;
}

}  // namespace visnav::ui
