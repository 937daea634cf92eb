// PublishQueue (no ROS master): order, flush, the jobs left at destruction, a job that throws.
#include "safe_locomotion/ros/publish_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

using safe_locomotion::PublishQueue;

TEST(PublishQueue, RunsEveryJobInPostingOrderAndFlushWaitsForThem) {
  PublishQueue queue(std::chrono::microseconds(200));
  std::vector<int> ran;  // written by the worker only; read after flush()
  for (int round = 0; round < 20; ++round) {
    for (int i = 0; i < 50; ++i) queue.post([&ran, n = 50 * round + i] { ran.push_back(n); });
    if (round % 4 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));  // the worker idles
    queue.flush();
    ASSERT_EQ(ran.size(), static_cast<std::size_t>(50 * (round + 1))) << round;
    ASSERT_EQ(queue.finished(), ran.size());
  }
  for (std::size_t i = 0; i < ran.size(); ++i) ASSERT_EQ(ran[i], static_cast<int>(i));
  queue.flush();  // nothing left: returns at once
}

TEST(PublishQueue, JobsFromSeveralThreadsAllRun) {
  PublishQueue queue;
  std::atomic<int> count{0};
  std::vector<std::thread> posters;
  for (int t = 0; t < 4; ++t)
    posters.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) queue.post([&count] { ++count; });
    });
  for (std::thread& t : posters) t.join();
  queue.flush();
  EXPECT_EQ(count.load(), 4000);
}

TEST(PublishQueue, DestructionRunsWhatIsQueued) {
  int count = 0;
  {
    PublishQueue queue(std::chrono::milliseconds(50));  // a long batch period: all still queued
    for (int i = 0; i < 100; ++i) queue.post([&count] { ++count; });
  }
  EXPECT_EQ(count, 100);
}

TEST(PublishQueue, AJobThatThrowsStopsNothing) {
  PublishQueue queue;
  int count = 0;
  queue.post([] { throw std::runtime_error("publisher gone"); });
  queue.post([&count] { ++count; });
  queue.flush();
  EXPECT_EQ(count, 1);
  EXPECT_EQ(queue.finished(), 2u);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
