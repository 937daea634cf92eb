// Open-addressing hash map from a 64-bit key to a 32-bit index, for the planner's node and foothold
// tables: no allocation per entry, O(1) clear (a generation stamp), reused across requests.
#pragma once

#include <cstdint>
#include <vector>

namespace safe_locomotion::planner {

class IndexHashMap {
 public:
  /// `initial_capacity` is rounded up to a power of two.
  explicit IndexHashMap(std::size_t initial_capacity = 1u << 16) {
    std::size_t capacity = 16;
    while (capacity < initial_capacity) capacity <<= 1;
    slots_.assign(capacity, Slot{});
  }

  /// Forgets every entry in O(1); the memory is kept.
  void clear() {
    size_ = 0;
    if (++generation_ == 0) {  // wrapped: stamps from 2^32 clears ago could alias
      for (Slot& slot : slots_) slot.generation = 0;
      generation_ = 1;
    }
  }

  std::size_t size() const { return size_; }

  /// Pointer to the index stored for `key`, or nullptr.
  const std::uint32_t* find(std::uint64_t key) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      const Slot& slot = slots_[i];
      if (slot.generation != generation_) return nullptr;
      if (slot.key == key) return &slot.value;
    }
  }

  /// The index slot of `key`, inserted (with `value`) when absent; `inserted` says which.
  std::uint32_t* findOrInsert(std::uint64_t key, std::uint32_t value, bool* inserted) {
    if (4 * (size_ + 1) > 3 * slots_.size()) grow();  // load factor <= 0.75
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      Slot& slot = slots_[i];
      if (slot.generation != generation_) {
        slot = Slot{key, generation_, value};
        ++size_;
        *inserted = true;
        return &slot.value;
      }
      if (slot.key == key) {
        *inserted = false;
        return &slot.value;
      }
    }
  }

 private:
  struct Slot {
    std::uint64_t key{0};
    std::uint32_t generation{0};
    std::uint32_t value{0};
  };

  static std::size_t hash(std::uint64_t key) {
    key ^= key >> 31;
    key *= 0x9E3779B97F4A7C15ull;
    key ^= key >> 29;
    return static_cast<std::size_t>(key);
  }

  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, Slot{});
    const std::uint32_t live = generation_;
    generation_ = 1;
    size_ = 0;
    for (const Slot& slot : old) {
      if (slot.generation != live) continue;
      bool inserted;
      findOrInsert(slot.key, slot.value, &inserted);
    }
  }

  std::vector<Slot> slots_;
  std::uint32_t generation_{1};
  std::size_t size_{0};
};

}  // namespace safe_locomotion::planner
