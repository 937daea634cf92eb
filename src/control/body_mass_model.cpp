#include "safe_locomotion/control/body_mass_model.hpp"

#include "safe_locomotion/control/leg_joint_trig.hpp"
#include "safe_locomotion/control/recent_answers.hpp"
#include "safe_locomotion/control/unit_axis_rotation.hpp"

#include <atomic>
#include <stdexcept>

namespace safe_locomotion::control {

BodyMassModel BodyMassModel::fromModel(const robot::RobotModel& model, const std::array<LegGeometry, 2>& legs,
                                       const std::string& waist_link) {
  BodyMassModel result;
  result.waist_ = model.linkIndex(waist_link);
  if (result.waist_ < 0) throw LegGeometryError("the robot model has no link '" + waist_link + "'");
  // RobotModel lists links parents first, so a link's frame index is its link index.
  for (const robot::LinkInfo& link : model.links()) {
    Frame f;
    if (link.parent_joint >= 0) {
      const robot::JointInfo& joint = model.joints()[static_cast<std::size_t>(link.parent_joint)];
      f.parent = joint.parent_link;
      f.origin = joint.origin;
      f.axis = joint.axis;
      f.turned = !(joint.origin.linear().array() == Eigen::Matrix3d::Identity().array()).all();
      f.principal = unitAxisIndex(joint.axis);
      for (int leg = 0; leg < 2; ++leg)
        for (int j = 0; j < kLegJoints; ++j)
          if (legs[leg].joint_names[j] == joint.name && joint.type == robot::JointInfo::Type::kRevolute) {
            f.leg = leg;
            f.joint = j;
          }
    }
    f.mass = link.mass;
    f.com = link.com;
    result.total_mass_ += f.mass;
    result.frames_.push_back(f);
  }
  result.precomputeFixedFrames();
  static std::atomic<std::uint64_t> next_id{1};
  result.id_ = next_id++;
  return result;
}

void BodyMassModel::precomputeFixedFrames() {
  fixed_pose_.assign(frames_.size(), Eigen::Isometry3d::Identity());
  fixed_term_.assign(frames_.size(), Eigen::Vector3d::Zero());
  moving_frames_ = 0;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    Frame& f = frames_[i];
    if (f.leg >= 0 || (f.parent >= 0 && frames_[static_cast<std::size_t>(f.parent)].slot >= 0)) {
      f.slot = moving_frames_++;
      continue;
    }
    const Eigen::Isometry3d t =
        f.parent < 0 ? Eigen::Isometry3d::Identity() : fixed_pose_[static_cast<std::size_t>(f.parent)] * f.origin;
    fixed_pose_[i] = t;
    fixed_term_[i] = f.mass * (t * f.com);
  }
  // A moved frame with no mass of its own or below it (the soles) adds nothing: not posed at all.
  std::vector<bool> carries(frames_.size(), false);
  for (std::size_t i = frames_.size(); i-- > 0;) {
    const Frame& f = frames_[i];
    if (f.mass != 0.0 || static_cast<int>(i) == waist_) carries[i] = true;
    if (carries[i] && f.parent >= 0) carries[static_cast<std::size_t>(f.parent)] = true;
  }
  for (std::size_t i = 0; i < frames_.size(); ++i) frames_[i].posed = frames_[i].slot < 0 || carries[i];
  if (frames_[static_cast<std::size_t>(waist_)].slot < 0) waist_inverse_ = fixed_pose_[static_cast<std::size_t>(waist_)].inverse();
}

BodyMassModel BodyMassModel::fromUrdf(const std::string& urdf_path, const std::array<LegGeometry, 2>& legs,
                                      const std::string& waist_link) {
  try {
    return fromModel(robot::RobotModel::fromFile(urdf_path), legs, waist_link);
  } catch (const robot::RobotModelError& e) {
    throw LegGeometryError(e.what());
  }
}

Eigen::Vector3d BodyMassModel::cogInWaist(const std::array<LegJoints, 2>& q) const {
  if (empty()) return Eigen::Vector3d::Zero();
  // Per thread, so concurrent callers share nothing; the joints compared bit for bit (the formula
  // gives the same bits for the same bits).
  constexpr std::size_t kKeyLength = 1 + 2 * kLegJoints;
  thread_local RecentAnswers<kKeyLength, Eigen::Vector3d, 2> answers;
  KeyWriter<kKeyLength> key;
  key.addBits(id_).addVector(q[0]).addVector(q[1]);
  return answers.get(key.key(), [&] { return computeCogInWaist(q); });
}

Eigen::Vector3d BodyMassModel::computeCogInWaist(const std::array<LegJoints, 2>& q) const {
  // The moved frames' poses on the stack (called several times per control tick: no allocation);
  // the fixed frames' terms are added in the same order as before, so the sum rounds the same.
  constexpr int kStackFrames = 48;
  std::array<Eigen::Isometry3d, kStackFrames> stack;
  std::vector<Eigen::Isometry3d> heap;
  if (moving_frames_ > kStackFrames) heap.resize(static_cast<std::size_t>(moving_frames_));
  Eigen::Isometry3d* pose = heap.empty() ? stack.data() : heap.data();
  // The legs' forward kinematics turned by the same angles (the measured and the solved joints).
  const std::array<LegJointTrig, 2> trig{legJointTrig(q[0]), legJointTrig(q[1])};
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    if (f.slot < 0) {
      weighted += fixed_term_[i];
      continue;
    }
    if (!f.posed) continue;
    const Frame& parent = frames_[static_cast<std::size_t>(f.parent)];
    const Eigen::Isometry3d& p = parent.slot < 0 ? fixed_pose_[static_cast<std::size_t>(f.parent)] : pose[parent.slot];
    Eigen::Isometry3d t;
    if (f.turned) {
      t = p * f.origin;
    } else {  // p * origin with an identity rotation, the same translation expression
      t.linear() = p.linear();
      t.translation() = p.linear() * f.origin.translation() + p.translation();
      t.makeAffine();
    }
    if (f.leg >= 0) {
      if (f.principal >= 0) {
        const LegJointTrig& leg = trig[static_cast<std::size_t>(f.leg)];
        const auto joint = static_cast<std::size_t>(f.joint);
        rotateAboutUnitAxis(t.linear(), f.principal, leg.sin[joint], leg.cos[joint]);
      } else {
        t.rotate(Eigen::AngleAxisd(q[f.leg][f.joint], f.axis));
      }
    }
    pose[f.slot] = t;
    weighted += f.mass * (t * f.com);
  }
  const int waist_slot = frames_[static_cast<std::size_t>(waist_)].slot;
  return (waist_slot < 0 ? waist_inverse_ : pose[waist_slot].inverse()) * (weighted / total_mass_);
}

}  // namespace safe_locomotion::control
