#include "render_thread.h"

namespace visnav::simosg {

RenderThread::RenderThread() : thread_([this] { loop(); }) {}

RenderThread::~RenderThread() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void RenderThread::post(std::function<void()> job, Priority priority) {
  {
    std::lock_guard lock(mutex_);
    (priority == Priority::Camera ? cameraJobs_ : jobs_).push_back(std::move(job));
  }
  wake_.notify_one();
}

void RenderThread::loop() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !cameraJobs_.empty() || !jobs_.empty(); });
      auto& queue = cameraJobs_.empty() ? jobs_ : cameraJobs_;
      if (queue.empty()) return;  // stopping, nothing left to do
      job = std::move(queue.front());
      queue.pop_front();
    }
    job();  // a packaged_task: exceptions go to the caller's future
  }
}

}  // namespace visnav::simosg
