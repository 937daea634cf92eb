// The last few answers of a pure function, remembered with their keys: a control tick asks the
// kinematics and the mass model again for the same joints (the measured ones, each IK's seed). The
// key is a flat array of doubles compared bit for bit (the functions give the same bits for the
// same bits): a struct of Eigen members would carry padding (a LegJoints is 16-byte aligned), whose
// indeterminate bytes made equal keys compare unequal. One instance per thread (thread_local at the
// call site): callers share nothing. ROS-free.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace safe_locomotion::control {

/// Writes a key of doubles: values, vectors (anything with size() and operator()) and integers
/// (their bits), one after the other.
template <std::size_t Length>
class KeyWriter {
 public:
  KeyWriter& add(double value) {
    key_.at(next_++) = value;  // throws std::out_of_range past the key's length
    return *this;
  }
  KeyWriter& addBits(std::uint64_t value) {
    double bits;
    std::memcpy(&bits, &value, sizeof bits);
    return add(bits);
  }
  template <typename Vector>
  KeyWriter& addVector(const Vector& v) {
    for (int i = 0; i < static_cast<int>(v.size()); ++i) add(v(i));
    return *this;
  }
  /// The key; throws std::logic_error unless every element was written.
  const std::array<double, Length>& key() const {
    if (next_ != Length) throw std::logic_error("a key written in part");
    return key_;
  }

 private:
  std::array<double, Length> key_{};
  std::size_t next_{0};
};

template <std::size_t KeyLength, typename Value, std::size_t N>
class RecentAnswers {
 public:
  using Key = std::array<double, KeyLength>;

  /// The remembered value for `key`, else `compute()`, remembered in place of the oldest.
  template <typename Compute>
  Value get(const Key& key, Compute&& compute) {
    for (const Slot& s : slots_)
      if (s.valid && std::memcmp(s.key.data(), key.data(), sizeof(Key)) == 0) return s.value;
    Slot& s = slots_[next_];
    next_ = (next_ + 1) % N;
    s.value = compute();
    s.key = key;
    s.valid = true;
    return s.value;
  }

 private:
  static_assert(sizeof(Key) == KeyLength * sizeof(double), "a key holds no padding");
  struct Slot {
    bool valid{false};
    Key key;
    Value value;
  };
  std::array<Slot, N> slots_{};
  std::size_t next_{0};
};

}  // namespace safe_locomotion::control
