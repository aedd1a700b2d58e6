#pragma once
// The only fixed colours of the UI: the e-stop red and the status badges. Each is a saturated,
// mid-dark tone carrying white text, so it reads the same on light and dark palettes.

#include <QColor>
#include <QString>

namespace visnav::ui::status {

inline QColor emergencyRed() {
  return QColor(0xc6, 0x28, 0x28);
}
inline QColor ok() {
  return QColor(0x2e, 0x7d, 0x32);
}
inline QColor warning() {
  return QColor(0xb2, 0x5f, 0x00);
}
inline QColor fault() {
  return QColor(0xc6, 0x28, 0x28);
}
inline QColor badgeText() {
  return QColor(0xff, 0xff, 0xff);
}

/// Style sheet of a QLabel badge in `colour`.
inline QString badgeStyle(const QColor& colour) {
  return QStringLiteral(
             "QLabel { background-color: %1; color: %2; border-radius: 3px; "
             "padding: 1px 6px; font-weight: bold; }")
      .arg(colour.name(), badgeText().name());
}

}  // namespace visnav::ui::status
