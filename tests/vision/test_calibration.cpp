// Calibration files: OpenCV's calibration output (YAML, XML) and ROS camera_info YAML, and
// the bad-input cases (missing fields, wrong matrix sizes, non-finite values) naming the field.

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <opencv2/core.hpp>

#include "visnav/vision/calibration_file.h"
#include "visnav/vision/vision_error.h"

using namespace visnav;

namespace {

/// What ROS's camera_calibration writes (camera_info_manager format): no %YAML directive.
const char* kRosYaml = R"(image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [523.5, 0, 318.25, 0, 524.75, 241.5, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.21, 0.05, 0.001, -0.002, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [500.1, 0, 318.4, 0, 0, 502.2, 240.3, 0, 0, 0, 1, 0]
)";

void writeText(const QString& path, const std::string& text) {
  std::ofstream(path.toStdString()) << text;
}

/// OpenCV's calibration sample output, written by cv::FileStorage itself.
void writeOpenCv(const QString& path, cv::Mat K, cv::Mat D, bool withWidth = true) {
  cv::FileStorage fs(path.toStdString(), cv::FileStorage::WRITE);
  fs << "calibration_time"
     << "Thu Jan  1 00:00:00 2025";
  fs << "nr_of_frames" << 12;
  if (withWidth) fs << "image_width" << 640;
  fs << "image_height" << 480;
  fs << "flags" << 0;
  if (!K.empty()) fs << "camera_matrix" << K;
  fs << "distortion_coefficients" << D;
  fs << "avg_reprojection_error" << 0.31;
}

cv::Mat goodK() {
  return (cv::Mat_<double>(3, 3) << 530, 0, 320.5, 0, 531, 239.5, 0, 0, 1);
}
cv::Mat goodD() {
  return (cv::Mat_<double>(5, 1) << -0.2, 0.04, 0.0, 0.001, 0.0);
}

}  // namespace

