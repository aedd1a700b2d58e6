// Images of the door set with an error, drawn (bench/door_dump.h).

#include "door_dump.h"

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "door_cameras.h"
#include "door_matching.h"
#include "visnav/vision/omni_perspective_view.h"

namespace visnav::bench {

namespace {

using door::kDeg;

/// The omni image's reconstructed views side by side (as the detector sees them), with the
/// labelled posts (green: visible, grey: excused) and the detections (red) drawn.
cv::Mat drawOmniViews(const cv::Mat& omni, const geometry::ParabolicOmniModel& model,
                      const navigation::OmniDoorDetector::Options& oo,
                      const DoorImageLabels& labels,
                      const std::vector<navigation::DoorDetection>& det) {
  std::vector<cv::Mat> tiles;
  for (int i = 0; i < oo.views; ++i) {
    vision::PerspectiveViewSpec spec;
    spec.azimuthDeg = 360.0 * i / oo.views;
    spec.horizontalOpeningDeg = oo.openingDeg;
    spec.size = oo.size;
    const vision::OmniPerspectiveView view(model, spec);
    cv::Mat tile = view.reconstruct(omni);
    const auto& k = view.intrinsics();
    const auto column = [&](double bearing) {
      const double a = std::remainder(bearing - spec.azimuthDeg * kDeg, 2 * std::numbers::pi);
      return std::abs(a) < 80 * kDeg ? int(std::lround(k.cx - k.fx * std::tan(a))) : -1000;
    };
    const auto post = [&](double b, const cv::Scalar& c, int y0, int y1) {
      const int u = column(b);
      if (u >= 0 && u < tile.cols) cv::line(tile, {u, y0}, {u, y1}, c, 1);
    };
    for (const auto& l : labels.doors) {
      const cv::Scalar c = l.visible ? cv::Scalar(0, 220, 0) : cv::Scalar(160, 160, 160);
      post(l.bearingLeft, c, 0, tile.rows / 3);
      post(l.bearingRight, c, 0, tile.rows / 3);
    }
    for (const auto& d : det)
      if (d.view == "omni " + std::to_string(int(std::lround(spec.azimuthDeg)))) {
        cv::rectangle(tile, cv::Point(int(d.uLeft), int(d.vTop)),
                      cv::Point(int(d.uRight), int(std::max(d.vBottomLeft, d.vBottomRight))),
                      cv::Scalar(0, 0, 255), 1);
      }
    cv::putText(tile, std::to_string(int(spec.azimuthDeg)), {4, 14}, cv::FONT_HERSHEY_PLAIN, 1,
                cv::Scalar(255, 255, 0));
    tiles.push_back(tile);
  }
  const int cols = 4, rows = (int(tiles.size()) + cols - 1) / cols;
  cv::Mat canvas(rows * oo.size.height, cols * oo.size.width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (std::size_t i = 0; i < tiles.size(); ++i)
    tiles[i].copyTo(canvas(cv::Rect(int(i % cols) * oo.size.width, int(i / cols) * oo.size.height,
                                    oo.size.width, oo.size.height)));
  return canvas;
}

}  // namespace

void dumpDoorImage(const std::filesystem::path& dir, const std::string& base, DoorCamera cam,
                   const cv::Mat& image, const geometry::ParabolicOmniModel& omniModel,
                   const navigation::OmniDoorDetector::Options& omniOptions,
                   const DoorImageLabels& labels,
                   const std::vector<navigation::DoorDetection>& det) {
  std::filesystem::create_directories(dir);
  cv::Mat canvas = image.clone();
  std::string text;
  for (const auto& d : det)
    text += std::string(matchDoors(labels, {d}).falsePositives ? "FP " : "D ") +
            std::to_string(int(std::lround(d.bearingLeft / kDeg))) + "/" +
            std::to_string(int(std::lround(d.bearingRight / kDeg))) + " " + d.view + " w " +
            std::to_string(d.width).substr(0, 4) + " r " + std::to_string(d.range).substr(0, 4) +
            "; ";
  for (const auto& l : labels.doors)
    text += std::string(l.visible ? "L " : "x ") +
            std::to_string(int(std::lround(l.bearingLeft / kDeg))) + "/" +
            std::to_string(int(std::lround(l.bearingRight / kDeg))) + " " + l.why + "; ";
  if (cam == DoorCamera::PanTilt)
    for (const auto& d : det)
      cv::rectangle(canvas, cv::Point(int(d.uLeft), int(d.vTop)),
                    cv::Point(int(d.uRight), int(std::max(d.vBottomLeft, d.vBottomRight))),
                    cv::Scalar(0, 0, 255), 2);
  else
    canvas = drawOmniViews(image, omniModel, omniOptions, labels, det);
  cv::imwrite((dir / (base + ".png")).string(), canvas);
  std::ofstream((dir / (base + ".txt")).string()) << text << "\n";
}

}  // namespace visnav::bench
