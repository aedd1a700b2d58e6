#pragma once
// Recordings the opencv-camera tests replay: frames whose grey level encodes their index, a
// calibration file for them, and the plugin settings JSON (built here, outside Q_OBJECT files).

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>

namespace fixture {

inline constexpr int kW = 160, kH = 120;

/// The grey level of frame i (distinct after MJPEG compression).
inline int level(int i) {
  return 20 + 12 * i;
}

inline cv::Mat frame(int i) {
  return cv::Mat(kH, kW, CV_8UC3, cv::Scalar::all(level(i)));
}

/// Index of the frame an image shows (nearest level).
inline int indexOf(const cv::Mat& image) {
  const double g = cv::mean(image)[0];
  return static_cast<int>(std::lround((g - 20.0) / 12.0));
}

inline std::filesystem::path writeCalibration(const std::filesystem::path& dir, int w = kW,
                                              int h = kH) {
  const auto file = dir / "camera.yaml";
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  fs << "image_width" << w << "image_height" << h;
  fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << 150, 0, 79.5, 0, 150, 59.5, 0, 0, 1);
  fs << "distortion_coefficients" << cv::Mat::zeros(1, 5, CV_64F);
  return file;
}

/// n frames; with `times` a timestamps.txt listing them (seconds), otherwise name order only.
inline void writeFolder(const std::filesystem::path& dir, int n,
                        const std::vector<double>& times = {}) {
  std::filesystem::create_directories(dir);
  std::ofstream list;
  if (!times.empty()) list.open(dir / "timestamps.txt");
  if (!times.empty()) list << "# seconds file\n";
  for (int i = 0; i < n; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "img%03d.png", i);
    cv::imwrite((dir / name).string(), frame(i));
    if (!times.empty()) list << times[i] << " " << name << "\n";
  }
}

inline bool writeVideo(const std::filesystem::path& file, int n, double fps) {
  cv::VideoWriter w(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, {kW, kH});
  if (!w.isOpened()) return false;
  for (int i = 0; i < n; ++i) w << frame(i);
  return true;
}

inline std::string settings(const std::filesystem::path& source,
                            const std::filesystem::path& calibration,
                            nlohmann::json extra = nlohmann::json::object()) {
  nlohmann::json s = extra;
  s["source"] = source.string();
  if (!calibration.empty()) s["calibration"] = calibration.string();
  return s.dump();
}

}  // namespace fixture
