#include "visnav/recording/recorder.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <variant>

#include "json_format.h"

namespace visnav::recording {

namespace fs = std::filesystem;

struct Recorder::Item {
  nlohmann::json line;  ///< a small record; for a frame its index line without "file"
  std::string camera;   ///< set for a frame
  hardware::Frame frame;
};

struct Recorder::CameraFolder {
  fs::path dir;
  std::ofstream timestamps;  ///< the opencv-camera image-folder list (docs/hardware.md)
  std::uint64_t files = 0;
  std::optional<std::pair<hardware::Time, std::uint64_t>> last;  ///< stamp, sequence
  std::string lastFile;
};

namespace {

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

bool validCameraName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (char c : name)
    if (c == '/' || c == '\\' || c == '\0') return false;
  return true;
}

}  // namespace

Recorder::Recorder(fs::path folder, RecordingManifest manifest, RecorderOptions options)
    : folder_(std::move(folder)), options_(options) {
  std::error_code ec;
  if (fs::exists(folder_, ec)) {
    if (!fs::is_directory(folder_, ec))
      throw RecordingError(folder_.string() + ": exists and is not a folder");
    if (!fs::is_empty(folder_, ec))
      throw RecordingError(folder_.string() +
                           ": the folder is not empty; record into a new or empty folder");
  }
  for (const auto& c : manifest.cameras)
    if (!validCameraName(c.name))
      throw RecordingError(folder_.string() + ": camera name \"" + c.name +
                           "\" cannot be a folder name");
  fs::create_directories(folder_ / "cameras", ec);
  if (ec) throw RecordingError(folder_.string() + ": cannot create the folder: " + ec.message());
  manifest.startedUtc = utcNow();
  for (const auto& c : manifest.cameras) {
    auto cf = std::make_unique<CameraFolder>();
    cf->dir = folder_ / "cameras" / c.name;
    fs::create_directories(cf->dir, ec);
    if (ec) throw RecordingError(cf->dir.string() + ": cannot create: " + ec.message());
    cf->timestamps.open(cf->dir / "timestamps.txt");
    const std::string header = "# <acquisition time, s> <file> (opencv-camera image folder)\n";
    cf->timestamps << header;
    bytes_ += header.size();
    cameras_[c.name] = std::move(cf);
  }
  const std::string text = format::toJson(manifest).dump(2) + "\n";
  {
    std::ofstream out(folder_ / kManifestFile);
    out << text;
    if (!out) throw RecordingError((folder_ / kManifestFile).string() + ": cannot write");
  }
  bytes_ += text.size();
  index_ = std::make_unique<std::ofstream>(folder_ / kIndexFile);
  if (!*index_) throw RecordingError((folder_ / kIndexFile).string() + ": cannot create");
  writer_ = std::thread([this] { writerLoop(); });
}

Recorder::~Recorder() {
  close();
}

void Recorder::push(Item item) {
  std::lock_guard lock(mutex_);
  if (closing_ || !error_.empty()) return;
  const hardware::Time t(item.line.value("t", std::int64_t{0}));
  if (t > lastTime_) lastTime_ = t;
  if (!item.camera.empty()) {
    if (queuedFrames_ >= options_.frameQueue) {
      // The disk is behind: drop this frame and say so in the index (the engine never waits).
      ++framesDropped_;
      item.line["type"] = "dropped";
      item.camera.clear();
      item.frame = {};
    } else {
      ++queuedFrames_;
    }
  }
  queue_.push_back(std::move(item));
  wake_.notify_one();
}

void Recorder::frame(const std::string& camera, const hardware::Frame& f, hardware::Time t) {
  Item item;
  item.line = {{"type", "frame"},
               {"camera", camera},
               {"t", t.count()},
               {"stamp", f.stamp.count()},
               {"sequence", f.sequence}};
  item.camera = camera;
  item.frame = f;  // shares the pixels; frames are never modified after the device
  push(std::move(item));
}

