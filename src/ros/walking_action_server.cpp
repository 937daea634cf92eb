#include "safe_locomotion/ros/walking_action_server.hpp"

#include "safe_locomotion/ros/chidori_sim_ros.hpp"

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PolygonStamped.h>
#include <safe_locomotion/Footstep.h>
#include <safe_locomotion/Status.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cmath>

namespace safe_locomotion {
namespace {

// The controller starts once the robot has dropped onto its soles [s, simulated].
constexpr double kStartupTime = 0.2;
// A goal waits this long for the robot to come to rest before it is refused [s, simulated].
constexpr double kRestTimeout = 10.0;

geometry_msgs::PoseStamped poseMsg(const Eigen::Isometry3d& pose, const std::string& frame, const ros::Time& stamp) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.header.stamp = stamp;
  p.pose = tf2::toMsg(pose);
  return p;
}

}  // namespace

WalkingActionServer::WalkingActionServer(ros::NodeHandle nh, ros::NodeHandle private_nh, ChidoriSimRos& driver,
                                         const std::string& urdf_path, const std::string& map_frame,
                                         const std::string& odom_frame)
    : nh_(nh), driver_(driver), urdf_path_(urdf_path), map_frame_(map_frame), odom_frame_(odom_frame) {
  sim::Simulator& simulator = driver_.simulator();
  std::string config_path;
  private_nh.param<std::string>("walking_config", config_path, "");
  try {
    control::WalkingControllerConfig config =
        config_path.empty() ? control::WalkingControllerConfig{} : control::loadWalkingControllerConfig(config_path);
    config.preview.dt = config.stance.dt = simulator.config().time_step;  // one controller tick per physics step
    // The compliance the controller compensates is the simulated robot's own.
    config.compliance.robot_weight = simulator.robotMass() * simulator.config().gravity;
    config.compliance.leg_compliance = 1.0 / simulator.robotStiffness();
    control::BodyModel body;
    body.legs = {control::legGeometryFromUrdf(urdf_path, control::Leg::kLeft),
                 control::legGeometryFromUrdf(urdf_path, control::Leg::kRight)};
    body.cog_in_waist = config.cog_in_waist;
    controller_ = std::make_unique<control::WalkingController>(config, body);
    controller_->setMassModel(control::BodyMassModel::fromUrdf(urdf_path, body.legs));
    for (std::size_t leg = 0; leg < 2; ++leg) {
      for (int j = 0; j < control::kLegJoints; ++j) {
        dof_[leg][j] = simulator.model().dofIndex(body.legs[leg].joint_names[j]);
        if (dof_[leg][j] < 0) throw std::invalid_argument("joint " + body.legs[leg].joint_names[j] + " is not simulated");
      }
    }
  } catch (const std::exception& e) {
    ROS_ERROR("chidori_sim: walking controller not started: %s", e.what());
    return;
  }
  publish_every_ = std::max<std::uint64_t>(1, std::llround(0.02 / simulator.config().time_step));  // 50 Hz
  simulator.setControlHook([this](const sim::RobotState& state, Eigen::VectorXd& q_ref) { tick(state, q_ref); });
  driver_.addStepCallback([this](const sim::Simulator& s) { afterStep(s); });
  zmp_pub_ = nh_.advertise<geometry_msgs::PointStamped>("zmp", 10);
  polygon_pub_ = nh_.advertise<geometry_msgs::PolygonStamped>("support_polygon", 10);
  stance_sub_ = nh_.subscribe("stance_command", 10, &WalkingActionServer::onStance, this);
  server_ = std::make_unique<Server>(nh_, "execute_footsteps", false);
  server_->registerGoalCallback([this] { onGoal(); });
  server_->registerPreemptCallback([this] { onPreempt(); });
  server_->start();
  configured_ = true;
}

control::MeasuredState WalkingActionServer::measure(const sim::RobotState& state) const {
  const sim::Simulator& simulator = driver_.simulator();
  control::MeasuredState m;
  m.time = state.time;
  m.waist_orientation = state.imu.orientation;
  m.waist_angular_velocity = state.imu.angular_velocity;
  const sim::RobotConfig& robot = simulator.config().robot;
  for (std::size_t leg = 0; leg < 2 && leg < robot.force_sensors.size() && leg < state.wrenches.size(); ++leg) {
    for (int j = 0; j < control::kLegJoints; ++j) m.joints[leg][j] = state.q[dof_[leg][j]];
    m.feet[leg].force = state.wrenches[leg].force;
    m.feet[leg].torque = state.wrenches[leg].torque;
    m.feet[leg].sensor_pose = simulator.linkPose(robot.force_sensors[leg].frame);
    m.feet[leg].sole_pose = simulator.linkPose(robot.force_sensors[leg].sole_frame);
    m.feet[leg].sole_size = Eigen::Vector2d(robot.sole.length, robot.sole.width);
  }
  return m;
}

