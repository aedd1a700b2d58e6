#include "visnav/recording/recording.h"

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "json_format.h"

namespace visnav::recording {

namespace fs = std::filesystem;
using hardware::Time;

namespace {

template <class S>
void append(std::vector<S>& v, S s, const std::string& origin) {
  if (!v.empty() && s.t < v.back().t)
    throw RecordingError(origin + ": time " + std::to_string(s.t.count()) +
                         " ns is before the stream's previous line");
  v.push_back(std::move(s));
}

}  // namespace

std::shared_ptr<const Recording> Recording::open(const fs::path& folder) {
  auto r = std::shared_ptr<Recording>(new Recording);
  r->folder_ = folder;
  if (!fs::is_directory(folder)) throw RecordingError(folder.string() + ": no such folder");
  const auto manifestPath = folder / kManifestFile;
  {
    std::ifstream in(manifestPath);
    if (!in) throw RecordingError(manifestPath.string() + ": missing (not a VisNav recording?)");
    nlohmann::json j;
    try {
      in >> j;
    } catch (const std::exception& e) {
      throw RecordingError(manifestPath.string() + ": not JSON: " + e.what());
    }
    r->manifest_ = format::manifestFromJson(j, manifestPath.string());
  }
  for (const auto& c : r->manifest_.cameras) r->frames_[c.name];
  const auto indexPath = folder / kIndexFile;
  std::ifstream in(indexPath);
  if (!in) throw RecordingError(indexPath.string() + ": missing");
  std::string text;
  int lineNo = 0;
  bool first = true;
  while (std::getline(in, text)) {
    ++lineNo;
    const std::string origin = indexPath.string() + ":" + std::to_string(lineNo);
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (r->complete_) throw RecordingError(origin + ": a line after the \"end\" line");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const std::exception& e) {
      throw RecordingError(origin + ": not a JSON line: " + e.what());
    }
    const std::string type = format::text(j, "type", origin);
    const Time t = format::time(j, "t", origin);
    if (type == "odometry") {
      if (!r->manifest_.baseName) throw RecordingError(origin + ": odometry, but no base");
      append(r->odometry_, format::odometryFromJson(j, origin), origin);
    } else if (type == "pantilt") {
      if (!r->manifest_.panTiltName) throw RecordingError(origin + ": pan-tilt, but no pan-tilt");
      append(r->panTilt_, format::panTiltFromJson(j, origin), origin);
    } else if (type == "frame" || type == "dropped") {
      const auto camera = format::text(j, "camera", origin);
      const auto it = r->frames_.find(camera);
      if (it == r->frames_.end())
        throw RecordingError(origin + ": camera \"" + camera + "\" is not in the manifest");
      if (type == "dropped") {
        ++r->dropped_;
      } else {
        FrameSample f;
        f.t = t;
        f.stamp = format::time(j, "stamp", origin);
        f.sequence = static_cast<std::uint64_t>(format::integer(j, "sequence", origin));
        f.file = format::text(j, "file", origin);
        f.line = lineNo;
        if (f.file.find("..") != std::string::npos || fs::path(f.file).is_absolute())
          throw RecordingError(origin + ": " + f.file + ": outside the recording");
        if (!fs::is_regular_file(folder / f.file))
          throw RecordingError(origin + ": " + f.file + ": no such file");
        append(it->second, std::move(f), origin);
      }
    } else if (type == "twist") {
      append(r->twists_, format::twistFromJson(j, origin), origin);
    } else if (type == "rates") {
      append(r->rates_, format::ratesFromJson(j, origin), origin);
    } else if (type == "telemetry") {
      append(r->telemetry_, format::telemetryFromJson(j, origin), origin);
    } else if (type == "end") {
      r->complete_ = true;
      const auto dropped = static_cast<std::uint64_t>(format::integer(j, "dropped_frames", origin));
      if (dropped != r->dropped_)
        throw RecordingError(origin + ": the end line counts " + std::to_string(dropped) +
                             " dropped frames, the index holds " + std::to_string(r->dropped_));
    } else {
      throw RecordingError(origin + ": unknown line type \"" + type + "\"");
    }
    if (first || t < r->start_) r->start_ = t;
    if (first || t > r->end_) r->end_ = t;
    first = false;
  }
  if (first) throw RecordingError(indexPath.string() + ": empty (nothing was recorded)");
  return r;
}

const std::vector<FrameSample>& Recording::frames(const std::string& camera) const {
  static const std::vector<FrameSample> none;
  const auto it = frames_.find(camera);
  return it == frames_.end() ? none : it->second;
}

std::size_t Recording::frameCount() const {
  std::size_t n = 0;
  for (const auto& [name, v] : frames_) n += v.size();
  return n;
}

cv::Mat Recording::loadImage(const std::string& camera, const FrameSample& frame) const {
  const auto path = folder_ / frame.file;
  const std::string origin =
      path.string() + " (" + kIndexFile + ":" + std::to_string(frame.line) + ")";
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw RecordingError(origin + ": cannot decode the image");
  for (const auto& c : manifest_.cameras)
    if (c.name == camera) {
      const bool omni = c.kind == hardware::CameraKind::Omnidirectional;
      const int w = omni ? c.omni.size : c.intrinsics.width;
      const int h = omni ? c.omni.size : c.intrinsics.height;
      if (image.cols != w || image.rows != h)
        throw RecordingError(origin + ": image is " + std::to_string(image.cols) + "x" +
                             std::to_string(image.rows) + ", the manifest's camera " + camera +
                             " is " + std::to_string(w) + "x" + std::to_string(h));
    }
  return image;
}

}  // namespace visnav::recording
