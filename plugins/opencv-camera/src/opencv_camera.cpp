#include "opencv_camera.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace visnav::cvcam {

cv::Mat toBgr8(const cv::Mat& image, int width, int height, const std::string& origin) {
  if (image.cols != width || image.rows != height)
    throw std::runtime_error(origin + ": image is " + std::to_string(image.cols) + "x" +
                             std::to_string(image.rows) + ", the camera's calibration says " +
                             std::to_string(width) + "x" + std::to_string(height));
  cv::Mat bgr;
  if (image.depth() != CV_8U) {
    if (image.depth() != CV_16U)
      throw std::runtime_error(origin + ": unsupported pixel depth (expected 8 or 16 bits)");
    image.convertTo(bgr, CV_8U, 1.0 / 257.0);
  } else {
    bgr = image;
  }
  switch (bgr.channels()) {
    case 1:
      cv::cvtColor(bgr, bgr, cv::COLOR_GRAY2BGR);
      break;
    case 3:
      break;
    case 4:
      cv::cvtColor(bgr, bgr, cv::COLOR_BGRA2BGR);
      break;
    default:
      throw std::runtime_error(origin + ": unsupported channel count " +
                               std::to_string(bgr.channels()));
  }
  return bgr.data == image.data ? bgr.clone() : bgr;
}

int CameraBase::expectedWidth() const {
  return settings_.kind == hardware::CameraKind::Omnidirectional && !settings_.mirror.centre
             ? settings_.mirror.model.size
             : settings_.width;
}
int CameraBase::expectedHeight() const {
  return settings_.kind == hardware::CameraKind::Omnidirectional && !settings_.mirror.centre
             ? settings_.mirror.model.size
             : settings_.height;
}

cv::Mat CameraBase::centredOnMirror(const cv::Mat& bgr) const {
  return settings_.kind == hardware::CameraKind::Omnidirectional ? settings_.mirror.centred(bgr)
                                                                 : bgr;
}

// --- RecordedCamera ---------------------------------------------------------------------------

RecordedCamera::RecordedCamera(CameraSettings settings, std::unique_ptr<FrameSource> source)
    : CameraBase(std::move(settings)), source_(std::move(source)) {
  current_ = readChecked();
  if (!current_) throw std::runtime_error(settings_.source + ": the recording holds no image");
  recordingStart_ = current_->seconds;
  next_ = readChecked();
}

std::optional<TimedImage> RecordedCamera::readChecked() {
  auto t = source_->read();
  if (!t && settings_.loop) {
    // Start again, continuing the time line one mean frame interval after the last image.
    loopOffset_ += lastSeconds_ - recordingStart_ + 1.0 / settings_.fps;
    source_->rewind();
    t = source_->read();
  }
  if (!t) return std::nullopt;
  t->image = centredOnMirror(toBgr8(t->image, expectedWidth(), expectedHeight(), t->origin));
  t->seconds += loopOffset_;
  lastSeconds_ = t->seconds - loopOffset_;
  return t;
}

hardware::Frame RecordedCamera::grab(hardware::Time t) {
  if (!start_) start_ = t;
  // 1 us slack: recording times in decimal seconds rarely land exactly on the clock's nanoseconds.
  const double elapsed = hardware::toSeconds(t - *start_) + 1e-6;
  while (next_ && next_->seconds - recordingStart_ <= elapsed) {
    current_ = std::move(next_);
    ++sequence_;
    next_ = readChecked();
  }
  const double age = elapsed - (current_->seconds - recordingStart_);
  if (!next_ && age * 1000.0 > settings_.staleMs)
    throw std::runtime_error("camera " + settings_.name + ": end of the recording " +
                             settings_.source);
  hardware::Frame f;
  f.image = current_->image;
  f.stamp = *start_ + hardware::fromSeconds(current_->seconds - recordingStart_);
  f.sequence = sequence_;
  return f;
}

// --- LiveCamera --------------------------------------------------------------------------------

LiveCamera::LiveCamera(CameraSettings settings)
    : CameraBase(std::move(settings)), capture_(std::make_unique<cv::VideoCapture>()) {
  const bool opened = settings_.deviceIndex >= 0
                          ? capture_->open(settings_.deviceIndex, cv::CAP_V4L2)
                          : capture_->open(settings_.source, cv::CAP_V4L2);
  if (!opened)
    throw std::runtime_error("camera " + settings_.name + ": cannot open " + settings_.source);
  capture_->set(cv::CAP_PROP_FRAME_WIDTH, expectedWidth());
  capture_->set(cv::CAP_PROP_FRAME_HEIGHT, expectedHeight());
  capture_->set(cv::CAP_PROP_FPS, settings_.fps);
  const int w = static_cast<int>(capture_->get(cv::CAP_PROP_FRAME_WIDTH));
  const int h = static_cast<int>(capture_->get(cv::CAP_PROP_FRAME_HEIGHT));
  if (w != expectedWidth() || h != expectedHeight())
    throw std::runtime_error("camera " + settings_.name + ": " + settings_.source + " delivers " +
                             std::to_string(w) + "x" + std::to_string(h) +
                             ", the calibration is for " + std::to_string(expectedWidth()) + "x" +
                             std::to_string(expectedHeight()));
  thread_ = std::thread([this] { captureLoop(); });
}

LiveCamera::~LiveCamera() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void LiveCamera::captureLoop() {
  cv::Mat image;
  while (!stop_) {
    if (!capture_->read(image) || image.empty()) {
      std::lock_guard lock(mutex_);
      error_ = "camera " + settings_.name + ": " + settings_.source + " stopped delivering images";
      return;
    }
    cv::Mat bgr;
    try {
      bgr = centredOnMirror(toBgr8(image, expectedWidth(), expectedHeight(), settings_.source));
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      error_ = std::string("camera ") + settings_.name + ": " + e.what();
      return;
    }
    std::lock_guard lock(mutex_);
    latest_ = bgr;
    latestAt_ = std::chrono::steady_clock::now();
    ++sequence_;
  }
}

hardware::Frame LiveCamera::grab(hardware::Time t) {
  std::lock_guard lock(mutex_);
  if (!error_.empty()) throw std::runtime_error(error_);
  const auto now = std::chrono::steady_clock::now();
  if (latest_.empty() ||
      now - latestAt_ > std::chrono::duration<double, std::milli>(settings_.staleMs))
    throw std::runtime_error("camera " + settings_.name + ": no image from " + settings_.source +
                             " for " + std::to_string(static_cast<int>(settings_.staleMs)) + " ms");
  hardware::Frame f;
  f.image = latest_;
  f.stamp = t - std::chrono::duration_cast<hardware::Duration>(now - latestAt_);
  f.sequence = sequence_;
  return f;
}

}  // namespace visnav::cvcam
