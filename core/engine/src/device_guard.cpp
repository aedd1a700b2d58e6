#include "visnav/engine/device_guard.h"

#include <pthread.h>
#include <sched.h>

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace visnav::engine {

using Ms = std::chrono::duration<double, std::milli>;

/// Shared between the guard and its thread, so a thread stuck in a device call can outlive
/// the guard (it is detached then) without touching freed memory.
struct DeviceGuard::Worker {
  std::mutex mutex;
  std::condition_variable wake, done;
  std::function<void()> job;
  bool hasJob = false, finished = false, quit = false, running = false;
  std::exception_ptr error;
  std::string fault;
  std::thread thread;

  void loop() {
    std::unique_lock lock(mutex);
    for (;;) {
      wake.wait(lock, [&] { return hasJob || quit; });
      if (quit && !hasJob) return;
      auto fn = std::move(job);
      hasJob = false;
      running = true;
      lock.unlock();
      std::exception_ptr err;
      try {
        fn();
      } catch (...) {
        err = std::current_exception();
      }
      lock.lock();
      running = false;
      error = err;
      finished = true;
      done.notify_all();
    }
  }
};

DeviceGuard::DeviceGuard(std::string device, hardware::Duration deadline)
    : device_(std::move(device)), deadline_(deadline), worker_(std::make_shared<Worker>()) {
  auto w = worker_;
  worker_->thread = std::thread([w] { w->loop(); });
}

DeviceGuard::~DeviceGuard() {
  {
    std::lock_guard lock(worker_->mutex);
    worker_->quit = true;
    worker_->wake.notify_all();
    if (worker_->running) {
      // Still inside a blocked device call: leave the thread to finish it on its own.
      worker_->thread.detach();
      return;
    }
  }
  worker_->thread.join();
}

bool DeviceGuard::run(const std::string& what, std::function<void()> fn) {
  return runJob(what, std::move(fn), false);
}

bool DeviceGuard::runDespiteFault(const std::string& what, std::function<void()> fn) {
  return runJob(what, std::move(fn), true);
}

bool DeviceGuard::runJob(const std::string& what, std::function<void()> fn, bool despiteFault) {
  std::unique_lock lock(worker_->mutex);
  if (!despiteFault && !worker_->fault.empty()) return false;
  if (worker_->running || worker_->hasJob) return false;  // still blocked in an earlier call
  const std::string earlier = worker_->fault;             // kept: the first fault is the reason
  const auto start = std::chrono::steady_clock::now();
  worker_->job = std::move(fn);
  worker_->hasJob = true;
  worker_->finished = false;
  worker_->error = nullptr;
  worker_->wake.notify_all();
  const bool inTime = worker_->done.wait_for(lock, deadline_, [&] { return worker_->finished; });
  lastCallMs_ = Ms(std::chrono::steady_clock::now() - start).count();
  ++calls_;
  if (!inTime) {
    if (!earlier.empty()) return false;
    worker_->fault =
        device_ + ": " + what + " missed its deadline of " +
        std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(deadline_).count()) +
        " ms (device blocked)";
    return false;
  }
  if (worker_->error) {
    std::string msg = "unknown exception";
    try {
      std::rethrow_exception(worker_->error);
    } catch (const std::exception& e) {
      msg = e.what();
    } catch (...) {
    }
    if (earlier.empty()) worker_->fault = device_ + ": " + what + " threw: " + msg;
    return false;
  }
  return true;
}

void DeviceGuard::fault(const std::string& message) {
  std::lock_guard lock(worker_->mutex);
  if (worker_->fault.empty()) worker_->fault = device_ + ": " + message;
}

bool DeviceGuard::clearFault() {
  std::lock_guard lock(worker_->mutex);
  if (worker_->running) return false;
  worker_->fault.clear();
  return true;
}

bool DeviceGuard::setRealtimePriority(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(worker_->thread.native_handle(), SCHED_FIFO, &param) == 0;
}

bool DeviceGuard::faulted() const {
  std::lock_guard lock(worker_->mutex);
  return !worker_->fault.empty();
}

std::string DeviceGuard::faultMessage() const {
  std::lock_guard lock(worker_->mutex);
  return worker_->fault;
}

bool DeviceGuard::stuck() const {
  std::lock_guard lock(worker_->mutex);
  return worker_->running;
}

}  // namespace visnav::engine
