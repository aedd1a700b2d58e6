#include "visnav/vision/calibration_file.h"

#include "calibration_yaml_subset.h"

#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>
#include <vector>

#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {

/// Largest image size or matrix dimension a calibration file may give.
constexpr int kMaxDimension = 1 << 20;

struct Reader {
  std::string file;
  cv::FileStorage fs;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw CalibrationError(file, field, what);
  }

  cv::FileNode require(const std::string& field) const {
    const cv::FileNode n = fs[field];
    if (n.empty() || n.isNone()) fail(field, "missing");
    return n;
  }

  int positiveInt(const std::string& field) const {
    const cv::FileNode n = require(field);
    if (!n.isInt() && !n.isReal()) fail(field, "not a number");
    const double v = n.real();
    if (!std::isfinite(v) || v < 1 || v > kMaxDimension || v != std::floor(v))
      fail(field, "must be a positive integer up to " + std::to_string(kMaxDimension));
    return int(v);
  }

  /// rows / cols of a matrix node: a whole number in [0, kMaxDimension] (found by fuzzing:
  /// int(1e308) was undefined behaviour).
  int dimension(const cv::FileNode& n, const std::string& field, const char* what) const {
    if (!n.isInt() && !n.isReal()) fail(field, std::string("'") + what + "' is not a number");
    const double v = n.real();
    if (!std::isfinite(v) || v < 0 || v > kMaxDimension || v != std::floor(v))
      fail(field, std::string("'") + what + "' must be a whole number up to " +
                      std::to_string(kMaxDimension));
    return int(v);
  }

  /// A matrix node: OpenCV's !!opencv-matrix or ROS's {rows, cols, data}. Returns row-major data.
  std::vector<double> matrix(const std::string& field, int& rows, int& cols) const {
    const cv::FileNode n = require(field);
    std::vector<double> data;
    if (n.isMap()) {
      const cv::FileNode r = n["rows"], c = n["cols"], d = n["data"];
      if (r.empty() || c.empty()) fail(field, "needs 'rows' and 'cols'");
      if (d.empty()) fail(field, "needs 'data'");
      rows = dimension(r, field, "rows");
      cols = dimension(c, field, "cols");
      if (d.isSeq()) {
        for (auto it = d.begin(); it != d.end(); ++it) {
          const cv::FileNode e = *it;
          if (!e.isInt() && !e.isReal()) fail(field, "'data' holds a non-number");
          data.push_back(e.real());
        }
      } else if (!n["dt"].empty()) {
        cv::Mat m;  // OpenCV may hand a typed matrix whose data is not a plain sequence
        try {
          n >> m;
          m.convertTo(m, CV_64F);
        } catch (const cv::Exception& e) {  // found by fuzzing: data count != rows x cols
          fail(field, "'data' does not fit 'rows', 'cols' and 'dt': " + e.err);
        }
        data.assign(m.begin<double>(), m.end<double>());
      } else {
        fail(field, "'data' is not a list");
      }
    } else if (n.isSeq()) {  // a bare list: take it as a row vector
      rows = 1;
      for (auto it = n.begin(); it != n.end(); ++it) data.push_back((*it).real());
      cols = int(data.size());
    } else {
      fail(field, "not a matrix (need rows, cols, data)");
    }
    if (rows < 0 || cols < 0 || std::size_t(rows) * std::size_t(cols) != data.size())
      fail(field, "rows x cols = " + std::to_string(rows) + "x" + std::to_string(cols) +
                      " does not match " + std::to_string(data.size()) + " data values");
    for (double v : data)
      if (!std::isfinite(v)) fail(field, "non-finite value");
    return data;
  }
};

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CalibrationError(file.string(), "", "cannot be opened");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// cv::FileStorage wants YAML 1.0 with a "%YAML:1.0" line; ROS files have none, or "%YAML 1.x".
std::string asOpenCvYaml(std::string text) {
  if (text.rfind("%YAML", 0) == 0) text = text.substr(std::min(text.find('\n'), text.size()));
  return "%YAML:1.0\n" + text;
}

}  // namespace

