#include "safe_locomotion/control/leg_joint_trig.hpp"

#include "safe_locomotion/control/recent_answers.hpp"

#include <cmath>

namespace safe_locomotion::control {

LegJointTrig legJointTrig(const LegJoints& q) {
  thread_local RecentAnswers<kLegJoints, LegJointTrig, 8> answers;  // a tick's angles: 2 measured legs, 2 per IK round
  KeyWriter<kLegJoints> key;
  key.addVector(q);
  return answers.get(key.key(), [&] {
    LegJointTrig trig;
    for (int i = 0; i < kLegJoints; ++i) {
      trig.sin[static_cast<std::size_t>(i)] = std::sin(q(i));
      trig.cos[static_cast<std::size_t>(i)] = std::cos(q(i));
    }
    return trig;
  });
}

}  // namespace safe_locomotion::control
