#include "safe_locomotion/ros/controller_host_ros.hpp"

#include "safe_locomotion/common/text_check.hpp"

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PolygonStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <safe_locomotion/Footstep.h>
#include <safe_locomotion/Status.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cmath>

namespace safe_locomotion {
namespace {

geometry_msgs::PoseStamped poseMsg(const Eigen::Isometry3d& pose, const std::string& frame, const ros::Time& stamp) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.header.stamp = stamp;
  p.pose = tf2::toMsg(pose);
  return p;
}

bool finitePose(const geometry_msgs::Pose& p) {
  const double values[] = {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
                           p.orientation.z, p.orientation.w};
  for (double v : values)
    if (!std::isfinite(v)) return false;
  const double norm = std::sqrt(p.orientation.x * p.orientation.x + p.orientation.y * p.orientation.y +
                                p.orientation.z * p.orientation.z + p.orientation.w * p.orientation.w);
  return std::abs(norm - 1.0) < 1e-3;  // a zero or unnormalised quaternion is not an orientation
}

}  // namespace

ControllerHostRos::ControllerHostRos(ros::NodeHandle nh, ros::NodeHandle private_nh,
                                     const robot::RobotDescription& description, robot::RobotInterface& robot,
                                     double control_period)
    : nh_(nh) {
  nh_.setCallbackQueue(&queue_);
  std::string config_path, envelope_path;
  private_nh.param<std::string>("walking_config", config_path, "");
  private_nh.param<std::string>("footstep_model", envelope_path, "");
  private_nh.param<std::string>("map_frame", map_frame_, "map");
  private_nh.param<std::string>("odom_frame", odom_frame_, "odom");
  base_frame_ = description.hardware.root_link;
  try {
    control::WalkingControllerConfig config =
        config_path.empty() ? control::WalkingControllerConfig{} : control::loadWalkingControllerConfig(config_path);
    config.preview.dt = config.stance.dt = control_period;  // one controller tick per control period
    control::HostParameters parameters;
    if (!envelope_path.empty()) robot::loadStepEnvelope(envelope_path, parameters.envelope);  // the planner's too
    host_ = std::make_unique<control::ControllerHost>(description, config, robot, parameters);
  } catch (const std::exception& e) {
    ROS_ERROR_NAMED("controller_host", "controller host not started: %s", e.what());
    return;
  }
  tf_every_ = std::max<std::uint64_t>(1, std::llround(0.01 / control_period));
  balance_every_ = std::max<std::uint64_t>(1, std::llround(0.02 / control_period));
  zmp_pub_ = nh_.advertise<geometry_msgs::PointStamped>("zmp", 10);
  polygon_pub_ = nh_.advertise<geometry_msgs::PolygonStamped>("support_polygon", 10);
  stance_sub_ = nh_.subscribe("stance_command", 10, &ControllerHostRos::onStance, this);
  server_ = std::make_unique<Server>(
      nh_, "execute_footsteps", [this](GoalHandle handle) { onGoal(handle); },
      [this](GoalHandle handle) { onCancel(handle); }, false);
  server_->start();
  balancer_ = std::make_unique<BalancerRos>(nh_, *host_, odom_frame_, control_period);  // foothold ascertainment
  configured_ = true;
}

void ControllerHostRos::Server::clockRestarted() {
  boost::recursive_mutex::scoped_lock lock(this->lock_);
  this->last_cancel_ = ros::Time();
  // Finished goals leave the status list a while after their last handle went; stamped on the old
  // clock they would stay until the new one passed it.
  const ros::Time now = ros::Time::now();
  for (auto& tracker : this->status_list_)
    if (tracker.handle_tracker_.expired() && tracker.handle_destruction_time_ > now) tracker.handle_destruction_time_ = now;
}

bool ControllerHostRos::toOdom(const std::string& frame, Eigen::Isometry3d& odom_from_frame) const {
  if (frame.empty() || frame == odom_frame_) {
    odom_from_frame.setIdentity();
    return true;
  }
  try {
    odom_from_frame = tf2::transformToEigen(tf_buffer_.lookupTransform(odom_frame_, frame, ros::Time(0)));
    return true;
  } catch (const tf2::TransformException&) {
    return false;
  }
}

void ControllerHostRos::answer(GoalHandle& handle, StatusCode code, const std::string& message, std::size_t steps,
                               const std::array<Eigen::Isometry3d, 2>& soles) {
  ExecuteFootstepsResult result;
  result.status.code = static_cast<std::uint8_t>(code);
  result.status.message = printableText(message);
  result.steps_completed = static_cast<std::uint32_t>(steps);
  const ros::Time stamp = ros::Time::now();
  result.left_sole = poseMsg(soles[0], odom_frame_, stamp);
  result.right_sole = poseMsg(soles[1], odom_frame_, stamp);
  const unsigned state = handle.getGoalStatus().status;
  if (state == actionlib_msgs::GoalStatus::PENDING || state == actionlib_msgs::GoalStatus::RECALLING)
    handle.setAccepted(result.status.message);
  if (code == StatusCode::kOk) {
    handle.setSucceeded(result, result.status.message);
  } else if (code == StatusCode::kPreempted) {
    handle.setCanceled(result, result.status.message);
  } else {
    handle.setAborted(result, result.status.message);
  }
}