void Recorder::odometry(const hardware::Odometry& o, hardware::Time t) {
  push({format::toJson(OdometrySample{t, o}), {}, {}});
}
void Recorder::panTilt(const hardware::PanTiltState& s, hardware::Time t) {
  push({format::toJson(PanTiltSample{t, s}), {}, {}});
}
void Recorder::twistCommand(const geometry::Twist2D& cmd, hardware::Time t) {
  push({format::toJson(TwistCommand{t, cmd}), {}, {}});
}
void Recorder::ratesCommand(double pan, double tilt, hardware::Time t) {
  push({format::toJson(RatesCommand{t, pan, tilt}), {}, {}});
}
void Recorder::telemetry(const TelemetryLine& line) {
  push({format::toJson(line), {}, {}});
}

void Recorder::close() {
  {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    closed_ = true;
    closing_ = true;
    wake_.notify_one();
  }
  if (writer_.joinable()) writer_.join();
  std::lock_guard lock(mutex_);
  if (error_.empty() && index_) {
    const nlohmann::json end{{"type", "end"},
                             {"t", lastTime_.count()},
                             {"frames", framesWritten_.load()},
                             {"dropped_frames", framesDropped_.load()}};
    try {
      writeLine(end.dump());
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  if (index_) index_->close();
  for (auto& [name, c] : cameras_) c->timestamps.close();
}

RecorderStatus Recorder::status() const {
  std::lock_guard lock(mutex_);
  return {bytes_.load(), framesWritten_.load(), framesDropped_.load(),
          lines_.load(), queuedFrames_,         error_};
}

void Recorder::writeLine(const std::string& line) {
  *index_ << line << '\n';
  bytes_ += line.size() + 1;
  ++lines_;
  if (!*index_)
    throw RecordingError((folder_ / kIndexFile).string() + ": write failed (disk full?)");
}

void Recorder::writerLoop() {
  for (;;) {
    Item item;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing and drained
      item = std::move(queue_.front());
      queue_.pop_front();
    }
    try {
      write(item);
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      if (error_.empty()) error_ = e.what();
    }
    std::lock_guard lock(mutex_);
    if (!item.camera.empty()) --queuedFrames_;
    if (!error_.empty()) {  // stop recording: the folder holds what was written before
      queue_.clear();
      queuedFrames_ = 0;
      closing_ = true;
      return;
    }
  }
}

void Recorder::write(Item& item) {
  if (!item.camera.empty()) {
    const auto it = cameras_.find(item.camera);
    if (it == cameras_.end())
      throw RecordingError(folder_.string() + ": camera \"" + item.camera +
                           "\" is not in the manifest");
    auto& c = *it->second;
    const std::pair<hardware::Time, std::uint64_t> id{item.frame.stamp, item.frame.sequence};
    if (!c.last || *c.last != id) {
      char name[32];
      std::snprintf(name, sizeof name, "%08llu.png", static_cast<unsigned long long>(c.files++));
      std::vector<std::uint8_t> png;
      // Lossless, so replay hands the controllers the very pixels they saw (compression 1: fast).
      if (!cv::imencode(".png", item.frame.image, png, {cv::IMWRITE_PNG_COMPRESSION, 1}))
        throw RecordingError(item.camera + ": cannot encode a frame as PNG");
      const auto path = c.dir / name;
      std::ofstream out(path, std::ios::binary);
      out.write(reinterpret_cast<const char*>(png.data()),
                static_cast<std::streamsize>(png.size()));
      if (!out) throw RecordingError(path.string() + ": write failed (disk full?)");
      bytes_ += png.size();
      char stamp[64];
      std::snprintf(stamp, sizeof stamp, "%.9f %s\n", hardware::toSeconds(item.frame.stamp), name);
      c.timestamps << stamp;
      bytes_ += std::char_traits<char>::length(stamp);
      c.last = id;
      c.lastFile = std::string("cameras/") + item.camera + "/" + name;
      ++framesWritten_;
    }
    item.line["file"] = c.lastFile;
  }
  writeLine(item.line.dump());
}

}  // namespace visnav::recording
