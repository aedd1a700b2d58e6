// The perception panel and overlays offscreen, against an engine on the wall clock with the
// perception tasks and two fake cameras (a static textured pan-tilt image, an omni image that
// expands over time so the frontal view has flow): each overlay toggles what is drawn (and off
// again gives the same pixels as before: negative control), toggles and settings persist in
// QSettings, settings apply live to the engine's perception, and perception runs only while the
// GUI needs it.

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QSettings>
#include <QSpinBox>
#include <QtTest>
#include <opencv2/imgproc.hpp>

#include "camera_panel.h"
#include "engine_bridge.h"
#include "image_view.h"
#include "perception_control.h"
#include "perception_overlays.h"
#include "perception_panel.h"
#include "perception_settings_page.h"
#include "perception_task.h"

using namespace visnav;
using hardware::Time;

namespace {

cv::Mat texture(cv::Size size, int seed) {
  cv::RNG rng(seed);
  cv::Mat noise(size / 4, CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::Mat big, out;
  cv::resize(noise, big, size, 0, 0, cv::INTER_CUBIC);
  cv::GaussianBlur(big, big, {0, 0}, 1.5);
  cv::cvtColor(big, out, cv::COLOR_GRAY2BGR);
  return out;
}

class StillBase final : public hardware::MobileBase {
 public:
  std::string name() const override { return "base"; }
  void setTwist(const geometry::Twist2D&, Time) override {}
  hardware::Odometry readOdometry(Time t) override { return {t, {}, {}, false}; }
  hardware::BaseLimits limits() const override { return {}; }
};

/// Static image, or (expanding) the image scaled by 1 + 0.15 t about its centre.
class FakeCamera final : public hardware::Camera {
 public:
  FakeCamera(std::string name, hardware::CameraKind kind, cv::Mat image, bool expanding)
      : name_(std::move(name)), kind_(kind), image_(std::move(image)), expanding_(expanding) {}
  std::string name() const override { return name_; }
  hardware::CameraKind kind() const override { return kind_; }
  geometry::CameraIntrinsics intrinsics() const override { return {}; }
  geometry::ParabolicOmniModel omniModel() const override { return {}; }
  hardware::Frame grab(Time t) override {
    ++n_;
    if (!expanding_) return {image_, t, n_};
    const double s = 1.0 + 0.15 * std::fmod(hardware::toSeconds(t), 4.0);
    const cv::Point2f c(0.5f * float(image_.cols - 1), 0.5f * float(image_.rows - 1));
    cv::Mat out;
    cv::warpAffine(image_, out, cv::getRotationMatrix2D(c, 0.0, s), image_.size());
    return {out, t, n_};
  }

 private:
  std::string name_;
  hardware::CameraKind kind_;
  cv::Mat image_;
  bool expanding_;
  std::uint64_t n_ = 0;
};

/// Pixels (of the grabbed widget) that differ between two images.
int differing(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return a.width() * a.height();
  const QImage x = a.convertToFormat(QImage::Format_RGB32),
               y = b.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int r = 0; r < x.height(); ++r) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
    const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
    for (int c = 0; c < x.width(); ++c) n += p[c] != q[c];
  }
  return n;
}

}  // namespace

