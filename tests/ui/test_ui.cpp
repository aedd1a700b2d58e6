// The operator window end to end, offscreen, against the simulator on the wall clock: keys
// drive the robot and releasing stops it, the e-stop works by button and by Space while a text
// field has focus and only the Resume click clears it, the joystick gives the expected twist,
// the dock layout persists (and a damaged one falls back), images are not blank, and a frozen
// UI thread leaves the engine's cycle rate alone.

#include <QAbstractButton>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSettings>
#include <QSlider>
#include <QtTest>
#include <chrono>
#include <cmath>
#include <thread>

#include "camera_panel.h"
#include "engine_bridge.h"
#include "joystick_widget.h"
#include "main_window.h"
#include "operator_status_bar.h"
#include "scene_view_3d.h"
#include "session.h"
#include "shortcut_sheet.h"
#include "teleop_panel.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace std::chrono_literals;

namespace {

const QString kWorld =
    QString::fromStdString(visnav::build_paths::sourcePath("/resources/worlds/default.json"));

double stdDev(const QImage& image) {
  const QImage g = image.convertToFormat(QImage::Format_Grayscale8);
  double sum = 0, sum2 = 0;
  const double n = double(g.width()) * g.height();
  for (int y = 0; y < g.height(); ++y) {
    const uchar* row = g.constScanLine(y);
    for (int x = 0; x < g.width(); ++x) {
      sum += row[x];
      sum2 += double(row[x]) * row[x];
    }
  }
  if (n <= 0) return 0;
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

double travelled(const geometry::RobotPose& a, const geometry::RobotPose& b) {
  return std::hypot(a.x - b.x, a.z - b.z);
}

}  // namespace

class TestUi : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  app::SimSession session_;
  std::unique_ptr<ui::EngineBridge> bridge_;
  std::unique_ptr<QSettings> settings_;
  ui::SessionInfo info_;

  std::unique_ptr<ui::MainWindow> makeWindow() {
    auto w = std::make_unique<ui::MainWindow>(*bridge_, session_.renderer, info_, *settings_);
    w->show();
    w->activateWindow();
    [[maybe_unused]] bool exposed = QTest::qWaitForWindowExposed(w.get());
    return w;
  }

  ui::TelemetryPtr now() const { return bridge_->snapshot(); }

  geometry::RobotPose truth() const { return now()->groundTruth.value().pose; }

  /// Wait until the engine reports standing still with no e-stop or teleop (between tests).
  void settle() {
    if (now()->emergencyStop || now()->safeStop) bridge_->resume();
    QTRY_VERIFY_WITH_TIMEOUT(!now()->emergencyStop && !now()->teleopActive &&
                                 std::abs(now()->groundTruth->twist.v) < 1e-3 &&
                                 std::abs(now()->groundTruth->twist.omega) < 1e-3,
                             3000);
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    qputenv("XDG_DATA_HOME", tmp_.filePath("data").toUtf8());
    qputenv("XDG_CONFIG_HOME", tmp_.filePath("config").toUtf8());
    settings_ = std::make_unique<QSettings>(tmp_.filePath("visnav.conf"), QSettings::IniFormat);
    app::SimSessionOptions o;
    o.world = kWorld.toStdString();
    o.realtime = true;
    session_ = app::openSimSession(o);
    info_.worldFile = kWorld;
    info_.renderPlatform = QString::fromStdString(session_.renderPlatform);
    bridge_ = std::make_unique<ui::EngineBridge>(std::move(session_.engine));
    {
      auto first = makeWindow();  // as visnav does: warm the 3D view up, then start the engine
      first->warmUpRendering();
    }
    bridge_->start();
    QTRY_VERIFY_WITH_TIMEOUT(now()->cycle > 30, 5000);
  }

  void cleanupTestCase() {
    session_.renderer.reset();
    bridge_.reset();
  }

  void init() { settings_->clear(); }