std::uint64_t ControllerHostRos::startGoal(const ExecuteFootstepsGoal& goal, Outcome& status) {
  const auto refuse = [&status](StatusCode code, std::string message) {
    status = {code, std::move(message)};
    return std::uint64_t{0};
  };
  // The count first, before any per-step work (the host checks it again).
  const std::size_t n = goal.footsteps.footsteps.size();
  const std::size_t max_footsteps = host_->parameters().max_footsteps;
  if (n == 0) return refuse(StatusCode::kInvalidArgument, "no footsteps");
  if (n > max_footsteps)
    return refuse(StatusCode::kInvalidArgument,
                  std::to_string(n) + " footsteps; at most " + std::to_string(max_footsteps) + " per goal");
  const std::string& frame = goal.footsteps.header.frame_id;
  Eigen::Isometry3d odom_from_frame;
  if (!toOdom(frame, odom_from_frame))
    return refuse(StatusCode::kUnknownFrame, "no transform from '" + frame + "' to '" + odom_frame_ + "'");
  std::vector<control::Footstep> steps;
  steps.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Footstep& f = goal.footsteps.footsteps[i];
    if (f.leg != Footstep::LEFT && f.leg != Footstep::RIGHT)
      return refuse(StatusCode::kInvalidArgument, "footstep " + std::to_string(i) + ": leg must be LEFT (0) or RIGHT (1)");
    if (!finitePose(f.pose))
      return refuse(StatusCode::kInvalidArgument,
                    "footstep " + std::to_string(i) + ": pose is not finite or its quaternion not unit");
    Eigen::Isometry3d pose;
    tf2::fromMsg(f.pose, pose);
    steps.push_back({f.leg == Footstep::LEFT ? Leg::kLeft : Leg::kRight, odom_from_frame * pose, f.step_time, f.swing_height});
  }
  // 0 is the controller's default; anything else is the value, which the host checks (NaN, a negative
  // value or one out of range is INVALID_ARGUMENT, not silently the default).
  control::GaitParameters gait = host_->controller().config().gait;
  if (goal.step_time != 0.0) gait.step_time = goal.step_time;
  if (goal.double_support_ratio != 0.0) gait.double_support_ratio = goal.double_support_ratio;
  if (goal.swing_height != 0.0) gait.swing_height = goal.swing_height;
  return host_->walk(steps, gait, &status);
}

void ControllerHostRos::onGoal(GoalHandle handle) {
  const std::array<Eigen::Isometry3d, 2> soles = host_->estimate().sole;
  Outcome status;
  const std::uint64_t id = startGoal(*handle.getGoal(), status);
  if (id == 0) {
    answer(handle, status.code, status.message, 0, soles);  // refused: the walk in progress, if any, goes on
    return;
  }
  handle.setAccepted("queued");
  goals_[id] = handle;
  answerOutcomes();  // a pending goal it replaced ends now
}

void ControllerHostRos::onCancel(GoalHandle handle) {
  for (const auto& [id, goal] : goals_) {
    if (goal != handle) continue;
    // The active goal stops (at once when pending, in double support when walking); a goal that a
    // newer one replaced is stopping already.
    if (id == host_->activeGoal()) host_->cancel();
    break;
  }
  answerOutcomes();
}

void ControllerHostRos::answerOutcomes() {
  while (std::optional<control::WalkOutcome> o = host_->takeOutcome()) {
    const auto it = goals_.find(o->goal);
    if (it == goals_.end()) continue;  // not an action goal
    if (publish_queue_) publish_queue_->flush();
    answer(it->second, o->status.code, o->status.message, o->steps_completed, o->soles);
    goals_.erase(it);
  }
}

void ControllerHostRos::spinOnce() {
  // Most ticks have no callback: isEmpty() is a lock, callAvailable() a thread-local look-up more.
  if (!queue_.isEmpty()) queue_.callAvailable();
  answerOutcomes();
}

