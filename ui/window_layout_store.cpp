#include "window_layout_store.h"

#include <QMainWindow>
#include <QSettings>

namespace visnav::ui {

WindowLayoutStore::WindowLayoutStore(QSettings& settings, int version)
    : settings_(settings), version_(version) {}

QString WindowLayoutStore::geometryKey() const {
  return QStringLiteral("window/v%1/geometry").arg(version_);
}
QString WindowLayoutStore::stateKey() const {
  return QStringLiteral("window/v%1/state").arg(version_);
}

WindowLayoutStore::Restored WindowLayoutStore::restore(QMainWindow& window) const {
  const QVariant geometry = settings_.value(geometryKey());
  const QVariant state = settings_.value(stateKey());
  if (!geometry.isValid() && !state.isValid()) return Restored::NothingSaved;
  bool ok = true;
  if (geometry.isValid()) ok = window.restoreGeometry(geometry.toByteArray()) && ok;
  if (state.isValid()) ok = window.restoreState(state.toByteArray(), version_) && ok;
  return ok ? Restored::Yes : Restored::Corrupt;
}

void WindowLayoutStore::save(const QMainWindow& window) {
  settings_.setValue(geometryKey(), window.saveGeometry());
  settings_.setValue(stateKey(), window.saveState(version_));
  settings_.sync();
}

void WindowLayoutStore::clear() {
  settings_.remove(geometryKey());
  settings_.remove(stateKey());
}

}  // namespace visnav::ui
