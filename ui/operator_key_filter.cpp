#include "operator_key_filter.h"

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>
#include <QWidget>

#include "keyboard_teleop.h"

namespace visnav::ui {

OperatorKeyFilter::OperatorKeyFilter(QWidget* window, KeyboardTeleop& keys,
                                     std::function<void()> emergencyStop, QObject* parent)
    : QObject(parent), window_(window), keys_(keys), emergencyStop_(std::move(emergencyStop)) {}

bool OperatorKeyFilter::takesText(const QWidget* w) {
  if (!w) return false;
  if (qobject_cast<const QLineEdit*>(w) || qobject_cast<const QAbstractSpinBox*>(w) ||
      qobject_cast<const QTextEdit*>(w) || qobject_cast<const QPlainTextEdit*>(w))
    return true;
  if (auto* combo = qobject_cast<const QComboBox*>(w)) return combo->isEditable();
  return false;
}

bool OperatorKeyFilter::belongsToWindow(const QWidget* w) const {
  for (; w; w = w->parentWidget())  // crosses floating docks, unlike QWidget::isAncestorOf
    if (w == window_) return true;
  return false;
}

bool OperatorKeyFilter::eventFilter(QObject* watched, QEvent* event) {
  switch (event->type()) {
    case QEvent::KeyPress:
    case QEvent::KeyRelease: {
      // Key events reach the QWindow first and then the focus widget; act on the widget only.
      if (!watched->isWidgetType()) return false;
      auto* key = static_cast<QKeyEvent*>(event);
      const bool press = event->type() == QEvent::KeyPress;
      if (key->key() == Qt::Key_Space) {
        if (press && !key->isAutoRepeat()) emergencyStop_();
        return true;  // neither the press nor the release reaches the widget
      }
      if (!KeyboardTeleop::isDrivingKey(key->key())) return false;
      auto* w = static_cast<QWidget*>(watched);
      if (!press) {
        if (key->isAutoRepeat()) return keys_.drivingBase() || keys_.movingPanTilt();
        return keys_.release(key->key());  // also when focus moved into a text field meanwhile
      }
      constexpr auto kCommandModifiers = Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier;
      if ((key->modifiers() & kCommandModifiers) || !belongsToWindow(w) || takesText(w))
        return false;
      if (!key->isAutoRepeat()) keys_.press(key->key());
      return true;
    }
    case QEvent::WindowDeactivate:
      if (watched == window_) keys_.releaseAll();
      return false;
    case QEvent::ApplicationStateChange:
      if (QGuiApplication::applicationState() != Qt::ApplicationActive) keys_.releaseAll();
      return false;
    default:
      return false;
  }
}

}  // namespace visnav::ui
