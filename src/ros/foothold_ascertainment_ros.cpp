#include "safe_locomotion/ros/foothold_ascertainment_ros.hpp"

#include <safe_locomotion/AscertainmentSample.h>
#include <safe_locomotion/BalancerCommand.h>
#include <safe_locomotion/Footstep.h>
#include <safe_locomotion/RecordTrial.h>
#include <safe_locomotion/StanceCommand.h>
#include <safe_locomotion/Status.h>
#include <tf2_eigen/tf2_eigen.h>

#include <chrono>
#include <cmath>

namespace safe_locomotion {
namespace {

AscertainFootholdResult refusal(StatusCode code, const std::string& message) {
  AscertainFootholdResult r;
  r.status.code = static_cast<std::uint8_t>(code);
  r.status.message = message;
  return r;
}

StanceCommand stanceMsg(const control::StanceTarget& t) {
  StanceCommand s;
  s.cog.x = t.cog.x();
  s.cog.y = t.cog.y();
  s.cog.z = t.cog.z();
  const std::uint8_t leg = !t.swing_leg ? static_cast<std::uint8_t>(StanceCommand::NONE)
                          : static_cast<std::uint8_t>(*t.swing_leg == Leg::kLeft ? Footstep::LEFT : Footstep::RIGHT);
  s.swing_leg = leg;
  s.swing_sole = tf2::toMsg(t.swing_sole);
  s.max_linear_velocity = t.max_linear_velocity;
  s.max_angular_velocity = t.max_angular_velocity;
  return s;
}

}  // namespace

FootholdAscertainmentRos::FootholdAscertainmentRos(ros::NodeHandle private_nh) : private_nh_(private_nh) {
  std::string config_path, envelope_path, left_wrench, right_wrench, fallen_topic;
  private_nh_.param<std::string>("config", config_path, "");
  private_nh_.param<std::string>("footstep_model", envelope_path, "");
  private_nh_.param<std::string>("odom_frame", odom_frame_, "odom");
  private_nh_.param<std::string>("left_sole_frame", sole_frames_[0], "l_sole");
  private_nh_.param<std::string>("right_sole_frame", sole_frames_[1], "r_sole");
  private_nh_.param<std::string>("left_wrench_topic", left_wrench, "lfsensor");
  private_nh_.param<std::string>("right_wrench_topic", right_wrench, "rfsensor");
  private_nh_.param<std::string>("fallen_topic", fallen_topic, "chidori_sim/fallen");
  private_nh_.param<std::string>("record_service", record_service_, "safety_cost_db/record_trial");
  private_nh_.param("update_rate", update_rate_, 100.0);
  private_nh_.param("feedback_rate", feedback_rate_, 10.0);
  private_nh_.param("record_rate", record_rate_, 200.0);
  private_nh_.param("wrench_timeout", wrench_timeout_, 1.0);
  private_nh_.param("record_timeout", record_timeout_, 5.0);
  private_nh_.param("loaded_force", loaded_force_, 50.0);
  const auto bad = [](double v, double lo, double hi) { return !std::isfinite(v) || v < lo || v > hi; };
  if (bad(update_rate_, 10.0, 2000.0) || bad(feedback_rate_, 10.0, 1000.0) || bad(record_rate_, 50.0, 10000.0) || bad(wrench_timeout_, 0.01, 10.0) ||
      bad(record_timeout_, 0.1, 60.0) || bad(loaded_force_, 1.0, 1000.0)) {
    ROS_ERROR_NAMED("foothold_ascertainment",
                    "parameters out of range: update_rate [10, 2000] Hz, feedback_rate [10, 1000] Hz, record_rate [50, 10000] Hz, wrench_timeout "
                    "[0.01, 10] s, record_timeout [0.1, 60] s, loaded_force [1, 1000] N");
    return;
  }
  try {
    if (!config_path.empty()) control::loadAscertainmentConfig(config_path, config_);
    if (!envelope_path.empty()) robot::loadStepEnvelope(envelope_path, envelope_);
    motion_ = std::make_unique<control::AscertainmentMotion>(config_.motion, config_.balancer, envelope_, config_.estimator);
  } catch (const std::exception& e) {
    ROS_ERROR_NAMED("foothold_ascertainment", "not started: %s", e.what());
    return;
  }
  command_pub_ = nh_.advertise<BalancerCommand>("balancer_command", 20);
  series_pub_ = private_nh_.advertise<AscertainmentSample>("time_series", 2000);
  wrench_subs_[0] = nh_.subscribe<geometry_msgs::WrenchStamped>(
      left_wrench, 2000, [this](const geometry_msgs::WrenchStamped::ConstPtr& m) { onWrench(0, m); });
  wrench_subs_[1] = nh_.subscribe<geometry_msgs::WrenchStamped>(
      right_wrench, 2000, [this](const geometry_msgs::WrenchStamped::ConstPtr& m) { onWrench(1, m); });
  balancer_sub_ = nh_.subscribe("balancer_state", 2000, &FootholdAscertainmentRos::onBalancer, this);
  fallen_sub_ = nh_.subscribe(fallen_topic, 1, &FootholdAscertainmentRos::onFallen, this);
  service_ = private_nh_.advertiseService("ascertain_foothold", &FootholdAscertainmentRos::onService, this);
  server_ = std::make_unique<Server>(private_nh_, "ascertain_foothold", false);
  server_->registerGoalCallback([this] { onGoal(); });
  server_->registerPreemptCallback([this] { onPreempt(); });
  server_->start();
  timer_ = nh_.createTimer(ros::Duration(1.0 / update_rate_), &FootholdAscertainmentRos::onTimer, this);
  // dynamic_reconfigure starts from the loaded configuration, not from the .cfg defaults.
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<FootholdAscertainmentConfig>>(reconfigure_mutex_, private_nh_);
  FootholdAscertainmentConfig tunables = FootholdAscertainmentConfig::__getDefault__();
  copyTunables(config_, &tunables);
  reconfigure_->updateConfig(tunables);
  reconfigure_->setCallback([this](FootholdAscertainmentConfig& c, std::uint32_t level) { onReconfigure(c, level); });
  diagnostics_.setHardwareID("foothold_ascertainment");
  diagnostics_.add("ascertainment", this, &FootholdAscertainmentRos::diagnose);
  configured_ = true;
}

void FootholdAscertainmentRos::onWrench(std::size_t leg, const geometry_msgs::WrenchStamped::ConstPtr& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double f = message->wrench.force.z;
  if (!std::isfinite(f)) return;
  last_force_[leg] = f;
  last_wrench_[leg] = message->header.stamp;
  if (f < loaded_force_) unloaded_since_[leg] = message->header.stamp;
  ++wrench_count_;
  if (motion_->active() && leg == index(swing_)) {
    wrenches_[leg].push_back(*message);
    if (wrenches_[leg].size() > 20000) wrenches_[leg].pop_front();
  }
}

void FootholdAscertainmentRos::onBalancer(const BalancerState::ConstPtr& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  balancer_ = *message;
  have_balancer_ = true;
}

void FootholdAscertainmentRos::onFallen(const std_msgs::Bool::ConstPtr& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  fallen_ = message->data;
}

bool FootholdAscertainmentRos::soleInOdom(std::size_t leg, const ros::Time& stamp, Eigen::Isometry3d& pose) const {
  try {
    pose = tf2::transformToEigen(tf_buffer_.lookupTransform(odom_frame_, sole_frames_[leg], stamp));
    return true;
  } catch (const tf2::TransformException&) {
    return false;
  }
}

bool FootholdAscertainmentRos::start(const AscertainFootholdGoal& goal, AscertainFootholdResult& result) {
  if (motion_->active() || job_) {
    result = refusal(StatusCode::kBusy, "an ascertainment is in progress");
    return false;
  }
  const ros::Time now = ros::Time::now();
  if (goal.target.leg != Footstep::LEFT && goal.target.leg != Footstep::RIGHT) {
    result = refusal(StatusCode::kInvalidArgument, "target.leg must be LEFT or RIGHT");
    return false;
  }
  Eigen::Isometry3d target_in_frame;
  const geometry_msgs::Pose& p = goal.target.pose;
  const double values[] = {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
  for (double v : values) {
    if (!std::isfinite(v)) {
      result = refusal(StatusCode::kInvalidArgument, "target pose is not finite");
      return false;
    }
  }
  const double qn = std::sqrt(p.orientation.x * p.orientation.x + p.orientation.y * p.orientation.y +
                              p.orientation.z * p.orientation.z + p.orientation.w * p.orientation.w);
  if (std::abs(qn - 1.0) > 1e-3) {
    result = refusal(StatusCode::kInvalidArgument, "target orientation is not a unit quaternion");
    return false;
  }
  tf2::fromMsg(p, target_in_frame);
  Eigen::Isometry3d odom_from_frame = Eigen::Isometry3d::Identity();
  const std::string frame = goal.header.frame_id.empty() ? odom_frame_ : goal.header.frame_id;
  try {
    odom_from_frame = tf2::transformToEigen(tf_buffer_.lookupTransform(odom_frame_, frame, ros::Time(0)));
  } catch (const tf2::TransformException& e) {
    result = refusal(StatusCode::kUnknownFrame, std::string("cannot transform the target to ") + odom_frame_ + ": " + e.what());
    return false;
  }
  control::AscertainmentStart s;
  s.time = now.toSec();
  std::array<Eigen::Isometry3d, 2> tf_soles;
  for (std::size_t leg = 0; leg < 2; ++leg) {
    if (!soleInOdom(leg, ros::Time(0), tf_soles[leg])) {
      result = refusal(StatusCode::kRobotNotReady, "no tf for the sole frame " + sole_frames_[leg]);
      return false;
    }
  }
  const bool fresh = (now - last_wrench_[0]).toSec() < wrench_timeout_ && (now - last_wrench_[1]).toSec() < wrench_timeout_;
  const bool loaded = (now - unloaded_since_[0]).toSec() > 0.5 && (now - unloaded_since_[1]).toSec() > 0.5;
  if (!fresh) {
    result = refusal(StatusCode::kRobotNotReady, "no fresh F/T readings from both feet");
    return false;
  }
  if (!have_balancer_) {
    result = refusal(StatusCode::kRobotNotReady, "no balancer_state from the driver's controller host");
    return false;
  }
  if (balancer_.aborted || balancer_.phase != BalancerCommand::IDLE) {
    result = refusal(StatusCode::kRobotNotReady, "the driver's balancer is not idle");
    return false;
  }
  // The soles as the controller estimates them on the ground (its stance targets mean that): tf's
  // sole frames come from the encoders alone and sit a leg's compliance higher under load.
  tf2::fromMsg(balancer_.left_sole, s.soles[0]);
  tf2::fromMsg(balancer_.right_sole, s.soles[1]);
  s.standing = loaded;  // both feet carry load for 0.5 s: at rest in double support
  s.fallen = fallen_;
  // The COG target between the feet; z 0 keeps the driver's current height.
  s.cog = Eigen::Vector3d(0.5 * (s.soles[0].translation().x() + s.soles[1].translation().x()),
                          0.5 * (s.soles[0].translation().y() + s.soles[1].translation().y()), 0.0);
  control::AscertainmentRequest request;
  request.swing_leg = goal.target.leg == Footstep::LEFT ? Leg::kLeft : Leg::kRight;
  request.target = odom_from_frame * target_in_frame;
  request.method = config_.method;
  request.swing_height = goal.target.swing_height;
  const Outcome o = motion_->start(request, s);
  if (!o.isOk()) {
    result = refusal(o.code, o.message);
    return false;
  }
  swing_ = request.swing_leg;
  // P_z's reference: the support sole's tf height now (a constant: only differences enter Eq. 5).
  support_ground_ = tf_soles[index(otherLeg(swing_))].translation().z();
  wrenches_[0].clear();
  wrenches_[1].clear();
  last_recorded_ = ros::Time(0);
  job_ = std::make_shared<Job>();
  job_->goal = goal;
  job_->goal.target.pose = tf2::toMsg(request.target);
  job_->goal.header.frame_id = odom_frame_;
  last_feedback_ = ros::Time(std::max(0.0, now.toSec() - 1.0));
  ROS_INFO_NAMED("foothold_ascertainment", "ascertaining '%s' with the %s leg (%s)", goal.target.material.c_str(),
                 swing_ == Leg::kLeft ? "left" : "right", control::toString(request.method));
  return true;
}

void FootholdAscertainmentRos::send(double time, bool has_stance, const control::StanceTarget& stance, bool has_balancer,
                                    const control::BalancerCommand& balancer) {
  BalancerCommand m;
  m.header.stamp = ros::Time(std::max(0.0, time));
  m.header.frame_id = odom_frame_;
  m.has_stance = has_stance;
  if (has_stance) m.stance = stanceMsg(stance);
  m.has_balancer = has_balancer;
  m.phase = static_cast<std::uint8_t>(balancer.phase);
  m.method = static_cast<std::uint8_t>(balancer.method);
  m.reference_force = balancer.reference_force;
  m.release_time = balancer.release_time;
  if (has_balancer && balancer.parameters) {
    const control::BalancerParameters& p = *balancer.parameters;
    m.has_parameters = true;
    m.gain = p.force.gain;
    m.update_rate = p.force.update_rate;
    m.max_force = p.force.max_force;
    m.contact_threshold = p.contact_threshold;
    m.stepping_amount = p.stepping.reference_amount;
    m.stepping_tolerance = p.stepping.tolerance;
    const control::ZmpMargins* margins[3] = {&p.zmp.forward, &p.zmp.backward, &p.zmp.sideways};
    for (std::size_t i = 0; i < 3; ++i) {
      m.zmp_limit[i] = margins[i]->limit;
      m.front_margin[i] = margins[i]->front_margin;
      m.rear_margin[i] = margins[i]->rear_margin;
      m.max_stride[i] = margins[i]->max_stride;
    }
  }
  command_pub_.publish(m);
}

void FootholdAscertainmentRos::onTimer(const ros::TimerEvent&) {
  std::shared_ptr<Job> finished;
  std::optional<AscertainFootholdGoal> goal;
  bool preempt = false;
  {
    std::lock_guard<std::mutex> lock(goal_mutex_);
    goal.swap(pending_goal_);
    preempt = preempt_requested_;
    preempt_requested_ = false;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    diagnostics_.update();
    if (goal) {
      AscertainFootholdResult refused;
      if (!start(*goal, refused)) {
        server_->setAborted(refused, refused.status.message);
      } else {
        from_action_ = true;
      }
    }
    if (preempt && from_action_ && motion_->active()) motion_->cancel(ros::Time::now().toSec());
    if (!job_ || !motion_->active()) return;
    const ros::Time now = ros::Time::now();
    const std::size_t leg = index(swing_);
    // Every F/T sample of the pressing foot, with the sole's height from tf at its stamp.
    double position = std::nan("");
    while (!wrenches_[leg].empty()) {
      const geometry_msgs::WrenchStamped& w = wrenches_[leg].front();
      if (!last_recorded_.isZero() && w.header.stamp < last_recorded_ + ros::Duration(1.0 / record_rate_ - 1e-6)) {
        wrenches_[leg].pop_front();  // between two recorded samples (~record_rate)
        continue;
      }
      Eigen::Isometry3d sole;
      if (!soleInOdom(leg, w.header.stamp, sole)) {
        // tf has not caught up with this sample yet (a loaded machine delays robot_state_publisher):
        // keep it for the next update; drop it only once tf's newest data are well past its stamp.
        ros::Time newest;
        try {
          newest = tf_buffer_.lookupTransform(odom_frame_, sole_frames_[leg], ros::Time(0)).header.stamp;
        } catch (const tf2::TransformException&) {
        }
        if (!newest.isZero() && newest > w.header.stamp + ros::Duration(0.5)) {
          wrenches_[leg].pop_front();
          continue;
        }
        break;
      }
      position = sole.translation().z() - support_ground_;
      control::AscertainmentSample s;
      s.time = w.header.stamp.toSec();
      s.force = w.wrench.force.z;
      s.position = position;
      s.reference_force = balancer_.reference_force;
      s.zmp_offset = Eigen::Vector2d(balancer_.zmp_offset.x, balancer_.zmp_offset.y);
      motion_->record(s, balancer_.zmp_valid);
      last_recorded_ = w.header.stamp;
      AscertainmentSample out;
      out.header = w.header;
      out.stage = static_cast<std::uint8_t>(motion_->stage());
      out.force_z = s.force;
      out.position_z = s.position;
      out.reference_force = s.reference_force;
      out.zmp_offset.x = s.zmp_offset.x();
      out.zmp_offset.y = s.zmp_offset.y();
      series_pub_.publish(out);
      wrenches_[leg].pop_front();
    }
    // A stopped F/T stream during the motion is the controller host's abort (within its sensor_timeout
    // of the robot's clock): this node's own view of the stream lags by its callback queue, more so
    // when the machine is loaded, so it only checks the streams before it starts.
    control::MotionInput in;
    in.time = now.toSec();
    in.force = last_force_[leg];
    in.position = position;
    in.fallen = fallen_;
    in.balancer_aborted = balancer_.aborted;
    in.balancer_abort = {static_cast<StatusCode>(balancer_.abort.code), balancer_.abort.message};
    in.reference_force = balancer_.reference_force;
    const control::MotionOutput& out = motion_->update(in);
    if (out.stance_changed || out.balancer_changed)
      ROS_DEBUG_NAMED("foothold_ascertainment", "t %.3f stage %s: stance %d (cog %.3f %.3f %.3f, swing %d z %.4f) balancer %d", now.toSec(),
                      control::toString(out.stage), out.stance_changed, out.stance.cog.x(), out.stance.cog.y(), out.stance.cog.z(),
                      out.stance.swing_leg ? static_cast<int>(*out.stance.swing_leg) : -1, out.stance.swing_sole.translation().z(),
                      out.balancer_changed ? static_cast<int>(out.balancer.phase) : -1);
    if (out.stance_changed || out.balancer_changed)
      send(out.command_time, out.stance_changed, out.stance, out.balancer_changed, out.balancer);
    if (out.has_next) send(out.next.time, out.next.has_stance, out.next.stance, out.next.has_balancer, out.next.balancer);
    const ros::Duration period(1.0 / feedback_rate_);
    if (from_action_ && server_->isActive() && now >= last_feedback_ + period) {
      // On a fixed schedule (the timer's ticks do not fall on it exactly); catch up after a stall.
      last_feedback_ = now - last_feedback_ > period * 2.0 ? now : last_feedback_ + period;
      AscertainFootholdFeedback f;
      f.stage = static_cast<std::uint8_t>(std::min<int>(7, static_cast<int>(out.stage)));
      f.stage_name = control::toString(out.stage);
      f.stage_progress = out.progress;
      f.force_z = in.force;
      f.position_z = std::isfinite(position) ? position : 0.0;
      f.reference_force = in.reference_force;
      server_->publishFeedback(f);
    }
    if (!motion_->active()) {
      finish();
      finished = job_;
    }
  }
  if (!finished) return;
  // Record outside the lock (a service call); an aborted trial never is.
  AscertainmentResult& r = finished->result.result;
  if (finished->goal.record && finished->result.status.code == Status::OK) {
    RecordTrial srv;
    srv.request.label = finished->goal.target.material;
    srv.request.foothold = r.trial.foothold;
    srv.request.delta_force = r.trial.delta_force;
    srv.request.delta_position = r.trial.delta_position;
    srv.request.stiffness = 0.0;
    srv.request.source = "ascertainment";
    ros::ServiceClient client = nh_.serviceClient<RecordTrial>(record_service_);
    if (!client.waitForExistence(ros::Duration(record_timeout_)) || !client.call(srv)) {
      ROS_WARN_NAMED("foothold_ascertainment", "could not record the trial: %s unavailable", record_service_.c_str());
    } else if (srv.response.status.code != Status::OK) {
      ROS_WARN_NAMED("foothold_ascertainment", "record_trial refused the trial: %s", srv.response.status.message.c_str());
    } else {
      r.trial = srv.response.trial;
      r.recorded = true;
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  finished->done = true;
  if (from_action_ && server_->isActive()) {
    if (finished->result.status.code == Status::PREEMPTED) server_->setPreempted(finished->result);
    else if (finished->result.status.code == Status::OK) server_->setSucceeded(finished->result);
    else server_->setAborted(finished->result, finished->result.status.message);
  }
  job_.reset();
  from_action_ = false;
  finished_.notify_all();
}

void FootholdAscertainmentRos::finish() {
  const control::AscertainmentOutcome& o = motion_->outcome();
  AscertainFootholdResult& res = job_->result;
  res.status.code = static_cast<std::uint8_t>(o.status.code);
  res.status.message = o.status.message;
  AscertainmentResult& r = res.result;
  r.trial.stamp = ros::Time::now();
  r.trial.label = job_->goal.target.material;
  r.trial.foothold.header.frame_id = odom_frame_;
  r.trial.foothold.header.stamp = r.trial.stamp;
  r.trial.foothold.pose = job_->goal.target.pose;
  r.trial.delta_force = o.estimate.delta_force;
  r.trial.delta_position = o.estimate.delta_position;
  r.trial.stiffness = o.estimate.stiffness;
  r.trial.safety_cost = o.safety_cost;
  r.trial.source = "ascertainment";
  r.contact_threshold = o.contact_threshold;
  r.force_converged = o.estimate.force_converged;
  r.position_begin = o.estimate.position_begin;
  r.position_end = o.estimate.position_end;
  r.position_converged = o.estimate.position_converged;
  r.max_reference_force = o.max_reference_force;
  r.max_zmp_offset = o.max_zmp_offset;
  r.stage_durations.assign(o.stage_durations.begin(), o.stage_durations.end());
  r.recorded = false;
  ROS_INFO_NAMED("foothold_ascertainment", "'%s': %s (k %.4g N/m, c_s %.2f)", r.trial.label.c_str(),
                 statusName(o.status.code), o.estimate.stiffness, o.safety_cost);
}

bool FootholdAscertainmentRos::onService(AscertainFoothold::Request& request, AscertainFoothold::Response& response) {
  std::shared_ptr<Job> job;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    AscertainFootholdGoal goal;
    goal.header = request.header;
    goal.target = request.target;
    goal.record = request.record;
    AscertainFootholdResult refused;
    if (!start(goal, refused)) {
      response.status = refused.status;
      response.result = refused.result;
      return true;
    }
    job = job_;
    // Wait for the motion (on ROS time: minutes of simulated time at most; wall time bounds it too).
    finished_.wait_for(lock, std::chrono::minutes(30), [&job] { return job->done; });
  }
  if (!job->done) {
    response.status.code = Status::TIMEOUT;
    response.status.message = "the ascertainment did not finish in 30 min";
    return true;
  }
  response.status = job->result.status;
  response.result = job->result.result;
  return true;
}

void FootholdAscertainmentRos::onGoal() {
  const AscertainFootholdGoalConstPtr goal = server_->acceptNewGoal();
  std::lock_guard<std::mutex> lock(goal_mutex_);
  pending_goal_ = *goal;
  preempt_requested_ = false;
}

void FootholdAscertainmentRos::onPreempt() {
  std::lock_guard<std::mutex> lock(goal_mutex_);
  preempt_requested_ = true;
}

void FootholdAscertainmentRos::copyTunables(const control::AscertainmentConfig& c, FootholdAscertainmentConfig* t) {
  t->gain = c.balancer.force.gain;
  t->max_force = c.balancer.force.max_force;
  t->contact_threshold = c.balancer.contact_threshold;
  t->stepping_amount = c.motion.stepping_amount;
  t->step_on_time = c.motion.step_on_time;
  t->wait_time = c.motion.wait_time;
  t->check_time = c.motion.check_time;
  t->step_off_time = c.motion.step_off_time;
  t->forward_limit = c.balancer.zmp.forward.limit;
  t->forward_front_margin = c.balancer.zmp.forward.front_margin;
  t->forward_rear_margin = c.balancer.zmp.forward.rear_margin;
  t->backward_limit = c.balancer.zmp.backward.limit;
  t->backward_front_margin = c.balancer.zmp.backward.front_margin;
  t->backward_rear_margin = c.balancer.zmp.backward.rear_margin;
  t->sideways_limit = c.balancer.zmp.sideways.limit;
  t->sideways_front_margin = c.balancer.zmp.sideways.front_margin;
  t->sideways_rear_margin = c.balancer.zmp.sideways.rear_margin;
}

void FootholdAscertainmentRos::onReconfigure(FootholdAscertainmentConfig& t, std::uint32_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  control::AscertainmentConfig c = config_;
  c.balancer.force.gain = t.gain;
  c.balancer.force.max_force = t.max_force;
  c.balancer.contact_threshold = t.contact_threshold;
  c.estimator.contact_threshold = t.contact_threshold;
  c.motion.stepping_amount = c.balancer.stepping.reference_amount = t.stepping_amount;
  c.motion.step_on_time = t.step_on_time;
  c.motion.wait_time = t.wait_time;
  c.motion.check_time = t.check_time;
  c.motion.step_off_time = t.step_off_time;
  c.balancer.zmp.forward = {t.forward_front_margin, t.forward_rear_margin, t.forward_limit, c.balancer.zmp.forward.max_stride};
  c.balancer.zmp.backward = {t.backward_front_margin, t.backward_rear_margin, t.backward_limit, c.balancer.zmp.backward.max_stride};
  c.balancer.zmp.sideways = {t.sideways_front_margin, t.sideways_rear_margin, t.sideways_limit, c.balancer.zmp.sideways.max_stride};
  std::string error = motion_->active() ? "an ascertainment is in progress" : control::validate(c);
  if (error.empty()) {
    try {
      auto motion = std::make_unique<control::AscertainmentMotion>(c.motion, c.balancer, envelope_, c.estimator);
      motion_ = std::move(motion);
      config_ = c;
      ROS_INFO_NAMED("foothold_ascertainment", "reconfigured (from the next ascertainment)");
      return;
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  ROS_ERROR_NAMED("foothold_ascertainment", "reconfiguration refused: %s", error.c_str());
  copyTunables(config_, &t);  // dynamic_reconfigure reports the values in force
}

void FootholdAscertainmentRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const ros::Time now = ros::Time::now();
  const double age = std::max((now - last_wrench_[0]).toSec(), (now - last_wrench_[1]).toSec());
  if (!have_balancer_) status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no balancer_state from the driver");
  else if (age > wrench_timeout_) status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "F/T readings are stale");
  else status.summary(diagnostic_msgs::DiagnosticStatus::OK, motion_->active() ? control::toString(motion_->stage()) : "idle");
  status.add("F/T samples received", wrench_count_);
  status.add("newest F/T age [s]", age);
  status.add("fallen", fallen_);
}

}  // namespace safe_locomotion