CameraCalibration loadCameraCalibration(const std::filesystem::path& file) {
  const std::string text = readText(file);
  Reader r{file.string(), {}};
  // Found by fuzzing: OpenCV 4.6's XML reader reads through a null pointer on some inputs with
  // NUL bytes. A YAML or XML calibration file is text: refuse them before parsing.
  if (text.find('\0') != std::string::npos)
    throw CalibrationError(r.file, "", "contains NUL bytes: not a YAML/XML text file");
  CameraCalibration out;
  const auto first = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  const bool xml = first != std::string::npos && text[first] == '<';
  // Found by fuzzing: OpenCV 4.6's XML reader dereferences a null pointer on a truncated
  // document ("<?xml version="). An OpenCV XML calibration is one <opencv_storage> element.
  if (xml && (text.find("<opencv_storage>") == std::string::npos ||
              text.find("</opencv_storage>") == std::string::npos))
    throw CalibrationError(r.file, "",
                           "not an OpenCV XML storage: no <opencv_storage> ... </opencv_storage>");
  // Found by fuzzing: OpenCV 4.6's YAML reader never returns on some documents (an indented
  // first line, "[&" after a "----" line). Only the YAML calibration files use gets to it.
  if (!xml)
    if (const auto problem = detail::checkCalibrationYaml(text))
      throw CalibrationError(r.file, "", "not a calibration YAML file: " + *problem);
  try {
    if (xml)
      r.fs.open(text,
                cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_XML);
    else
      r.fs.open(asOpenCvYaml(text),
                cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw CalibrationError(r.file, "", std::string("not a readable YAML/XML file: ") + e.err);
  } catch (const std::exception& e) {  // fuzzing: OpenCV's reader can throw std::length_error
    throw CalibrationError(r.file, "", std::string("not a readable YAML/XML file: ") + e.what());
  }
  if (!r.fs.isOpened()) throw CalibrationError(r.file, "", "not a readable YAML/XML file");
  // Found by fuzzing: a document whose top level is a list or a scalar made fs["..."] throw
  // cv::Exception (isMap() assertion).
  if (!r.fs.root().isMap())
    throw CalibrationError(r.file, "", "the top level is not a map of fields");

  const cv::FileNode model = r.fs["distortion_model"];
  const bool ros =
      !model.empty() || !r.fs["camera_name"].empty() || !r.fs["projection_matrix"].empty();
  out.format = xml ? "opencv-xml" : (ros ? "ros-yaml" : "opencv-yaml");
  if (!r.fs["camera_name"].empty() && r.fs["camera_name"].isString())
    out.cameraName = r.fs["camera_name"].string();

  auto& k = out.intrinsics;
  k.width = r.positiveInt("image_width");
  k.height = r.positiveInt("image_height");

  int rows = 0, cols = 0;
  const auto K = r.matrix("camera_matrix", rows, cols);
  if (rows != 3 || cols != 3)
    r.fail("camera_matrix", "must be 3x3, is " + std::to_string(rows) + "x" + std::to_string(cols));
  if (!(K[0] > 0) || !(K[4] > 0)) r.fail("camera_matrix", "focal lengths fx, fy must be positive");
  if (K[3] != 0 || K[6] != 0 || K[7] != 0 || K[8] != 1)
    r.fail("camera_matrix", "not a camera matrix (last row must be 0 0 1, K[1][0] = 0)");
  if (std::abs(K[1]) > 1e-9 * K[0]) r.fail("camera_matrix", "skew (K[0][1] != 0) is not supported");
  k.fx = K[0];
  k.cx = K[2];
  k.fy = K[4];
  k.cy = K[5];

  if (ros) {
    if (model.empty()) r.fail("distortion_model", "missing");
    const std::string m = model.isString() ? model.string() : std::string();
    if (m != "plumb_bob" && m != "rational_polynomial" && !m.empty())
      r.fail("distortion_model", "'" + m + "' not supported (plumb_bob, rational_polynomial)");
  }
  const auto D = r.matrix("distortion_coefficients", rows, cols);
  if (!(rows == 1 || cols == 1) && !D.empty())
    r.fail("distortion_coefficients", "must be a row or column vector");
  const std::size_t n = D.size();
  if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
    r.fail("distortion_coefficients",
           "has " + std::to_string(n) + " coefficients (need 4, 5, 8, 12 or 14)");
  for (std::size_t i = 5; i < n; ++i)
    if (D[i] != 0)
      r.fail("distortion_coefficients", "coefficient " + std::to_string(i) +
                                            " is non-zero: only k1 k2 p1 p2 k3 are supported");
  for (std::size_t i = 0; i < std::min<std::size_t>(n, 5); ++i) k.distortion[i] = D[i];
  return out;
}

}  // namespace visnav::vision
