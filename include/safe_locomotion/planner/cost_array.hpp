// Arrays that start at 0 (ZeroedWords) or at +infinity (CostArray) without writing it: the words
// lie in pages the system hands out zeroed on first touch, and a CostArray stores each cost as a
// code (the bits of +infinity minus the cost's bits, so +infinity is 0; a lower cost has the larger
// code). A cold lattice search touches a small part of its array (the 7.2 m grid floor: 37 MB, a
// few hundred kB of it for a goal 2.7 m ahead); filling the whole of it cost a page fault and a
// write per page on every fresh planner, and so did the foothold cache's index. ROS-free (POSIX mmap).
#pragma once

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

namespace safe_locomotion::planner {

/// An array of 32-bit words, all 0 until written, in pages the system hands out zeroed on first
/// touch (anonymous mmap): making one costs nothing per word, only the pages written get mapped.
class ZeroedWords {
 public:
  ZeroedWords() = default;
  ZeroedWords(const ZeroedWords& other) { copyFrom(other); }
  ZeroedWords& operator=(const ZeroedWords& other) {
    if (this != &other) copyFrom(other);
    return *this;
  }
  ZeroedWords(ZeroedWords&& other) noexcept { swap(other); }
  ZeroedWords& operator=(ZeroedWords&& other) noexcept {
    if (this != &other) {
      release();
      swap(other);
    }
    return *this;
  }
  ~ZeroedWords() { release(); }

  /// `n` words, all 0 (fresh pages; the old ones are given back).
  void reset(std::size_t n) {
    release();
    if (n == 0) return;
    void* p = mmap(nullptr, n * sizeof(std::uint32_t), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    words_ = static_cast<std::uint32_t*>(p);
    size_ = n;
  }
  void clear() { release(); }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::uint32_t& operator[](std::size_t i) { return words_[i]; }
  std::uint32_t operator[](std::size_t i) const { return words_[i]; }
  std::uint32_t* data() { return words_; }
  const std::uint32_t* data() const { return words_; }

 private:
  void release() {
    if (words_ != nullptr) munmap(words_, size_ * sizeof(std::uint32_t));
    words_ = nullptr;
    size_ = 0;
  }
  void swap(ZeroedWords& other) noexcept {
    std::swap(words_, other.words_);
    std::swap(size_, other.size_);
  }
  void copyFrom(const ZeroedWords& other) {
    reset(other.size_);
    if (size_ > 0) std::memcpy(words_, other.words_, size_ * sizeof(std::uint32_t));
  }

  std::uint32_t* words_{nullptr};
  std::size_t size_{0};
};

/// Costs >= 0, all +infinity until written, as codes in ZeroedWords.
class CostArray {
 public:
  static constexpr std::uint32_t kInfinityBits = 0x7F800000u;

  /// `n` costs, all +infinity (fresh zeroed pages; the old ones are given back).
  void reset(std::size_t n) { codes_.reset(n); }
  void clear() { codes_.clear(); }
  std::size_t size() const { return codes_.size(); }
  bool empty() const { return codes_.empty(); }

  float operator[](std::size_t i) const { return value(codes_[i]); }
  void set(std::size_t i, float cost) { codes_[i] = code(cost); }
  std::uint32_t* codes() { return codes_.data(); }
  const std::uint32_t* codes() const { return codes_.data(); }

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
  ZeroedWords codes_;
};

}  // namespace safe_locomotion::planner