class TestPerceptionUi : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  std::unique_ptr<QSettings> settings_;
  std::shared_ptr<app::PerceptionControl> control_;
  std::unique_ptr<ui::EngineBridge> bridge_;

  std::shared_ptr<const vision::PerceptionFrame> latest() const {
    return ui::perceptionOf(bridge_->snapshot());
  }

  struct Host {
    QWidget window;
    ui::CameraPanel* camera;
    ui::PerceptionPanel* panel;
  };
  std::unique_ptr<Host> makeHost() {
    auto h = std::make_unique<Host>();
    h->camera = new ui::CameraPanel("pantilt", {}, &h->window);
    h->panel = new ui::PerceptionPanel(control_, *settings_, h->camera, &h->window);
    auto* layout = new QHBoxLayout(&h->window);
    layout->addWidget(h->camera);
    layout->addWidget(h->panel, 2);
    h->window.resize(1400, 500);
    connect(bridge_.get(), &ui::EngineBridge::telemetryUpdated, h->camera,
            &ui::CameraPanel::showTelemetry);
    connect(bridge_.get(), &ui::EngineBridge::telemetryUpdated, h->panel,
            &ui::PerceptionPanel::showTelemetry);
    h->window.show();
    [[maybe_unused]] bool exposed = QTest::qWaitForWindowExposed(&h->window);
    return h;
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    settings_ = std::make_unique<QSettings>(tmp_.filePath("visnav.conf"), QSettings::IniFormat);
    engine::DeviceSet d;
    d.base = std::make_shared<StillBase>();
    d.cameras.push_back(std::make_shared<FakeCamera>("pantilt", hardware::CameraKind::Perspective,
                                                     texture({640, 480}, 1), false));
    d.cameras.push_back(std::make_shared<FakeCamera>("omni", hardware::CameraKind::Omnidirectional,
                                                     texture({640, 640}, 2), true));
    const auto config = app::perceptionConfigFor(d);
    engine::EngineConfig cfg;
    cfg.realtimePriority = false;
    auto eng = std::make_unique<engine::Engine>(cfg, std::make_shared<hardware::WallClock>(),
                                                std::move(d));
    control_ = std::make_shared<app::PerceptionControl>();
    app::addPerceptionTasks(*eng, config, control_);
    bridge_ = std::make_unique<ui::EngineBridge>(std::move(eng));
    bridge_->setPerception(control_);
    bridge_->start();
  }

  void cleanupTestCase() { bridge_.reset(); }

  void init() { settings_->clear(); }

  void overlaysToggleAndPersist() {
    auto h = makeHost();
    auto& panel = *h->panel;
    QVERIFY(control_->needed());  // the panel is shown
    QTRY_VERIFY_WITH_TIMEOUT(latest() && latest()->features &&
                                 latest()->features->features.size() > 100 && latest()->motion &&
                                 latest()->motion->frontalFlow.vectors.size() > 20,
                             8000);
    QTRY_VERIFY(h->camera->view().hasImage() && panel.frontalView().hasImage());
    QTest::qWait(100);
    // Freeze what is shown, so only the toggles change the pixels.
    disconnect(bridge_.get(), nullptr, h->camera, nullptr);
    disconnect(bridge_.get(), nullptr, &panel, nullptr);
    QTRY_VERIFY(ui::perceptionOf(bridge_->latest()));
    auto grabCam = [&] { return h->camera->view().grab().toImage(); };
    auto grabFrontal = [&] { return panel.frontalView().grab().toImage(); };
    QAction* all[] = {panel.keypointsAction(), panel.matchesAction(), panel.flowAction(),
                      panel.ttcGridAction()};
    for (auto* a : all) a->setChecked(false);
    const QImage camBase = grabCam(), frontalBase = grabFrontal();

    panel.keypointsAction()->setChecked(true);
    const int keypointPixels = differing(grabCam(), camBase);
    QVERIFY2(keypointPixels > 2000, qPrintable(QString::number(keypointPixels)));
    QCOMPARE(differing(grabFrontal(), frontalBase), 0);  // keypoints are on the pan-tilt image
    panel.keypointsAction()->setChecked(false);

    panel.flowAction()->setChecked(true);
    const int flowPixels = differing(grabFrontal(), frontalBase);
    QVERIFY2(flowPixels > 100, qPrintable(QString::number(flowPixels)));
    panel.flowAction()->setChecked(false);

    panel.ttcGridAction()->setChecked(true);
    const int gridPixels = differing(grabFrontal(), frontalBase);
    QVERIFY2(gridPixels > flowPixels, qPrintable(QString::number(gridPixels)));

    panel.matchesAction()->setChecked(true);  // no reference view yet: nothing to draw
    QCOMPARE(differing(grabCam(), camBase), 0);

    for (auto* a : all) a->setChecked(false);
    QCOMPARE(differing(grabCam(), camBase), 0);  // negative control: off = as before
    QCOMPARE(differing(grabFrontal(), frontalBase), 0);

    panel.ttcGridAction()->setChecked(true);
    QCOMPARE(settings_->value("perception/v1/overlay/ttcGrid").toBool(), true);
    QCOMPARE(settings_->value("perception/v1/overlay/keypoints").toBool(), false);
    h.reset();
    auto again = makeHost();  // a new window reads the saved toggles
    QVERIFY(again->panel->ttcGridAction()->isChecked());
    QVERIFY(!again->panel->keypointsAction()->isChecked());
    QVERIFY(!again->panel->flowAction()->isChecked());
  }

  void settingsPersistAndApplyLive() {
    auto h = makeHost();
    QTRY_VERIFY_WITH_TIMEOUT(latest() && latest()->features, 8000);
    QVERIFY(latest()->features->features.kind == vision::ExtractorKind::Sift);  // control
    auto* page = h->panel->settingsPage();
    page->extractorBox()->setCurrentIndex(page->extractorBox()->findData("orb"));
    page->featuresBox()->setValue(300);
    page->colsBox()->setValue(8);
    page->rowsBox()->setValue(4);
    QCOMPARE(settings_->value("perception/v1/extractor").toString(), QString("orb"));
    QCOMPARE(settings_->value("perception/v1/maxFeatures").toInt(), 300);
    QVERIFY(control_->settings().extractor == vision::ExtractorKind::Orb);
    QCOMPARE(control_->settings().ttcCols, 8);
    // Applied by the running engine within a couple of feature periods (500 ms each).
    QTRY_VERIFY_WITH_TIMEOUT(latest() && latest()->features &&
                                 latest()->features->features.kind == vision::ExtractorKind::Orb,
                             5000);
    QVERIFY(latest()->features->features.size() <= 300);
    QTRY_VERIFY_WITH_TIMEOUT(
        latest()->motion && latest()->motion->ttc.cols == 8 && latest()->motion->ttc.rows == 4,
        3000);
    QTRY_VERIFY(h->panel->readout().contains("ORB"));

    // The reference view: matches appear and are drawn.
    h->panel->referenceAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(latest()->features && latest()->features->reference &&
                                 latest()->features->matches.size() > 100,
                             5000);
    QTRY_VERIFY(h->panel->readout().contains("matches"));

    // Saved: a new page shows them; the defaults come back for an unusable value.
    ui::PerceptionSettingsPage fresh(*settings_);
    QVERIFY(fresh.value().extractor == vision::ExtractorKind::Orb);
    QCOMPARE(fresh.value().maxFeatures, 300);
    QCOMPARE(fresh.value().ttcRows, 4);
    settings_->setValue("perception/v1/ttcCols", 500);
    QCOMPARE(ui::PerceptionSettingsPage::load(*settings_).ttcCols, 10);
    control_->setSettings({});  // back to SIFT for the other cases
  }

  void perceptionOnlyWhileNeeded() {
    auto h = makeHost();
    QTRY_VERIFY_WITH_TIMEOUT(latest(), 5000);
    for (auto* a : {h->panel->keypointsAction(), h->panel->matchesAction(), h->panel->flowAction()})
      a->setChecked(false);
    h->panel->hide();
    QVERIFY(!h->panel->perceptionRequired());
    QVERIFY(!control_->needed());
    QTRY_VERIFY_WITH_TIMEOUT(!latest(), 2000);      // the engine stopped perceiving
    h->panel->keypointsAction()->setChecked(true);  // an overlay on the shown pan-tilt image
    QVERIFY(control_->needed());
    QTRY_VERIFY_WITH_TIMEOUT(latest(), 3000);
  }
};

QTEST_MAIN(TestPerceptionUi)
#include "test_perception_ui.moc"