void WalkingActionServer::tick(const sim::RobotState& state, Eigen::VectorXd& q_ref) {
  if (state.time < last_time_) {  // the simulation was reset: start over from the new pose
    controller_ = std::make_unique<control::WalkingController>(controller_->config(), controller_->body());
    controller_->setMassModel(control::BodyMassModel::fromUrdf(urdf_path_, controller_->body().legs));
    if (goal_pending_ || goal_walking_) finish(Status::ROBOT_NOT_READY, "the simulation was reset");
  }
  last_time_ = state.time;
  if (controller_->mode() == control::ControllerMode::kUninitialized) {
    if (state.time < kStartupTime || state.fallen) return;
    const std::string error = controller_->initialize(measure(state));
    if (!error.empty()) {
      ROS_WARN_THROTTLE(5.0, "chidori_sim: walking controller cannot start: %s", error.c_str());
      return;
    }
  }
  const control::ControllerOutput& out = controller_->update(measure(state));
  if (!out.ik_ok) ROS_WARN_THROTTLE(1.0, "chidori_sim: walking target out of reach; holding the joints");
  for (std::size_t leg = 0; leg < 2; ++leg)
    for (int j = 0; j < control::kLegJoints; ++j) q_ref[dof_[leg][j]] = out.joints[leg][j];
}

void WalkingActionServer::onGoal() {
  const auto goal = server_->acceptNewGoal();
  if (goal_pending_ || goal_walking_) {
    finish(Status::BUSY, "a new goal replaced this one");  // SimpleActionServer semantics
  }
  goal_steps_.clear();
  const std::string& frame = goal->footsteps.header.frame_id;
  if (!frame.empty() && frame != map_frame_ && frame != odom_frame_) {
    goal_pending_ = true;  // so that finish() answers it
    finish(Status::UNKNOWN_FRAME, "footsteps must be in '" + map_frame_ + "' or '" + odom_frame_ + "', not '" + frame + "'");
    return;
  }
  for (const Footstep& f : goal->footsteps.footsteps) {
    if (f.leg != Footstep::LEFT && f.leg != Footstep::RIGHT) {
      goal_pending_ = true;
      finish(Status::INVALID_ARGUMENT, "footstep leg must be LEFT (0) or RIGHT (1)");
      return;
    }
    Eigen::Isometry3d pose;
    tf2::fromMsg(f.pose, pose);
    goal_steps_.push_back({f.leg == Footstep::LEFT ? control::Leg::kLeft : control::Leg::kRight, pose});
  }
  control::GaitParameters gait = controller_->config().gait;
  if (goal->step_time > 0.0) gait.step_time = goal->step_time;
  if (goal->double_support_ratio > 0.0) gait.double_support_ratio = goal->double_support_ratio;
  if (goal->swing_height > 0.0) gait.swing_height = goal->swing_height;
  goal_gait_ = gait;
  goal_pending_ = true;
  pending_since_ = driver_.simulator().time();
  feedback_sent_ = 0;
}

void WalkingActionServer::onPreempt() {
  if (goal_walking_) {
    controller_->preempt();  // the result comes when the robot stands in double support
  } else if (goal_pending_) {
    finish(Status::PREEMPTED, "cancelled before the walk started");
  }
}

void WalkingActionServer::finish(std::uint8_t code, const std::string& message) {
  if (!server_->isActive()) {
    goal_pending_ = goal_walking_ = false;
    return;
  }
  ExecuteFootstepsResult result;
  result.status.code = code;
  result.status.message = message;
  result.steps_completed = static_cast<std::uint32_t>(controller_->stepResults().size());
  const ros::Time stamp = ros::Time::now();
  const sim::Simulator& simulator = driver_.simulator();
  const sim::RobotConfig& robot = simulator.config().robot;
  result.left_sole = poseMsg(simulator.linkPose(robot.force_sensors.at(0).sole_frame), map_frame_, stamp);
  result.right_sole = poseMsg(simulator.linkPose(robot.force_sensors.at(1).sole_frame), map_frame_, stamp);
  if (code == Status::OK) {
    server_->setSucceeded(result, message);
  } else if (code == Status::PREEMPTED) {
    server_->setPreempted(result, message);
  } else {
    server_->setAborted(result, message);
  }
  goal_pending_ = goal_walking_ = false;
}

