#pragma once
// The keyboard cheat sheet (F1 or ?): every key of the operator window in one table.

#include <QDialog>

namespace visnav::ui {

class ShortcutSheet : public QDialog {
  Q_OBJECT
 public:
  explicit ShortcutSheet(QWidget* parent = nullptr);
  /// The rows shown, (keys, what they do); the user guide lists the same.
  static QList<QPair<QString, QString>> rows();
};

}  // namespace visnav::ui
