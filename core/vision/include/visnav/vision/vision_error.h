#pragma once
// Typed exceptions of core/vision. Messages name the file / field / image and what is wrong.

#include <stdexcept>
#include <string>

namespace visnav::vision {

/// Base of every error core/vision throws.
class VisionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An image of the wrong size, type or an empty image was handed to a vision step.
class ImageError : public VisionError {
 public:
  using VisionError::VisionError;
};

/// A calibration file that cannot be used: unreadable, a field missing, a matrix of the wrong
/// size, a non-finite value or an unsupported distortion model.
class CalibrationError : public VisionError {
 public:
  CalibrationError(std::string file, std::string field, const std::string& what)
      : VisionError(file + ": " + (field.empty() ? std::string() : "field '" + field + "': ") +
                    what),
        file_(std::move(file)),
        field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  std::string field_;
};

}  // namespace visnav::vision
