#pragma once
// The application-wide key filter of the operator window (MainWindow installs it on qApp and
// removes it again; it is an object, not global state):
//  - Space latches the emergency stop from anywhere in the application, also while a text
//    field or a dialog has focus (the Space never reaches the widget);
//  - driving keys go to KeyboardTeleop when the event is for the operator window (or one of its
//    floating docks), no text field has focus and no Ctrl/Alt/Meta is held; auto-repeat is
//    swallowed;
//  - the window losing activation (or the application going inactive) releases every held key.

#include <QObject>
#include <functional>

class QWidget;

namespace visnav::ui {

class KeyboardTeleop;

class OperatorKeyFilter : public QObject {
  Q_OBJECT
 public:
  OperatorKeyFilter(QWidget* window, KeyboardTeleop& keys, std::function<void()> emergencyStop,
                    QObject* parent = nullptr);

  /// True for widgets that take typed text (line edits, spin boxes, text edits, editable combos).
  static bool takesText(const QWidget* w);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool belongsToWindow(const QWidget* w) const;

  QWidget* window_;
  KeyboardTeleop& keys_;
  std::function<void()> emergencyStop_;
};

}  // namespace visnav::ui
