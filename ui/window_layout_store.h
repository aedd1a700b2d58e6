#pragma once
// Saves and restores the operator window's geometry and dock layout in QSettings under
// versioned keys ("window/v<N>/geometry", "window/v<N>/state", saveState(N)). Bump the layout
// version when panels change so an old layout is ignored rather than half-applied.

#include <QString>

class QMainWindow;
class QSettings;

namespace visnav::ui {

class WindowLayoutStore {
 public:
  enum class Restored { Yes, NothingSaved, Corrupt };

  WindowLayoutStore(QSettings& settings, int version);

  /// Restore geometry and dock state. Corrupt: something was saved but Qt refused it (the
  /// window may be partly changed; the caller applies the default layout).
  Restored restore(QMainWindow& window) const;
  void save(const QMainWindow& window);
  void clear();
  QString geometryKey() const;
  QString stateKey() const;
  int version() const { return version_; }

 private:
  QSettings& settings_;
  int version_;
};

}  // namespace visnav::ui
