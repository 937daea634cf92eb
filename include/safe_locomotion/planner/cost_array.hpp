// An array of non-negative float costs that starts at +infinity everywhere without writing it: each
// cost is stored as a code (the bits of +infinity minus the cost's bits, so +infinity is 0) in pages
// the system hands out zeroed on first touch. A cold lattice search touches a small part of its
// array (the 7.2 m grid floor: 37 MB, a few hundred kB of it for a goal 2.7 m ahead); filling the
// whole of it with +infinity cost a page fault and a write per page on every fresh planner. Codes
// order the other way round: a lower cost has the larger code. ROS-free (POSIX mmap).
#pragma once

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

namespace safe_locomotion::planner {

class CostArray {
 public:
  static constexpr std::uint32_t kInfinityBits = 0x7F800000u;

  CostArray() = default;
  CostArray(const CostArray& other) { copyFrom(other); }
  CostArray& operator=(const CostArray& other) {
    if (this != &other) copyFrom(other);
    return *this;
  }
  CostArray(CostArray&& other) noexcept { swap(other); }
  CostArray& operator=(CostArray&& other) noexcept {
    if (this != &other) {
      release();
      swap(other);
    }
    return *this;
  }
  ~CostArray() { release(); }

  /// `n` costs, all +infinity (fresh zeroed pages; the old ones are given back).
  void reset(std::size_t n) {
    release();
    if (n == 0) return;
    const std::size_t bytes = n * sizeof(std::uint32_t);
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    codes_ = static_cast<std::uint32_t*>(p);
    size_ = n;
  }
  void clear() { release(); }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  float operator[](std::size_t i) const { return value(codes_[i]); }
  void set(std::size_t i, float cost) { codes_[i] = code(cost); }
  std::uint32_t* codes() { return codes_; }
  const std::uint32_t* codes() const { return codes_; }

  /// The code of a cost (below 0 and NaN taken as 0): +infinity -> 0, a lower cost -> a larger code.
  static std::uint32_t code(float cost) {
    if (!(cost > 0.0f)) cost = 0.0f;
    std::uint32_t bits;
    std::memcpy(&bits, &cost, sizeof bits);
    return kInfinityBits - bits;
  }
  static float value(std::uint32_t code) {
    const std::uint32_t bits = kInfinityBits - code;
    float cost;
    std::memcpy(&cost, &bits, sizeof cost);
    return cost;
  }

 private:
  void release() {
    if (codes_ != nullptr) munmap(codes_, size_ * sizeof(std::uint32_t));
    codes_ = nullptr;
    size_ = 0;
  }
  void swap(CostArray& other) noexcept {
    std::swap(codes_, other.codes_);
    std::swap(size_, other.size_);
  }
  void copyFrom(const CostArray& other) {
    reset(other.size_);
    if (size_ > 0) std::memcpy(codes_, other.codes_, size_ * sizeof(std::uint32_t));
  }

  std::uint32_t* codes_{nullptr};
  std::size_t size_{0};
};

}  // namespace safe_locomotion::planner
