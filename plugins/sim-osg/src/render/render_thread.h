#pragma once
// A thread that runs jobs one at a time, in order within two priorities: robot-camera renders
// (Priority::Camera) go before queued operator-view renders, so the 3D view can never make a
// camera grab miss its device deadline by queueing. call() from any thread enqueues a job and
// blocks until it has run, returning its result or rethrowing its exception. The destructor
// runs the jobs already queued, then joins. Private to src/render.

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>

namespace visnav::simosg {

class RenderThread {
 public:
  enum class Priority { Camera, Normal };

  RenderThread();
  ~RenderThread();
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  template <class F>
  std::invoke_result_t<F&> call(F&& job, Priority priority = Priority::Normal);

 private:
  void post(std::function<void()> job, Priority priority);
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> cameraJobs_, jobs_;
  bool stopping_ = false;
  std::thread thread_;  // last: starts after the members above exist
};

template <class F>
std::invoke_result_t<F&> RenderThread::call(F&& job, Priority priority) {
  using Result = std::invoke_result_t<F&>;
  if (std::this_thread::get_id() == thread_.get_id()) return job();  // re-entrant call
  auto task = std::make_shared<std::packaged_task<Result()>>(std::forward<F>(job));
  std::future<Result> done = task->get_future();
  post([task] { (*task)(); }, priority);
  return done.get();
}

}  // namespace visnav::simosg
