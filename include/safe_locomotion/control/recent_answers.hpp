// The last few answers of a pure function, remembered with their keys: a control tick asks the
// kinematics and the mass model again for the same joints (the measured ones, each IK's seed). The
// key is compared bit for bit (the functions give the same bits for the same bits), so it must hold
// no padding. One instance per thread (thread_local at the call site): callers share nothing. ROS-free.
#pragma once

#include <array>
#include <cstddef>
#include <cstring>

namespace safe_locomotion::control {

template <typename Key, typename Value, std::size_t N>
class RecentAnswers {
 public:
  /// The remembered value for `key`, else `compute()`, remembered in place of the oldest.
  template <typename Compute>
  Value get(const Key& key, Compute&& compute) {
    for (const Slot& s : slots_)
      if (s.valid && std::memcmp(&s.key, &key, sizeof(Key)) == 0) return s.value;
    Slot& s = slots_[next_];
    next_ = (next_ + 1) % N;
    s.value = compute();
    s.key = key;
    s.valid = true;
    return s.value;
  }

 private:
  struct Slot {
    bool valid{false};
    Key key;
    Value value;
  };
  std::array<Slot, N> slots_{};
  std::size_t next_{0};
};

}  // namespace safe_locomotion::control
