#include "about_dialog.h"

#include <QMessageBox>
#include <QtGlobal>
#include <opencv2/core/version.hpp>

namespace visnav::ui {

QString aboutText(const SessionInfo& info) {
  auto row = [](const QString& k, const QString& v) {
    return QStringLiteral("<tr><td><b>%1</b>&nbsp;&nbsp;</td><td>%2</td></tr>")
        .arg(k, v.toHtmlEscaped());
  };
  QString html = QStringLiteral("<h3>VisNav %1</h3>").arg(VISNAV_VERSION);
  html += QObject::tr(
      "<p>Teach a mobile robot by demonstration, then run its missions on vision "
      "alone.</p>");
  html += "<table>";
  html += row(QObject::tr("Qt"), QObject::tr("%1 (built with %2)").arg(qVersion(), QT_VERSION_STR));
  html += row(QObject::tr("OpenCV"), QStringLiteral(CV_VERSION));
  html +=
      row(QObject::tr("OpenSceneGraph"),
          info.renderPlatform.isEmpty()
              ? QObject::tr("not in use (no render service)")
              : QObject::tr("in the sim-osg plugin, rendering with %1").arg(info.renderPlatform));
  html += row(QObject::tr("Hardware"), info.simulated ? QObject::tr("simulator (sim-osg plugin)")
                                                      : QObject::tr("real robot"));
  if (!info.pluginFile.isEmpty()) html += row(QObject::tr("Plugin"), info.pluginFile);
  if (!info.worldFile.isEmpty()) html += row(QObject::tr("World"), info.worldFile);
  if (!info.databasePath.isEmpty()) html += row(QObject::tr("Database"), info.databasePath);
  html += "</table>";
  return html;
}

void showAboutDialog(QWidget* parent, const SessionInfo& info) {
  QMessageBox box(parent);
  box.setWindowTitle(QObject::tr("About VisNav"));
  box.setTextFormat(Qt::RichText);
  box.setText(aboutText(info));
  box.setIconPixmap(QIcon(":/icons/visnav.svg").pixmap(64, 64));
  box.exec();
}

}  // namespace visnav::ui
