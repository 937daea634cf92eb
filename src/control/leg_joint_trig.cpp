#include "safe_locomotion/control/leg_joint_trig.hpp"

#include <cmath>
#include <cstring>

namespace safe_locomotion::control {

LegJointTrig legJointTrig(const LegJoints& q) {
  struct Answer {
    bool valid{false};
    LegJoints q;
    LegJointTrig trig;
  };
  constexpr std::size_t kAnswers = 8;  // a tick's new angles: 2 measured legs, 2 per IK round
  thread_local std::array<Answer, kAnswers> answers;
  thread_local std::size_t next = 0;
  for (const Answer& a : answers)
    if (a.valid && std::memcmp(a.q.data(), q.data(), sizeof(double) * kLegJoints) == 0) return a.trig;
  Answer& a = answers[next];
  next = (next + 1) % kAnswers;
  for (int i = 0; i < kLegJoints; ++i) {
    a.trig.sin[static_cast<std::size_t>(i)] = std::sin(q(i));
    a.trig.cos[static_cast<std::size_t>(i)] = std::cos(q(i));
  }
  a.q = q;
  a.valid = true;
  return a.trig;
}

}  // namespace safe_locomotion::control
