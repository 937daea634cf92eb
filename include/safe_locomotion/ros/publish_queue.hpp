// Publishes a driver loop's messages from a thread of its own (ROS-free: a job is any callable).
// roscpp writes a wake-up pipe for every serialized message it queues and wakes the thread of every
// intra-process subscriber; at full simulation speed (~10 000 messages a wall second) those system
// calls were ~6 % of chidori_sim's stepping thread. Here posting is a queue push; the worker runs
// the jobs in the order they were posted, a batch per period (a message waits that long at most),
// on its own timer while jobs keep coming (no wake-up from the poster then) and woken by the first
// post after an idle period; flush() waits until every job posted before it has run.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace safe_locomotion {

class PublishQueue {
 public:
  /// Starts the worker; `batch_period` is the longest a job waits for its batch [wall time].
  explicit PublishQueue(std::chrono::microseconds batch_period = std::chrono::microseconds(1000));
  /// Runs every job still queued, then stops the worker.
  ~PublishQueue();
  PublishQueue(const PublishQueue&) = delete;
  PublishQueue& operator=(const PublishQueue&) = delete;

  /// Queues `job` behind the ones posted before it (any thread).
  void post(std::function<void()> job);
  /// Returns once every job posted before the call has run (from a thread other than the worker).
  void flush();
  /// Jobs run so far (for tests).
  std::uint64_t finished() const;

 private:
  void run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;  ///< the worker waits here for work or a flush
  std::condition_variable done_;  ///< flush() waits here for the worker
  std::vector<std::function<void()>> queue_;
  std::uint64_t posted_{0}, finished_{0};
  bool idle_{false};      ///< the worker waits for work: the next post wakes it (once)
  bool flushing_{false};  ///< a flush() waits: no batch period
  bool stop_{false};
  std::chrono::microseconds batch_period_;
  std::thread worker_;  ///< last: starts once the members above exist
};

}  // namespace safe_locomotion
