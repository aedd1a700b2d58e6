#pragma once
// The writer thread of teach mode: it owns its own connection and commits each WaypointCapture
// as one short transaction, so the engine thread never waits for disk or PNG encoding.
//
//   CaptureWriter writer(Database::open(path));
//   auto pending = writer.submit(std::move(capture));  // returns at once
//   ...                                                  // each cycle:
//   if (pending.wait_for(0s) == std::future_status::ready) use(pending.get());
//
// submit() only moves the capture into a bounded queue under a mutex. When the queue is full
// (the disk is slower than the teaching) it does NOT block: the future is ready at once with
// CaptureStatus::QueueFull and the operator is told to capture again. The writer encodes raw
// images to PNG, checks the capture, then writes node + views + features + edge in one
// BEGIN IMMEDIATE ... COMMIT; any failure rolls all of it back and the result says why
// (disk full, read-only, ...). The destructor commits what is queued, then joins the thread.
//
// The writer's connection does not checkpoint inside a commit (wal_autocheckpoint = 0); it runs a
// PASSIVE checkpoint when its queue is empty (or every kCheckpointEvery commits), so a commit
// costs its own WAL append and fsync only.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <future>
#include <mutex>
#include <thread>

#include "visnav/store/database.h"
#include "visnav/store/waypoint_capture.h"

namespace visnav::store {

class CaptureWriter {
 public:
  static constexpr std::size_t kDefaultQueueCapacity = 8;

  /// Takes over `db` (its own connection: open one for the writer, the UI keeps another).
  explicit CaptureWriter(Database db, std::size_t queueCapacity = kDefaultQueueCapacity);
  ~CaptureWriter();
  CaptureWriter(const CaptureWriter&) = delete;
  CaptureWriter& operator=(const CaptureWriter&) = delete;

  /// Queue a capture; never waits for disk (see above). The future resolves once the waypoint
  /// is committed (or refused, with nothing written).
  std::future<CaptureResult> submit(WaypointCapture capture);
  /// Captures waiting for the writer (not counting the one being written).
  std::size_t queued() const;
  /// Commit what is queued, then end the thread; later submits give WriterStopped.
  void stop();
  const std::filesystem::path& databasePath() const { return path_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Job {
    WaypointCapture capture;
    std::promise<CaptureResult> promise;
    Clock::time_point submitted;
  };
  /// Commits between two checkpoints when the queue never runs empty.
  static constexpr int kCheckpointEvery = 8;
  void run();
  void checkpoint();

  Database db_;
  std::filesystem::path path_;
  const std::size_t capacity_;
  std::int64_t lastNodeId_ = 0;     ///< writer thread only: node of the last committed capture
  int commitsSinceCheckpoint_ = 0;  ///< writer thread only
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> queue_;
  bool stopping_ = false;
  std::thread thread_;  ///< last: started when everything else exists
};

/// The same commit on the calling thread (tests, tools, batch import of a recorded tour).
/// `previousNode` replaces EdgeFromPrevious::kPreviousCapture. The connection must not be in a
/// transaction. Never throws: errors are results.
CaptureResult commitWaypoint(Database& db, WaypointCapture capture, std::int64_t previousNode = 0);

}  // namespace visnav::store
