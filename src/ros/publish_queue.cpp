#include "safe_locomotion/ros/publish_queue.hpp"

#include <exception>
#include <utility>

namespace safe_locomotion {

PublishQueue::PublishQueue(std::chrono::microseconds batch_period)
    : batch_period_(batch_period), worker_([this] { run(); }) {}

PublishQueue::~PublishQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  worker_.join();
}

void PublishQueue::post(std::function<void()> job) {
  std::unique_lock<std::mutex> lock(mutex_);
  queue_.push_back(std::move(job));
  ++posted_;
  // Only a worker waiting for work needs the (system call of a) wake-up; one per wait.
  const bool wake = idle_;
  idle_ = false;
  lock.unlock();
  if (wake) wake_.notify_one();
}

void PublishQueue::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t target = posted_;
  if (finished_ >= target) return;
  flushing_ = true;
  wake_.notify_one();  // out of its wait or its batch period
  done_.wait(lock, [&] { return finished_ >= target; });
  flushing_ = false;
}

std::uint64_t PublishQueue::finished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return finished_;
}

void PublishQueue::run() {
  std::vector<std::function<void()>> batch;
  bool busy = false;  // the last period had jobs: the next one is awaited on the timer, not on a post
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    if (queue_.empty()) {
      if (stop_) return;
      if (!busy) {
        idle_ = true;
        wake_.wait(lock, [&] { return !queue_.empty() || stop_; });  // a flush waits only for queued jobs
        idle_ = false;
      }
      busy = false;
      // Let the batch fill: one batch per period, however many messages come in it; while they keep
      // coming the worker wakes on its timer and a post makes no system call.
      wake_.wait_for(lock, batch_period_, [&] { return stop_ || flushing_; });
      continue;
    }
    busy = true;
    batch.swap(queue_);  // both keep their capacity: no allocation once warm
    lock.unlock();
    for (std::function<void()>& job : batch) {
      try {
        job();
      } catch (const std::exception&) {
        // A publisher that shut down under a job (the node exiting): the message is dropped.
      }
    }
    const std::size_t n = batch.size();
    batch.clear();
    lock.lock();
    finished_ += n;
    if (flushing_) done_.notify_all();
  }
}

}  // namespace safe_locomotion
