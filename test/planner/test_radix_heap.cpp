// The lattice search's monotone queue pops what a binary heap would (keys in order).
#include "safe_locomotion/planner/radix_heap.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <queue>
#include <random>
#include <vector>

using safe_locomotion::planner::RadixHeap;

TEST(RadixHeap, PopsKeysInOrderLikeABinaryHeapInAMonotoneSearch) {
  // As in A* with a consistent heuristic: each pushed key is the last popped one plus a step >= 0
  // (ties included: landings cost whole numbers on a free floor).
  std::mt19937 random(7);
  std::uniform_real_distribution<float> step(0.0f, 3.0f);
  RadixHeap heap;
  std::priority_queue<float, std::vector<float>, std::greater<float>> reference;
  float last = 0.0f;
  for (std::uint32_t i = 0; i < 20; ++i) {
    const float key = (i % 3 == 0) ? static_cast<float>(i % 5) : step(random);
    heap.push(key, i);
    reference.push(key);
  }
  std::size_t pops = 0;
  while (!reference.empty()) {
    ASSERT_FALSE(heap.empty());
    EXPECT_EQ(heap.size(), reference.size());
    const auto [key, value] = heap.top();
    EXPECT_FLOAT_EQ(key, reference.top()) << "pop " << pops;
    EXPECT_GE(key, last);
    last = key;
    heap.pop();
    reference.pop();
    ++pops;
    if (pops < 5000) {  // grow while popping, never below the last key
      for (int k = 0; k < 2; ++k) {
        const float next = last + (k == 0 ? 0.0f : step(random));
        heap.push(next, static_cast<std::uint32_t>(pops));
        reference.push(next);
      }
    }
  }
  EXPECT_TRUE(heap.empty());
  EXPECT_GT(pops, 5000u);
}

TEST(RadixHeap, AKeyBelowTheLastPoppedIsRaisedAndClearStartsOver) {
  RadixHeap heap;
  heap.push(2.0f, 1);
  heap.push(5.0f, 2);
  EXPECT_FLOAT_EQ(heap.top().first, 2.0f);
  heap.pop();
  heap.push(1.999999f, 3);  // rounding below the popped 2.0: kept at 2.0, popped next
  EXPECT_EQ(heap.top().second, 3u);
  EXPECT_FLOAT_EQ(heap.top().first, 2.0f);
  heap.push(-0.0f, 4);
  EXPECT_FLOAT_EQ(heap.top().first, 2.0f);
  heap.clear();
  EXPECT_TRUE(heap.empty());
  heap.push(0.5f, 5);
  heap.push(0.0f, 6);
  EXPECT_EQ(heap.top().second, 6u);
  EXPECT_FLOAT_EQ(heap.top().first, 0.0f);
}

TEST(RadixHeap, OrderedTiesPopLeastTieFirstAndKeysStayInOrder) {
  // Once ties are ordered, entries of equal key pop by their tie value (least first), whether they
  // were queued before the switch, moved down from a higher bucket, or pushed at the least key.
  std::vector<std::uint32_t> tie = {5, 3, 9, 1, 7, 2, 8, 0};
  RadixHeap heap;
  heap.push(1.0f, 0);
  heap.push(1.0f, 1);
  heap.push(2.0f, 2);
  heap.push(2.0f, 3);
  heap.push(2.0f, 4);
  EXPECT_EQ(heap.top().second, 1u);  // LIFO before the switch
  heap.orderTies(tie.data());
  EXPECT_EQ(heap.top().second, 1u);  // tie 3 before tie 5
  heap.pop();
  heap.push(1.0f, 5);                // tie 2, at the least key: first
  EXPECT_EQ(heap.top().second, 5u);
  heap.pop();
  EXPECT_EQ(heap.top().second, 0u);
  heap.pop();
  heap.push(2.0f, 6);  // tie 8
  std::vector<std::uint32_t> order;
  while (!heap.empty()) {
    EXPECT_FLOAT_EQ(heap.top().first, 2.0f);
    order.push_back(heap.top().second);
    heap.pop();
  }
  EXPECT_EQ(order, (std::vector<std::uint32_t>{3, 4, 6, 2}));  // ties 1, 7, 8, 9
}