void WalkingActionServer::afterStep(const sim::Simulator& simulator) {
  if (simulator.stepCount() % publish_every_ == 0) publishBalance(simulator);
  if (simulator.fallen() && (goal_pending_ || goal_walking_)) {
    finish(Status::FALL_DETECTED, "the robot fell");
    return;
  }
  if (goal_pending_) {
    if (controller_->atRest()) {
      const std::string error = controller_->walk(goal_steps_, goal_gait_);
      if (!error.empty()) {
        finish(Status::UNREACHABLE_STEP, error);
        return;
      }
      goal_pending_ = false;
      goal_walking_ = true;
    } else if (simulator.time() - pending_since_ > kRestTimeout) {
      finish(Status::ROBOT_NOT_READY, "the robot did not come to rest in double support");
    }
    return;
  }
  if (!goal_walking_) return;
  const std::vector<control::StepResult>& results = controller_->stepResults();
  while (feedback_sent_ < results.size()) {
    ExecuteFootstepsFeedback feedback;
    const control::StepResult& r = results[feedback_sent_++];
    feedback.step_index = static_cast<std::uint32_t>(r.index);
    feedback.step_count = static_cast<std::uint32_t>(controller_->stepCount());
    feedback.position_error = r.position_error;
    feedback.yaw_error = r.yaw_error;
    server_->publishFeedback(feedback);
  }
  if (controller_->mode() != control::ControllerMode::kWalking) {
    if (controller_->preempted()) {
      finish(Status::PREEMPTED, "stopped in double support");
    } else {
      finish(Status::OK, "walked " + std::to_string(results.size()) + " steps");
    }
  }
}

void WalkingActionServer::onStance(const StanceCommand::ConstPtr& message) {
  if (goal_pending_ || goal_walking_) {
    ROS_WARN_THROTTLE(1.0, "chidori_sim: stance command ignored while walking");
    return;
  }
  const std::string& frame = message->header.frame_id;
  if (!frame.empty() && frame != map_frame_ && frame != odom_frame_) {
    ROS_WARN_THROTTLE(1.0, "chidori_sim: stance command in unknown frame '%s'", frame.c_str());
    return;
  }
  control::StanceTarget target;
  target.cog = Eigen::Vector3d(message->cog.x, message->cog.y, message->cog.z);
  if (message->cog.z == 0.0) target.cog.z() = controller_->output().target.cog.z();
  if (message->swing_leg == Footstep::LEFT || message->swing_leg == Footstep::RIGHT) {
    target.swing_leg = message->swing_leg == Footstep::LEFT ? control::Leg::kLeft : control::Leg::kRight;
    tf2::fromMsg(message->swing_sole, target.swing_sole);
  } else if (message->swing_leg != StanceCommand::NONE) {
    ROS_WARN_THROTTLE(1.0, "chidori_sim: stance command with swing_leg %d (LEFT, RIGHT or NONE)", message->swing_leg);
    return;
  }
  target.max_linear_velocity = message->max_linear_velocity;
  target.max_angular_velocity = message->max_angular_velocity;
  const std::string error = controller_->stance(target);
  if (!error.empty()) ROS_WARN_THROTTLE(1.0, "chidori_sim: stance command refused: %s", error.c_str());
}

void WalkingActionServer::publishBalance(const sim::Simulator& simulator) {
  if (zmp_pub_.getNumSubscribers() == 0 && polygon_pub_.getNumSubscribers() == 0) return;
  (void)simulator;
  const control::BalanceState& balance = controller_->output().balance;
  const ros::Time stamp = ros::Time::now();
  if (balance.valid) {
    geometry_msgs::PointStamped zmp;
    zmp.header.frame_id = map_frame_;
    zmp.header.stamp = stamp;
    zmp.point.x = balance.zmp.x();
    zmp.point.y = balance.zmp.y();
    zmp.point.z = balance.zmp.z();
    zmp_pub_.publish(zmp);
  }
  geometry_msgs::PolygonStamped polygon;
  polygon.header.frame_id = map_frame_;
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
