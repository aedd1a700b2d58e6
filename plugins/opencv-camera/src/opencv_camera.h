#pragma once
// The Camera devices of the opencv-camera plugin:
//  - LiveCamera: a USB/V4L2 camera; a capture thread keeps the newest image and its arrival
//    time, grab(t) hands it out stamped with its acquisition time on the engine's clock;
//  - RecordedCamera: a video file or image folder replayed against the engine's clock: the
//    first grab fixes the start, later grabs get the newest image whose recording time has come.
// Both fail (throw, so the engine's device guard stops the robot) when no new image has come for
// settings.stale_ms, and name the device and the source in the message.

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <thread>

#include "camera_settings.h"
#include "frame_source.h"
#include "visnav/hardware/devices.h"

namespace cv {
class VideoCapture;
}

namespace visnav::cvcam {

/// BGR8 of the expected size, or std::runtime_error naming `origin` and what is wrong.
cv::Mat toBgr8(const cv::Mat& image, int width, int height, const std::string& origin);

class CameraBase : public hardware::Camera {
 public:
  explicit CameraBase(CameraSettings settings) : settings_(std::move(settings)) {}
  std::string name() const override { return settings_.name; }
  hardware::CameraKind kind() const override { return settings_.kind; }
  geometry::CameraIntrinsics intrinsics() const override { return settings_.intrinsics; }
  geometry::ParabolicOmniModel omniModel() const override { return settings_.mirror.model; }

 protected:
  /// The image size the source must deliver: the calibration's, mirror.size (omni), or
  /// width x height for an omni camera with mirror.centre.
  int expectedWidth() const;
  int expectedHeight() const;
  /// The image the model expects: with mirror.centre, the mirror.size square centred on the
  /// disc (to the nearest pixel; black where it leaves the camera image); else `bgr` itself.
  cv::Mat centredOnMirror(const cv::Mat& bgr) const;
  CameraSettings settings_;
};

class RecordedCamera final : public CameraBase {
 public:
  RecordedCamera(CameraSettings settings, std::unique_ptr<FrameSource> source);
  hardware::Frame grab(hardware::Time t) override;

 private:
  std::optional<TimedImage> readChecked();
  std::unique_ptr<FrameSource> source_;
  std::optional<hardware::Time> start_;  ///< engine time of the first grab
  double recordingStart_ = 0, loopOffset_ = 0, lastSeconds_ = 0;
  std::optional<TimedImage> current_, next_;
  std::uint64_t sequence_ = 0;
};

class LiveCamera final : public CameraBase {
 public:
  /// Opens the device; throws std::runtime_error naming it when that fails.
  explicit LiveCamera(CameraSettings settings);
  ~LiveCamera() override;
  hardware::Frame grab(hardware::Time t) override;

 private:
  void captureLoop();
  std::unique_ptr<cv::VideoCapture> capture_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  cv::Mat latest_;
  std::chrono::steady_clock::time_point latestAt_{};
  std::uint64_t sequence_ = 0;
  std::string error_;
};

}  // namespace visnav::cvcam
