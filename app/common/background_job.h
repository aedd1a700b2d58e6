#pragma once
// A job of an engine task on its own thread at a lower scheduling priority (nice +10) than the
// engine and the render service, so a slow extraction yields the CPU to camera grabs on a loaded
// machine. The task takes the result later: at a fixed later cycle in lock-step (waiting for it,
// so a run does not depend on the machine's speed), when it is ready on the wall clock.

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <future>
#include <utility>

namespace visnav::app {

template <class Fn>
auto startBackground(Fn job) -> std::future<decltype(job())> {
  return std::async(std::launch::async, [job = std::move(job)]() mutable {
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);  // best effort
    return job();
  });
}

/// Whether `job` has its result (without waiting).
template <class T>
bool finished(const std::future<T>& job) {
  return job.valid() && job.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace visnav::app