void ControllerHostRos::afterTick() {
  ++ticks_;
  if (balancer_) balancer_->afterTick();
  const double time = host_->robotTime();
  if (time < last_time_) server_->clockRestarted();  // a reset: the host ended its goals already
  last_time_ = time;
  spinOnce();
  // Feedback per landed step, to the goal the controller walks (a replaced one until it stands).
  const std::uint64_t walking = host_->walkingGoal();
  if (walking != feedback_goal_) {
    feedback_goal_ = walking;
    feedback_sent_ = 0;
  }
  const auto it = goals_.find(walking);
  if (it != goals_.end()) {
    const std::vector<control::StepResult>& results = host_->controller().stepResults();
    if (publish_queue_ && feedback_sent_ < results.size()) publish_queue_->flush();
    while (feedback_sent_ < results.size()) {
      ExecuteFootstepsFeedback feedback;
      const control::StepResult& r = results[feedback_sent_++];
      feedback.step_index = static_cast<std::uint32_t>(r.index);
      feedback.step_count = static_cast<std::uint32_t>(host_->controller().stepCount());
      feedback.position_error = r.position_error;
      feedback.yaw_error = r.yaw_error;
      it->second.publishFeedback(feedback);
    }
  }
  if (ticks_ % tf_every_ == 0) publishTransforms();
  if (ticks_ % balance_every_ == 0) publishBalance();
}

void ControllerHostRos::onStance(const StanceCommand::ConstPtr& message) {
  Eigen::Isometry3d odom_from_frame;
  if (!toOdom(message->header.frame_id, odom_from_frame)) {
    ROS_WARN_THROTTLE_NAMED(1.0, "controller_host", "stance command in unknown frame '%s'", message->header.frame_id.c_str());
    return;
  }
  control::StanceTarget target;
  target.cog = odom_from_frame * Eigen::Vector3d(message->cog.x, message->cog.y, message->cog.z);
  if (message->cog.z == 0.0) target.cog.z() = host_->controller().output().target.cog.z();
  if (message->swing_leg == Footstep::LEFT || message->swing_leg == Footstep::RIGHT) {
    if (!finitePose(message->swing_sole)) {
      ROS_WARN_THROTTLE_NAMED(1.0, "controller_host", "stance command with an invalid swing sole pose");
      return;
    }
    target.swing_leg = message->swing_leg == Footstep::LEFT ? Leg::kLeft : Leg::kRight;
    Eigen::Isometry3d sole;
    tf2::fromMsg(message->swing_sole, sole);
    target.swing_sole = odom_from_frame * sole;
  } else if (message->swing_leg != StanceCommand::NONE) {
    ROS_WARN_THROTTLE_NAMED(1.0, "controller_host", "stance command with swing_leg %d (LEFT, RIGHT or NONE)", message->swing_leg);
    return;
  }
  target.max_linear_velocity = message->max_linear_velocity;
  target.max_angular_velocity = message->max_angular_velocity;
  const Outcome status = host_->stance(target);
  if (!status.isOk()) ROS_WARN_THROTTLE_NAMED(1.0, "controller_host", "stance command refused: %s", status.message.c_str());
}

void ControllerHostRos::publishTransforms() {
  if (!host_->estimate().valid || !std::isfinite(host_->measured().time)) return;
  // Stamped with the sample it was estimated from: ros::Time::now() follows /clock, which can lag
  // the robot's own time and would repeat stamps.
  const ros::Time stamp(host_->measured().time);
  const Eigen::Isometry3d base = host_->estimate().base;
  const auto send = [this, stamp, base] {
    geometry_msgs::TransformStamped t = tf2::eigenToTransform(base);
    t.header.stamp = stamp;
    t.header.frame_id = odom_frame_;
    t.child_frame_id = base_frame_;
    tf_broadcaster_.sendTransform(t);
  };
  if (publish_queue_) {
    publish_queue_->post(send);
  } else {
    send();
  }
}

void ControllerHostRos::publishBalance() {
  if (zmp_pub_.getNumSubscribers() == 0 && polygon_pub_.getNumSubscribers() == 0) return;
  const control::BalanceState& balance = host_->controller().output().balance;
  const ros::Time stamp = ros::Time::now();
  if (balance.valid) {
    geometry_msgs::PointStamped zmp;
    zmp.header.frame_id = odom_frame_;
    zmp.header.stamp = stamp;
    zmp.point.x = balance.zmp.x();
    zmp.point.y = balance.zmp.y();
    zmp.point.z = balance.zmp.z();
    zmp_pub_.publish(zmp);
  }
  geometry_msgs::PolygonStamped polygon;
  polygon.header.frame_id = odom_frame_;
  polygon.header.stamp = stamp;
  for (const Eigen::Vector2d& v : balance.support_polygon) {
    geometry_msgs::Point32 p;
    p.x = static_cast<float>(v.x());
    p.y = static_cast<float>(v.y());
    p.z = static_cast<float>(balance.zmp.z());
    polygon.polygon.points.push_back(p);
  }
  polygon_pub_.publish(polygon);
}

}  // namespace safe_locomotion
