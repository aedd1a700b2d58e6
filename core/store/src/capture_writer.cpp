// CaptureWriter: the writer thread, its bounded queue and the never-blocking submit().

#include "visnav/store/capture_writer.h"

#include <sqlite3.h>

namespace visnav::store {
namespace {

/// Commits should not pay for checkpoints: the writer checkpoints itself between captures.
Database prepared(Database db) {
  db.exec("PRAGMA wal_autocheckpoint = 0");
  return db;
}

}  // namespace

CaptureWriter::CaptureWriter(Database db, std::size_t queueCapacity)
    : db_(prepared(std::move(db))),
      path_(db_.path()),
      capacity_(queueCapacity == 0 ? 1 : queueCapacity),
      thread_([this] { run(); }) {}

void CaptureWriter::checkpoint() {
  // PASSIVE: copies what no reader still needs and never waits for, or blocks, anyone.
  sqlite3_wal_checkpoint_v2(db_.handle(), nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr, nullptr);
}

CaptureWriter::~CaptureWriter() {
  stop();
}

std::future<CaptureResult> CaptureWriter::submit(WaypointCapture capture) {
  std::promise<CaptureResult> promise;
  auto future = promise.get_future();
  CaptureResult refusal;
  {
    std::lock_guard lock(mutex_);
    if (!stopping_ && queue_.size() < capacity_) {
      queue_.push_back({std::move(capture), std::move(promise), Clock::now()});
      wake_.notify_one();
      return future;
    }
    refusal.status = stopping_ ? CaptureStatus::WriterStopped : CaptureStatus::QueueFull;
  }
  refusal.error =
      refusal.status == CaptureStatus::QueueFull
          ? "the waypoint was not saved: " + std::to_string(capacity_) +
                " captures are still waiting to be written to " + path_.string() +
                " (the disk is slow); capture it again in a moment"
          : "the waypoint was not saved: the writer of " + path_.string() + " has stopped";
  promise.set_value(std::move(refusal));
  return future;
}

std::size_t CaptureWriter::queued() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

void CaptureWriter::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void CaptureWriter::run() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping and drained
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    const double queuedMs =
        std::chrono::duration<double, std::milli>(Clock::now() - job.submitted).count();
    CaptureResult result = commitWaypoint(db_, std::move(job.capture), lastNodeId_);
    result.queuedMs = queuedMs;
    // A refused capture leaves no node: the next edge "from the previous capture" starts at the
    // last waypoint that was saved, as a refusal by submit() (queue full) does.
    if (result.ok()) lastNodeId_ = result.nodeId;
    job.promise.set_value(std::move(result));
    bool idle = false;
    {
      std::lock_guard lock(mutex_);
      idle = queue_.empty();
    }
    if (idle || ++commitsSinceCheckpoint_ >= kCheckpointEvery) {
      checkpoint();
      commitsSinceCheckpoint_ = 0;
    }
  }
}

}  // namespace visnav::store
