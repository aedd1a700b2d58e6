#pragma once
// The about box: versions of VisNav, Qt, OpenCV and the renderer (OpenSceneGraph lives in the
// sim-osg plugin; the UI does not link it and shows the render platform it reported), and the
// files of this session (world, database, plugin).

#include <QString>

class QWidget;

namespace visnav::ui {

struct SessionInfo {
  QString worldFile;
  QString databasePath;
  QString pluginFile;
  QString renderPlatform;  ///< RenderBackend::platform(), empty without a renderer
  bool simulated = true;
};

/// The about text (HTML), also for tests.
QString aboutText(const SessionInfo& info);
void showAboutDialog(QWidget* parent, const SessionInfo& info);

}  // namespace visnav::ui
