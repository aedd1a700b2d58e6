#pragma once
// The Recorder (issue 9, docs/recording.md): writes a run to a folder — camera frames as
// lossless PNG with their acquisition times, odometry, pan-tilt states, the commands sent to the
// actuators and one telemetry line per controller step — on its own writer thread. Every
// record call only queues (thread-safe, never waits for the disk). Frames wait in a bounded
// queue; when it is full a frame is dropped, counted, and a "dropped" line says so in the index.
//
//   auto rec = std::make_shared<Recorder>("runs/corridor", manifest);  // refuses a non-empty one
//   base = recordTo(base, rec);  // recording_devices.h: every call is recorded
//   ...
//   rec->close();  // drains the queue, writes the "end" line

#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "visnav/hardware/frame.h"
#include "visnav/recording/recording_types.h"

namespace visnav::recording {

struct RecorderOptions {
  std::size_t frameQueue = 64;  ///< frames waiting for the writer; beyond this they are dropped
};

struct RecorderStatus {
  std::uint64_t bytes = 0;  ///< written to disk so far (PNG files, index, manifest)
  std::uint64_t framesWritten = 0, framesDropped = 0, lines = 0;
  std::size_t queuedFrames = 0;
  std::string error;  ///< the writer's first error (disk full, ...); recording stops then
};

class Recorder {
 public:
  /// Creates `folder` and writes the manifest (its startedUtc is filled in). Throws
  /// RecordingError when the folder exists and is not empty, or cannot be created.
  Recorder(std::filesystem::path folder, RecordingManifest manifest, RecorderOptions options = {});
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// `t` is the clock time of the device call. A frame equal to the camera's last one (same
  /// stamp and sequence) is indexed again without writing its image a second time.
  void frame(const std::string& camera, const hardware::Frame& f, hardware::Time t);
  void odometry(const hardware::Odometry& o, hardware::Time t);
  void panTilt(const hardware::PanTiltState& s, hardware::Time t);
  void twistCommand(const geometry::Twist2D& cmd, hardware::Time t);
  void ratesCommand(double pan, double tilt, hardware::Time t);
  void telemetry(const TelemetryLine& line);

  /// Write what is queued, the "end" line, and stop the writer. Later records are ignored.
  void close();
  RecorderStatus status() const;
  const std::filesystem::path& folder() const { return folder_; }

 private:
  struct Item;
  void push(Item item);
  void writerLoop();
  void write(Item& item);
  void writeLine(const std::string& line);

  std::filesystem::path folder_;
  RecorderOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Item> queue_;
  std::size_t queuedFrames_ = 0;
  bool closing_ = false, closed_ = false;
  std::atomic<std::uint64_t> bytes_{0}, framesWritten_{0}, framesDropped_{0}, lines_{0};
  std::string error_;
  hardware::Time lastTime_{0};
  // writer thread only
  struct CameraFolder;
  std::map<std::string, std::unique_ptr<CameraFolder>> cameras_;
  std::unique_ptr<std::ofstream> index_;
  std::thread writer_;
};

}  // namespace visnav::recording