class CalibrationTests : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString path(const char* name) { return dir_.filePath(name); }

  void expectError(const QString& file, const char* field, const char* what = "") {
    try {
      vision::loadCameraCalibration(file.toStdString());
      QFAIL(qPrintable("accepted " + file));
    } catch (const vision::CalibrationError& e) {
      const QString msg = e.what();
      QVERIFY2(msg.contains(QFileInfo(file).fileName()), qPrintable(msg));
      QVERIFY2(msg.contains(field) && msg.contains(what), qPrintable(msg));
      QCOMPARE(QString::fromStdString(e.field()), QString(field));
    }
  }

 private slots:
  void rosCameraInfo() {
    writeText(path("ros.yaml"), kRosYaml);
    const auto c = vision::loadCameraCalibration(path("ros.yaml").toStdString());
    QCOMPARE(QString::fromStdString(c.format), QString("ros-yaml"));
    QCOMPARE(QString::fromStdString(c.cameraName), QString("narrow_stereo"));
    QCOMPARE(c.intrinsics.width, 640);
    QCOMPARE(c.intrinsics.fx, 523.5);
    QCOMPARE(c.intrinsics.fy, 524.75);
    QCOMPARE(c.intrinsics.cx, 318.25);
    QCOMPARE(c.intrinsics.cy, 241.5);
    QCOMPARE(c.intrinsics.distortion[0], -0.21);
    QCOMPARE(c.intrinsics.distortion[3], -0.002);
    // With a YAML 1.1 directive and a document marker, as some tools write it.
    writeText(path("ros11.yaml"), std::string("%YAML 1.1\n---\n") + kRosYaml);
    QCOMPARE(vision::loadCameraCalibration(path("ros11.yaml").toStdString()).intrinsics.fx, 523.5);
  }

  void openCvYamlAndXml() {
    for (const char* name : {"cal.yml", "cal.xml"}) {
      writeOpenCv(path(name), goodK(), goodD());
      const auto c = vision::loadCameraCalibration(path(name).toStdString());
      QCOMPARE(QString::fromStdString(c.format),
               QString(QByteArray(name).endsWith("xml") ? "opencv-xml" : "opencv-yaml"));
      QCOMPARE(c.intrinsics.height, 480);
      QCOMPARE(c.intrinsics.fx, 530.0);
      QCOMPARE(c.intrinsics.cy, 239.5);
      QCOMPARE(c.intrinsics.distortion[1], 0.04);
    }
    // 8 coefficients (rational model) with zero extras are accepted; non-zero extras are not.
    cv::Mat d8 = cv::Mat::zeros(8, 1, CV_64F);
    d8.at<double>(0) = -0.1;
    writeOpenCv(path("d8.yml"), goodK(), d8);
    QCOMPARE(vision::loadCameraCalibration(path("d8.yml").toStdString()).intrinsics.distortion[0],
             -0.1);
    d8.at<double>(6) = 0.01;
    writeOpenCv(path("d8bad.yml"), goodK(), d8);
    expectError(path("d8bad.yml"), "distortion_coefficients", "non-zero");
  }

  void badFilesNameTheField() {
    writeOpenCv(path("nok.yml"), cv::Mat(), goodD());
    expectError(path("nok.yml"), "camera_matrix", "missing");
    writeOpenCv(path("nowidth.yml"), goodK(), goodD(), false);
    expectError(path("nowidth.yml"), "image_width", "missing");
    writeOpenCv(path("k23.yml"), cv::Mat::eye(2, 3, CV_64F), goodD());
    expectError(path("k23.yml"), "camera_matrix", "3x3");
    cv::Mat kNan = goodK();
    kNan.at<double>(0, 2) = std::numeric_limits<double>::quiet_NaN();
    writeOpenCv(path("knan.xml"), kNan, goodD());
    expectError(path("knan.xml"), "camera_matrix", "non-finite");
    writeOpenCv(path("d3.yml"), goodK(), (cv::Mat_<double>(3, 1) << 0.1, 0, 0));
    expectError(path("d3.yml"), "distortion_coefficients", "3 coefficients");

    std::string ros = kRosYaml;
    auto replaced = [&](const std::string& from, const std::string& to) {
      std::string s = ros;
      s.replace(s.find(from), from.size(), to);
      return s;
    };
    writeText(path("ros_rows.yaml"), replaced("data: [523.5, 0, 318.25, 0, 524.75, 241.5, 0, 0, 1]",
                                              "data: [523.5, 0, 318.25, 0, 524.75, 241.5]"));
    expectError(path("ros_rows.yaml"), "camera_matrix", "does not match");
    writeText(path("ros_nan.yaml"), replaced("data: [-0.21,", "data: [.nan,"));
    expectError(path("ros_nan.yaml"), "distortion_coefficients", "non-finite");
    writeText(path("ros_model.yaml"), replaced("plumb_bob", "equidistant"));
    expectError(path("ros_model.yaml"), "distortion_model", "equidistant");
    writeText(path("ros_nodist.yaml"), replaced("distortion_coefficients:", "distortion_coeffs:"));
    expectError(path("ros_nodist.yaml"), "distortion_coefficients", "missing");
    writeText(path("ros_h.yaml"), replaced("image_height: 480", "image_height: -4"));
    expectError(path("ros_h.yaml"), "image_height", "positive");

    // A document whose first line is indented is refused before OpenCV's YAML reader sees it
    // (that reader never returns on some of them: tests/fuzz/regressions/calibration/
    // yaml-indented-first-line-hang.yml); comments and directives before it do not count.
    std::string indented = "# a comment\n%YAML:1.0\n";
    for (std::size_t at = 0, end; at < ros.size(); at = end + 1) {
      end = std::min(ros.find('\n', at), ros.size());
      indented += "  " + ros.substr(at, end - at) + "\n";
    }
    writeText(path("indented.yaml"), indented);
    expectError(path("indented.yaml"), "", "indented");
    writeText(path("hang.yaml"), " -x\n<  -\nA");
    expectError(path("hang.yaml"), "", "column 0");
    // Only the YAML that calibration files use reaches OpenCV's reader; the refusal names the
    // line (yaml-flow-anchor-hang.yml: "[&" made OpenCV 4.6 loop forever).
    const std::vector<std::pair<std::string, std::string>> subset = {
        {"----A\n[&--A\n", "line 1: expected \"key: value\""},
        {"image_width: 640\ncamera_matrix: &m [1, 2]\n", "line 2: '&' in a value"},
        {"image_width: 640\n   rows: 3\n", "line 2: indented deeper"},
        {"a:\n    b: 1\n  c: 2\n", "line 3: the indentation matches no enclosing level"},
        {"data: [1, 2,\n  3, 4\n", "line 1 is never closed"},
        {"data: [1, {a: 2}]\n", "line 1: '{' in a list"},
        {"a: 1\n\tb: 2\n", "line 2: a tab in the indentation"},
    };
    for (const auto& [text, what] : subset) {
      writeText(path("subset.yaml"), text);
      expectError(path("subset.yaml"), "", what.c_str());
    }
    writeText(path("commented.yaml"), "# a comment\n\n" + ros);
    QCOMPARE(vision::loadCameraCalibration(path("commented.yaml").toStdString()).intrinsics.fx,
             523.5);

    writeText(path("garbage.yaml"), "camera_matrix: [1, 2\n  : : :\n");
    try {
      vision::loadCameraCalibration(path("garbage.yaml").toStdString());
      QFAIL("garbage accepted");
    } catch (const vision::CalibrationError& e) {
      QVERIFY2(QString(e.what()).contains("garbage.yaml"), e.what());
    }
    try {
      vision::loadCameraCalibration(path("absent.yaml").toStdString());
      QFAIL("absent file accepted");
    } catch (const vision::CalibrationError& e) {
      QVERIFY2(QString(e.what()).contains("absent.yaml") && QString(e.what()).contains("opened"),
               e.what());
    }
  }
};

QObject* makeCalibrationTests() {
  return new CalibrationTests;
}

#include "test_calibration.moc"
