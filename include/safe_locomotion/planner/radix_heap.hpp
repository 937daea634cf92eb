// A monotone priority queue (radix heap) of non-negative float keys, for searches whose popped keys
// never decrease (A* with a consistent heuristic): push O(1), pop amortised O(bits). Keys are
// ordered by their IEEE bit patterns, which sort like the values for keys >= 0. Entries of equal
// key pop last in, first out, or, once orderTies() is on, least tie value first (a binary heap
// over the entries of the least key only). ROS-free.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace safe_locomotion::planner {

class RadixHeap {
 public:
  using Entry = std::pair<float, std::uint32_t>;  ///< (key, value)

  /// Empties the queue; the next keys may start again from 0.
  void clear() {
    for (auto& bucket : buckets_) bucket.clear();
    ordered_.clear();
    tie_ = nullptr;
    last_ = 0;
    size_ = 0;
  }
  /// From now on entries of equal key pop least `tie[value]` first, the tie value read when the
  /// entry joins the least key's entries (`tie` must outlive the queue's use; nullptr: LIFO again).
  void orderTies(const std::uint32_t* tie) {
    if (tie_ == tie) return;
    if (tie_ != nullptr) {  // back to the plain bucket
      for (const auto& e : ordered_) buckets_[0].push_back({last_, e.second});
      ordered_.clear();
    }
    tie_ = tie;
    if (tie_ != nullptr) {
      for (const auto& e : buckets_[0]) ordered_.push_back({tie_[e.second], e.second});
      buckets_[0].clear();
      std::make_heap(ordered_.begin(), ordered_.end(), tieLess);
    }
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  /// Adds an entry. A key below the last popped one (rounding in a consistent search) is raised to it.
  void push(float key, std::uint32_t value) {
    std::uint32_t b = key > 0.0f ? bitsOf(key) : 0u;
    if (b < last_) b = last_;
    const std::size_t i = bucketOf(b);
    if (i == 0 && tie_ != nullptr) {
      ordered_.push_back({tie_[value], value});
      std::push_heap(ordered_.begin(), ordered_.end(), tieLess);
    } else {
      buckets_[i].push_back({b, value});
    }
    ++size_;
  }
  /// The entry with the least key (the queue must not be empty).
  Entry top() {
    settle();
    if (tie_ != nullptr) return {keyOf(last_), ordered_.front().second};
    const auto& e = buckets_[0].back();
    return {keyOf(e.first), e.second};
  }
  /// Removes top().
  void pop() {
    settle();
    if (tie_ != nullptr) {
      std::pop_heap(ordered_.begin(), ordered_.end(), tieLess);
      ordered_.pop_back();
    } else {
      buckets_[0].pop_back();
    }
    --size_;
  }

 private:
  static std::uint32_t bitsOf(float key) {
    std::uint32_t b;
    std::memcpy(&b, &key, sizeof b);
    return b;
  }
  /// Heap order: the least tie on top.
  static bool tieLess(const std::pair<std::uint32_t, std::uint32_t>& a, const std::pair<std::uint32_t, std::uint32_t>& b) {
    return a.first > b.first;
  }
  static float keyOf(std::uint32_t b) {
    float key;
    std::memcpy(&key, &b, sizeof key);
    return key;
  }
  /// 0 for the last popped key itself, else 1 + the highest bit in which the key differs from it.
  std::size_t bucketOf(std::uint32_t b) const {
    return b == last_ ? 0 : static_cast<std::size_t>(32 - __builtin_clz(b ^ last_));
  }
  /// Moves the least entries into bucket 0: the first non-empty bucket is split around its least key.
  void settle() {
    if (!buckets_[0].empty() || !ordered_.empty()) return;
    std::size_t i = 1;
    while (buckets_[i].empty()) ++i;
    std::uint32_t least = buckets_[i].front().first;
    for (const auto& e : buckets_[i]) least = std::min(least, e.first);
    last_ = least;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> moving;
    moving.swap(buckets_[i]);
    for (const auto& e : moving) buckets_[bucketOf(e.first)].push_back(e);  // all into buckets below i
    if (tie_ != nullptr) {
      for (const auto& e : buckets_[0]) ordered_.push_back({tie_[e.second], e.second});
      buckets_[0].clear();
      std::make_heap(ordered_.begin(), ordered_.end(), tieLess);
    }
    // `moving` frees its storage: were every bucket to keep its largest capacity, the queue of the
    // 8 m map's search would hold several times its entries (peak RSS 168 -> 203 MB).
  }

  std::array<std::vector<std::pair<std::uint32_t, std::uint32_t>>, 33> buckets_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ordered_;  ///< the least key's entries while ties are ordered: (tie, value)
  const std::uint32_t* tie_{nullptr};
  std::uint32_t last_{0};
  std::size_t size_{0};
};

}  // namespace safe_locomotion::planner
