#include "safe_locomotion/ros/balancer_ros.hpp"

#include <safe_locomotion/BalancerState.h>
#include <safe_locomotion/Footstep.h>
#include <safe_locomotion/StanceCommand.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cmath>
#include <limits>
#include <optional>

namespace safe_locomotion {
namespace {

bool finitePose(const geometry_msgs::Pose& p) {
  const double values[] = {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
  for (double v : values)
    if (!std::isfinite(v)) return false;
  const double norm = std::sqrt(p.orientation.x * p.orientation.x + p.orientation.y * p.orientation.y +
                                p.orientation.z * p.orientation.z + p.orientation.w * p.orientation.w);
  return std::abs(norm - 1.0) < 1e-3;
}

}  // namespace

BalancerRos::BalancerRos(ros::NodeHandle nh, control::ControllerHost& host, std::string odom_frame, double control_period)
    : nh_(nh), host_(host), odom_frame_(std::move(odom_frame)) {
  idle_every_ = std::max<std::uint64_t>(1, std::llround(0.1 / control_period));
  state_pub_ = nh_.advertise<BalancerState>("balancer_state", 100);
  command_sub_ = nh_.subscribe("balancer_command", 20, &BalancerRos::onCommand, this);
}

void BalancerRos::onCommand(const BalancerCommand::ConstPtr& message) {
  if (!message->header.frame_id.empty() && message->header.frame_id != odom_frame_) {
    ROS_WARN_THROTTLE_NAMED(1.0, "balancer", "balancer command in frame '%s', not '%s': ignored", message->header.frame_id.c_str(),
                            odom_frame_.c_str());
    return;
  }
  std::optional<control::StanceTarget> stance;
  if (message->has_stance) {
    const StanceCommand& s = message->stance;
    control::StanceTarget t;
    t.cog = Eigen::Vector3d(s.cog.x, s.cog.y, s.cog.z);
    if (!t.cog.allFinite()) {
      ROS_WARN_THROTTLE_NAMED(1.0, "balancer", "balancer command with a non-finite COG: ignored");
      return;
    }
    if (s.cog.z == 0.0) t.cog.z() = host_.controller().output().target.cog.z();
    if (s.swing_leg == Footstep::LEFT || s.swing_leg == Footstep::RIGHT) {
      if (!finitePose(s.swing_sole)) {
        ROS_WARN_THROTTLE_NAMED(1.0, "balancer", "balancer command with an invalid swing sole pose: ignored");
        return;
      }
      t.swing_leg = s.swing_leg == Footstep::LEFT ? Leg::kLeft : Leg::kRight;
      tf2::fromMsg(s.swing_sole, t.swing_sole);
    } else if (s.swing_leg != StanceCommand::NONE) {
      ROS_WARN_THROTTLE_NAMED(1.0, "balancer", "balancer command with swing_leg %d: ignored", s.swing_leg);
      return;
    }
    t.max_linear_velocity = s.max_linear_velocity;
    t.max_angular_velocity = s.max_angular_velocity;
    stance = t;
  }
  std::optional<control::BalancerCommand> command;
  if (message->has_balancer) {
    control::BalancerCommand c;
    if (message->phase > BalancerCommand::RELEASE || message->method > BalancerCommand::FORCE_ONLY) {
      ROS_WARN_THROTTLE_NAMED(1.0, "balancer", "balancer command with phase %d, method %d: ignored", message->phase, message->method);
      return;
    }
    c.phase = static_cast<control::BalancerPhase>(message->phase);
    c.method = static_cast<control::BalanceMethod>(message->method);
    c.reference_force = message->reference_force;
    c.release_time = message->release_time;
    if (message->has_parameters) {
      control::BalancerParameters p = host_.balancer().parameters();
      p.force.gain = message->gain;
      p.force.update_rate = message->update_rate;
      p.force.max_force = message->max_force;
      p.contact_threshold = message->contact_threshold;
      p.stepping.reference_amount = message->stepping_amount;
      p.stepping.tolerance = message->stepping_tolerance;
      control::ZmpMargins* margins[3] = {&p.zmp.forward, &p.zmp.backward, &p.zmp.sideways};
      for (std::size_t i = 0; i < 3; ++i) {
        margins[i]->limit = message->zmp_limit[i];
        margins[i]->front_margin = message->front_margin[i];
        margins[i]->rear_margin = message->rear_margin[i];
        margins[i]->max_stride = message->max_stride[i];
      }
      c.parameters = p;
    }
    command = c;
  }
  const double when = message->header.stamp.isZero() ? -std::numeric_limits<double>::infinity() : message->header.stamp.toSec();
  const Outcome o = host_.schedule(std::isfinite(when) ? when : -1e300, stance, command);
  if (!o.isOk()) ROS_WARN_THROTTLE_NAMED(1.0, "balancer", "balancer command refused: %s", o.message.c_str());
}

void BalancerRos::afterTick() {
  ++ticks_;
  if (host_.scheduleError() != last_error_) {
    last_error_ = host_.scheduleError();
    if (!last_error_.empty()) ROS_WARN_NAMED("balancer", "a scheduled balancer command was refused: %s", last_error_.c_str());
  }
  const control::PressState& p = host_.press();
  if (p.phase == control::BalancerPhase::kIdle && !p.aborted && ticks_ % idle_every_ != 0) return;
  if (state_pub_.getNumSubscribers() == 0) return;
  BalancerState s;
  s.header.stamp = ros::Time(std::max(0.0, p.time));
  s.header.frame_id = odom_frame_;
  s.phase = static_cast<std::uint8_t>(p.phase);
  s.leg = p.leg == Leg::kLeft ? Footstep::LEFT : Footstep::RIGHT;
  s.force_z = p.force;
  s.position_z = p.position;
  s.reference_force = p.reference_force;
  s.cog_offset.x = p.cog_offset.x();
  s.cog_offset.y = p.cog_offset.y();
  s.zmp_offset.x = p.zmp_offset.x();
  s.zmp_offset.y = p.zmp_offset.y();
  s.zmp_valid = p.zmp_valid;
  s.stopped = p.stopped;
  s.aborted = p.aborted;
  s.abort.code = static_cast<std::uint8_t>(p.abort.code);
  s.abort.message = p.abort.message;
  s.left_sole = tf2::toMsg(host_.estimate().sole[0]);
  s.right_sole = tf2::toMsg(host_.estimate().sole[1]);
  state_pub_.publish(s);
}

}  // namespace safe_locomotion