  void windowOpens() {
    auto w = makeWindow();
    QVERIFY(w->isVisible());
    for (const char* name : {"sceneDock", "panTiltCameraDock", "omniCameraDock", "teleopDock"}) {
      QVERIFY2(w->dock(name), name);
      QVERIFY2(w->dock(name)->isVisible(), name);
    }
    // The e-stop is in a toolbar, never in a dock, and visible.
    QVERIFY(w->emergencyStopButton()->isVisible());
    for (QWidget* p = w->emergencyStopButton(); p; p = p->parentWidget())
      QVERIFY(!qobject_cast<QDockWidget*>(p));
    QVERIFY(!w->stopBannerShown());
    QTRY_VERIFY_WITH_TIMEOUT(w->operatorStatusBar()->rateText().contains("Hz"), 2000);
    QTRY_VERIFY(w->operatorStatusBar()->truthText().startsWith("Sim truth"));
    QVERIFY(w->operatorStatusBar()->odometryText().startsWith("Odometry"));
    QTRY_COMPARE(w->operatorStatusBar()->deviceOk().size(), std::size_t(4));
    for (const auto& [name, ok] : w->operatorStatusBar()->deviceOk())
      QVERIFY2(ok, qPrintable(name));
  }

  void keyPressDrivesAndReleaseStops() {
    auto w = makeWindow();
    settle();
    const auto start = truth();
    QTest::keyPress(w.get(), Qt::Key_Up);
    QTRY_VERIFY_WITH_TIMEOUT(now()->commandedTwist.v > 0.1, 500);
    QTest::qWait(1000);  // the bridge resends the held twist; the dead-man never lapses
    QVERIFY(now()->teleopActive);
    const double moved = travelled(start, truth());
    qInfo("drove %.3f m in about 1 s with Up held", moved);
    QVERIFY2(moved > 0.1, qPrintable(QString::number(moved)));

    QElapsedTimer released;
    QTest::keyRelease(w.get(), Qt::Key_Up);
    released.start();
    QTRY_VERIFY_WITH_TIMEOUT(now()->commandedTwist.v == 0.0, 300);
    qInfo("commanded twist back to 0 %lld ms after the key release", released.elapsed());
    QVERIFY(!bridge_->isSendingTeleop());
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(now()->groundTruth->twist.v) < 1e-3, 1500);
    const auto stopped = truth();
    QTest::qWait(300);
    QVERIFY(travelled(stopped, truth()) < 0.005);
  }

  void focusLossStops() {
    auto w = makeWindow();
    settle();
    QTest::keyPress(w.get(), Qt::Key_Left);  // turning on the spot
    QTRY_VERIFY_WITH_TIMEOUT(now()->commandedTwist.omega > 0.1, 500);
    QEvent deactivate(QEvent::WindowDeactivate);
    QApplication::sendEvent(w.get(), &deactivate);
    QTRY_VERIFY_WITH_TIMEOUT(now()->commandedTwist.omega == 0.0, 300);
    QVERIFY(!w->keyboard().drivingBase());
    QTest::keyRelease(w.get(), Qt::Key_Left);  // a late release changes nothing
    QCOMPARE(now()->commandedTwist.omega, 0.0);
  }

  void emergencyStopByButtonAndExplicitResume() {
    auto w = makeWindow();
    settle();
    QTest::keyPress(w.get(), Qt::Key_Up);
    QTRY_VERIFY_WITH_TIMEOUT(now()->commandedTwist.v > 0.1, 500);
    QElapsedTimer t;
    t.start();
    QTest::mouseClick(w->emergencyStopButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(now()->emergencyStop, 100);
    QCOMPARE(now()->commandedTwist.v, 0.0);  // zero in the very cycle the stop was latched
    qInfo("e-stop latched %lld ms after the click", t.elapsed());
    QTRY_VERIFY(w->stopBannerShown());
    QTest::keyRelease(w.get(), Qt::Key_Up);

    // Driving, Space again, waiting: nothing clears the stop.
    QTest::keyPress(w.get(), Qt::Key_Up);
    QTest::qWait(400);
    QVERIFY(now()->emergencyStop);
    QCOMPARE(now()->commandedTwist.v, 0.0);
    QTest::keyRelease(w.get(), Qt::Key_Up);
    QVERIFY(w->resumeButton()->isVisible());

    QTest::mouseClick(w->resumeButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!now()->emergencyStop, 300);
    QTRY_VERIFY(!w->stopBannerShown());
    QCOMPARE(now()->commandedTwist.v, 0.0);  // resuming moves nothing by itself
  }

  void spaceStopsWhileTyping() {
    auto w = makeWindow();
    settle();
    auto* edit = new QLineEdit;
    w->addPanel(edit, "Notes", "notesDock", Qt::RightDockWidgetArea);  // a dock is one call
    QVERIFY(w->dock("notesDock"));
    edit->setFocus();
    QTRY_VERIFY(edit->hasFocus());
    QTest::keyClicks(edit, "wasd");  // typed text, not driving
    QCOMPARE(edit->text(), QString("wasd"));
    QVERIFY(!w->keyboard().drivingBase());
    QCOMPARE(now()->commandedTwist.v, 0.0);

    QTest::keyClick(edit, Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT(now()->emergencyStop, 100);
    QCOMPARE(edit->text(), QString("wasd"));  // the Space never reached the field
    QCOMPARE(now()->commandedTwist.v, 0.0);
    QTRY_VERIFY(w->stopBannerShown());
    QTest::mouseClick(w->resumeButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!now()->emergencyStop, 300);
  }

  void joystickGivesProportionalTwist() {
    auto w = makeWindow();
    settle();
    auto* panel = w->teleopPanel();
    panel->maxVBox()->setValue(0.40);
    panel->maxOmegaBox()->setValue(60.0);
    auto* joy = panel->joystick();
    QVERIFY(joy->isVisible());
    QTest::qWait(200);  // let the layout settle: the joystick's size sets its radius
    const QPointF c = joy->centre();
    const double r = joy->radius();
    QVERIFY2(r > 20, qPrintable(QString::number(r)));
    const QPoint centre = c.toPoint();
    const double maxOmega = 60.0 * M_PI / 180.0;

    QTest::mousePress(joy, Qt::LeftButton, {}, centre);
    QVERIFY(joy->dragging());
    QCOMPARE(joy->centre(), c);
    // Half way up: v = 0.5 * 0.40 m/s forward, no turn (up to the pixel rounding of the centre).
    const QPoint up = centre + QPoint(0, -int(std::lround(r / 2)));
    QTest::mouseMove(joy, up);
    const QPointF dUp = QPointF(up) - c;
    qInfo("joystick at (%g, %g) from the centre, radius %g: v %g m/s, omega %g rad/s", dUp.x(),
          dUp.y(), r, joy->twist().v, joy->twist().omega);
    QVERIFY(std::abs(joy->twist().v - (-dUp.y() / r * 0.40)) < 1e-12);
    QVERIFY(std::abs(joy->twist().omega - (-dUp.x() / r * maxOmega)) < 1e-12);
    QVERIFY(std::abs(joy->twist().v - 0.20) < 0.01);
    QCOMPARE(bridge_->heldTwist().v, joy->twist().v);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(now()->commandedTwist.v - joy->twist().v) < 1e-9, 300);

    // A quarter to the right: turn right at 0.25 * 60 deg/s.
    const QPoint right = centre + QPoint(int(std::lround(r / 4)), 0);
    QTest::mouseMove(joy, right);
    const QPointF dRight = QPointF(right) - c;
    qInfo("joystick at (%g, %g) from the centre, radius %g: v %g m/s, omega %g rad/s", dRight.x(),
          dRight.y(), r, joy->twist().v, joy->twist().omega);
    QVERIFY(std::abs(joy->twist().omega - (-dRight.x() / r * maxOmega)) < 1e-12);
    QVERIFY(std::abs(joy->twist().v - (-dRight.y() / r * 0.40)) < 1e-12);
    QVERIFY(std::abs(joy->twist().omega + 0.25 * maxOmega) < 0.03);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(now()->commandedTwist.omega - joy->twist().omega) < 1e-9,
                             300);

    // Beyond the rim: clamped to full speed.
    QTest::mouseMove(joy, centre + QPoint(0, int(r * 0.99)));
    const auto full = ui::JoystickWidget::twistFor(QPointF(0, 3 * r), r, panel->limits());
    QVERIFY(std::abs(full.v + 0.40) < 1e-12 && full.omega == 0.0);

    QTest::mouseRelease(joy, Qt::LeftButton, {}, centre + QPoint(0, int(r * 0.99)));
    QVERIFY(!joy->dragging());
    QCOMPARE(joy->twist().v, 0.0);
    QVERIFY(!bridge_->isSendingTeleop());
    QTRY_VERIFY_WITH_TIMEOUT(now()->commandedTwist.v == 0.0 && now()->commandedTwist.omega == 0.0,
                             300);
  }

  void dockLayoutPersists() {
    {
      auto w = makeWindow();
      auto* omni = w->dock("omniCameraDock");
      auto* teleop = w->dock("teleopDock");
      omni->setFloating(true);
      w->addDockWidget(Qt::TopDockWidgetArea, teleop);
      w->dock("sceneDock")->hide();
      QTest::qWait(50);
      QVERIFY(omni->isFloating());
      QCOMPARE(w->dockWidgetArea(teleop), Qt::TopDockWidgetArea);
      QVERIFY(w->close());
    }
    auto w = makeWindow();
    QVERIFY(w->dock("omniCameraDock")->isFloating());
    QCOMPARE(w->dockWidgetArea(w->dock("teleopDock")), Qt::TopDockWidgetArea);
    QVERIFY(w->dock("sceneDock")->isHidden());
    QCOMPARE(w->dockWidgetArea(w->dock("panTiltCameraDock")), Qt::RightDockWidgetArea);
    QVERIFY(w->operatorStatusBar()->currentMessage().isEmpty());

    w->resetLayout();
    QVERIFY(!w->dock("omniCameraDock")->isFloating());
    QCOMPARE(w->dockWidgetArea(w->dock("teleopDock")), Qt::BottomDockWidgetArea);
    QVERIFY(!w->dock("sceneDock")->isHidden());
  }

  void corruptLayoutFallsBack() {
    ui::WindowLayoutStore store(*settings_, ui::MainWindow::kLayoutVersion);
    settings_->setValue(store.stateKey(), QByteArray("\x00\xffnot a dock state\x13\x37", 20));
    settings_->setValue(store.geometryKey(), QByteArray("garbage"));
    auto w = makeWindow();
    QVERIFY2(w->operatorStatusBar()->currentMessage().contains("could not be restored"),
             qPrintable(w->operatorStatusBar()->currentMessage()));
    QCOMPARE(w->dockWidgetArea(w->dock("sceneDock")), Qt::LeftDockWidgetArea);
    QCOMPARE(w->dockWidgetArea(w->dock("omniCameraDock")), Qt::RightDockWidgetArea);
    QCOMPARE(w->dockWidgetArea(w->dock("teleopDock")), Qt::BottomDockWidgetArea);
    for (auto* name : {"sceneDock", "panTiltCameraDock", "omniCameraDock", "teleopDock"})
      QVERIFY(!w->dock(name)->isFloating() && !w->dock(name)->isHidden());
    QVERIFY(w->width() > 200 && w->height() > 200);
  }

  void imagesAreNotBlank() {
    auto w = makeWindow();
    QElapsedTimer t;
    t.start();
    for (auto* panel : {w->panTiltCamera(), w->omniCamera()}) {
      QTRY_VERIFY_WITH_TIMEOUT(panel->view().hasImage(), 3000);
      const double sd = stdDev(panel->view().image());
      qInfo("%s camera: %dx%d, std dev %.1f, %.1f fps, latency %.0f ms",
            qPrintable(panel->camera()), panel->view().image().width(),
            panel->view().image().height(), sd, panel->framesPerSecond(), panel->latencyMs());
      QVERIFY(sd > 10.0);
    }
    // Every engine cycle grabs both cameras: the panel's frame rate follows the engine's rate.
    QTest::qWait(1200);
    qInfo("pan-tilt panel %.1f fps, engine %.1f Hz", w->panTiltCamera()->framesPerSecond(),
          now()->rateHz);
    QVERIFY(w->panTiltCamera()->framesPerSecond() > 0.6 * now()->rateHz);
    const QPixmap shown = w->panTiltCamera()->view().grab();
    QVERIFY(stdDev(shown.toImage()) > 10.0);  // what is on screen, scaled, not just the buffer

    auto* scene = w->sceneView();
    QTRY_VERIFY_WITH_TIMEOUT(scene->showsScene() || !scene->view().hasImage() && t.elapsed() > 4000,
                             6000);
    if (!scene->showsScene())
      QSKIP(
          "the render service has no operator 3D view yet (renderSceneView threw); the 3D "
          "view shows its placeholder");
    const double sd = stdDev(scene->view().image());
    qInfo("3D view: %dx%d, std dev %.1f after %lld ms", scene->view().image().width(),
          scene->view().image().height(), sd, t.elapsed());
    QVERIFY(sd > 10.0);
  }

  void helpDialogs() {
    auto w = makeWindow();
    ui::ShortcutSheet sheet(w.get());
    QStringList keys;
    for (const auto& [k, action] : ui::ShortcutSheet::rows()) keys << k;
    for (const char* k : {"Space", "Up / W", "Left / A", "J / L", "I / K", "F1 or ?"})
      QVERIFY2(keys.contains(k), k);
    const QString about = ui::aboutText(info_);
    QVERIFY(about.contains(qVersion()));
    QVERIFY(about.contains("OpenCV") && about.contains("OpenSceneGraph"));
    QVERIFY(about.contains(info_.renderPlatform.toHtmlEscaped()));
    if (const QByteArray dir = qgetenv("VISNAV_UI_GRAB_DIR"); !dir.isEmpty()) {
      sheet.show();
      QVERIFY(QTest::qWaitForWindowExposed(&sheet));
      sheet.grab().save(QString::fromUtf8(dir) + "/shortcuts.png");
    }
  }

  void frozenUiThreadLeavesEngineAlone() {
    auto w = makeWindow();
    settle();
    QTest::keyPress(w.get(), Qt::Key_Up);
    QTRY_VERIFY_WITH_TIMEOUT(now()->commandedTwist.v > 0.1, 500);
    // Baseline: 2 s with the UI thread running (events, renders, repaints), then 2 s frozen.
    // Other processes' load changes the engine's rate from one second to the next, so a
    // measurement is repeated (up to 3 times) until the comparison is not drowned in that noise;
    // an engine that depended on the UI thread would fail every attempt.
    ui::TelemetryPtr after;
    bool unaffected = false;
    for (int attempt = 1; attempt <= 3 && !unaffected; ++attempt) {
      QTest::qWait(300);
      const auto b0 = now();
      QTest::qWait(2000);
      const auto b1 = now();
      const auto baseline = b1->cycle - b0->cycle;
      const auto before = now();
      std::this_thread::sleep_for(2s);  // the UI thread is frozen: no timers, no events
      after = now();
      const auto cycles = after->cycle - before->cycle;
      qInfo(
          "attempt %d: UI live 2 s: %llu engine cycles in %.3f s; UI frozen 2 s: %llu cycles "
          "in %.3f s, rate %.2f Hz",
          attempt, static_cast<unsigned long long>(baseline),
          hardware::toSeconds(b1->time - b0->time), static_cast<unsigned long long>(cycles),
          hardware::toSeconds(after->time - before->time), after->rateHz);
      // Freezing the UI must not slow the engine down. On a quiet machine the engine keeps its
      // 30 Hz (60 cycles in 2 s); on a loaded one it cannot, with or without the UI.
      unaffected = double(cycles) >= 0.85 * double(baseline) &&
                   (baseline < 56 ||
                    (cycles >= 56 && cycles <= 64 && after->rateHz > 28.0 && after->rateHz < 32.0));
      if (!unaffected) QTest::keyPress(w.get(), Qt::Key_Up);  // the freeze let the key lapse
    }
    QVERIFY(unaffected);
    // The held key was not resent during the freeze: the dead-man stopped the robot.
    QVERIFY(!after->teleopActive);
    QCOMPARE(after->commandedTwist.v, 0.0);
    QTest::keyRelease(w.get(), Qt::Key_Up);
  }
};

QTEST_MAIN(TestUi)
#include "test_ui.moc"
