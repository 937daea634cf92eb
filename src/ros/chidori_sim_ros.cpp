// chidori_sim wiring: parameters, publishers, services and the paced stepping loop.
#include "safe_locomotion/ros/chidori_sim_ros.hpp"

#include "safe_locomotion/common/angles.hpp"
#include "safe_locomotion/common/text_check.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>
#include <safe_locomotion/BodyContactArray.h>
#include <safe_locomotion/Status.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/Bool.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <type_traits>

namespace safe_locomotion {
namespace {

geometry_msgs::TransformStamped transformMsg(const Eigen::Isometry3d& t, const std::string& parent,
                                             const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped msg = tf2::eigenToTransform(t);
  msg.header.stamp = stamp;
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  return msg;
}

// Messages quote paths and loader errors, which may hold any byte a request or a file held: valid,
// printable UTF-8 only (a Python client cannot decode anything else).
Status status(std::uint8_t code, const std::string& message) {
  Status s;
  s.code = code;
  s.message = printableText(message);
  return s;
}

std::uint64_t everySteps(double rate, double time_step) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1.0 / (rate * time_step))));
}

sensor_msgs::CameraInfo cameraInfo(const sim::CameraIntrinsics& k, const std_msgs::Header& header) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = k.width;
  info.height = k.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}

}  // namespace

ChidoriSimRos::ChidoriSimRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(std::move(nh)), private_nh_(std::move(private_nh)) {
  if (!loadParams()) return;
  advertise();
  diagnostics_.setHardwareID("chidori_sim");
  diagnostics_.add("simulation", this, &ChidoriSimRos::diagnose);
  rate_wall_ = ros::WallTime::now();
  publishStaticTransforms();
  publishClock();
  publishState();
  // The controller host (execute_footsteps, stance_command, zmp, support_polygon, odom -> base_link);
  // by default hosted when ~walking_config is given. It then owns the joint references.
  bool walking = false;
  private_nh_.param("walking_controller", walking, private_nh_.hasParam("walking_config"));
  if (walking) {
    robot_ = std::make_unique<sim::SimulatedRobot>(*sim_, [this] { host_->tick(); });
    host_ = std::make_unique<ControllerHostRos>(nh_, private_nh_, description_, *robot_, sim_->config().time_step);
    if (!host_->configured()) return;
    host_->publishThrough(&publish_queue_);
    // The localisation prior: the simulator's soles when the controller starts.
    host_->host().setInitialSoles([this] {
      return std::array<Eigen::Isometry3d, 2>{sim_->linkPose(description_.forceSensor(Leg::kLeft).sole_frame),
                                              sim_->linkPose(description_.forceSensor(Leg::kRight).sole_frame)};
    });
  }
  configured_ = true;
  ROS_INFO_STREAM_NAMED("chidori_sim", "chidori_sim: world '" << sim_->scenario().name << "', "
                                                                << sim_->robotMass() << " kg robot, step "
                                                                << sim_->config().time_step << " s, real-time factor "
                                                                << real_time_factor_ << (paused_ ? " (paused)" : ""));
}

bool ChidoriSimRos::loadWorld(const std::string& path, scenario::Scenario& scenario, std::string& error) const {
  try {
    scenario = scenario::loadScenario(path);
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

bool ChidoriSimRos::loadParams() {
  private_nh_.param<std::string>("urdf", urdf_path_, "");
  private_nh_.param<std::string>("robot_config", robot_config_path_, "");
  private_nh_.param<std::string>("sim_config", sim_config_path_, "");
  private_nh_.param<std::string>("world", world_path_, "");
  private_nh_.param("real_time_factor", real_time_factor_, 1.0);
  private_nh_.param("state_rate", state_rate_, 100.0);
  private_nh_.param("sensor_rate", sensor_rate_, 1000.0);
  private_nh_.param("clock_rate", clock_rate_, 200.0);
  private_nh_.param("paused", paused_, false);
  private_nh_.param<std::string>("map_frame", map_frame_, "map");
  private_nh_.param<std::string>("odom_frame", odom_frame_, "odom");
  int seed = -1;
  private_nh_.param("seed", seed, -1);

  const auto fail = [](const std::string& why) {
    ROS_ERROR_STREAM_NAMED("chidori_sim", "chidori_sim: " << why);
    return false;
  };
  if (urdf_path_.empty()) return fail("~urdf (path of urdf/chidori.urdf) is required");
  if (world_path_.empty()) return fail("~world (a config/worlds/*.yaml file) is required");
  if (!(real_time_factor_ >= 0.0) || !std::isfinite(real_time_factor_)) return fail("~real_time_factor must be >= 0");
  for (const auto& [name, rate] : {std::pair<const char*, double>{"state_rate", state_rate_},
                                   {"sensor_rate", sensor_rate_}, {"clock_rate", clock_rate_}}) {
    if (!(rate > 0.0) || !std::isfinite(rate)) return fail(std::string("~") + name + " must be > 0 [Hz]");
  }
  if (seed < -1) return fail("~seed must be >= 0 (or -1: the sim config's)");
  try {
    description_ = robot::loadRobotDescription(urdf_path_, robot_config_path_);
    sim::SimConfig config;
    config.robot = description_.hardware;
    if (!sim_config_path_.empty()) sim::loadSimConfig(sim_config_path_, config);
    if (seed >= 0) config.seed = static_cast<std::uint32_t>(seed);
    scenario::Scenario scenario;
    std::string error;
    if (!loadWorld(world_path_, scenario, error)) return fail(error);
    sim_ = std::make_unique<sim::Simulator>(description_.model, config, std::move(scenario));
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  const double h = sim_->config().time_step;
  state_every_ = everySteps(state_rate_, h);
  sensor_every_ = everySteps(sensor_rate_, h);
  clock_every_ = everySteps(clock_rate_, h);
  return true;
}

void ChidoriSimRos::advertise() {
  // The sensor topics' subscriber counts are asked again only when one connects or disconnects
  // (the callbacks run in this thread's spinOnce); asking each topic by name every state tick cost
  // about 1 % of the stepping thread.
  const ros::SubscriberStatusCallback changed = [this](const ros::SingleSubscriberPublisher&) {
    listeners_changed_ = true;
  };
  const auto sensor = [&](const auto& message, const std::string& topic, std::uint32_t queue) {
    return nh_.advertise<std::decay_t<decltype(message)>>(topic, queue, changed, changed);
  };
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  joint_state_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
  imu_pub_ = sensor(sensor_msgs::Imu(), "imu", 10);
  fallen_pub_ = private_nh_.advertise<std_msgs::Bool>("fallen", 1, true);
  body_contact_pub_ = nh_.advertise<BodyContactArray>("body_contacts", 10);
  for (const sim::ForceSensorConfig& fs : sim_->config().robot.force_sensors) {
    wrench_pubs_.push_back(sensor(geometry_msgs::WrenchStamped(), fs.name, 10));
  }
  for (const sim::CameraConfig& c : sim_->config().robot.cameras) {
    CameraPublishers p;
    p.rgb = sensor(sensor_msgs::Image(), c.name + "/rgb/image_raw", 2);
    p.rgb_info = sensor(sensor_msgs::CameraInfo(), c.name + "/rgb/camera_info", 2);
    p.depth = sensor(sensor_msgs::Image(), c.name + "/depth/image_raw", 2);
    p.depth_info = sensor(sensor_msgs::CameraInfo(), c.name + "/depth/camera_info", 2);
    p.label = sensor(sensor_msgs::Image(), c.name + "/labels/image_raw", 2);
    camera_pubs_.push_back(p);
  }
  published_frames_.assign(sim_->cameraCount(), 0);
  joint_reference_sub_ = nh_.subscribe("joint_references", 10, &ChidoriSimRos::onJointReferences, this);
  reset_srv_ = private_nh_.advertiseService("reset", &ChidoriSimRos::onReset, this);
  step_srv_ = private_nh_.advertiseService("step", &ChidoriSimRos::onStep, this);
  std_msgs::Bool fallen;
  fallen.data = false;
  fallen_pub_.publish(fallen);
}

void ChidoriSimRos::publishStaticTransforms() {
  // Without a hosted controller nothing estimates odometry: map -> odom is the identity and
  // odom -> base_link the simulator's truth (publishState). The links' frames come from
  // robot_state_publisher.
  if (host_) return;
  static_broadcaster_.sendTransform(
      transformMsg(Eigen::Isometry3d::Identity(), map_frame_, odom_frame_, ros::Time(sim_->time())));
}

void ChidoriSimRos::run() {
  pace_wall_start_ = ros::WallTime::now();
  pace_sim_start_ = sim_->time();
  ros::CallbackQueue& callbacks = *ros::getGlobalCallbackQueue();
  while (ros::ok()) {
    if (!callbacks.isEmpty()) ros::spinOnce();  // most steps have no callback: no thread-local look-up
    if (host_) host_->spinOnce();  // goals and cancels also while paused or waiting for the pace
    if (paused_) {
      ros::WallDuration(0.001).sleep();
      pace_wall_start_ = ros::WallTime::now();
      pace_sim_start_ = sim_->time();
      continue;
    }
    if (real_time_factor_ > 0.0) {
      const double ahead = (sim_->time() - pace_sim_start_) / real_time_factor_ -
                           (ros::WallTime::now() - pace_wall_start_).toSec();
      if (ahead > 0.0) {
        ros::WallDuration(std::min(ahead, 0.01)).sleep();
        continue;
      }
    }
    stepOnce();
  }
}

void ChidoriSimRos::stepOnce() {
  // Render only the cameras someone listens to (camera_info alone keeps a camera on too), and build
  // the 1 kHz sensor messages only for topics with subscribers: asked when a subscriber came or went
  // (and once a simulated second besides, should a status callback ever be missed).
  if (listeners_changed_ || sim_->stepCount() % (100 * state_every_) == 0) {
    listeners_changed_ = false;
    for (std::size_t c = 0; c < camera_pubs_.size(); ++c) {
      const CameraPublishers& p = camera_pubs_[c];
      sim_->setCameraActive(c, p.rgb.getNumSubscribers() + p.depth.getNumSubscribers() + p.label.getNumSubscribers() +
                                   p.rgb_info.getNumSubscribers() + p.depth_info.getNumSubscribers() > 0);
    }
    wrench_listened_.resize(wrench_pubs_.size());
    for (std::size_t i = 0; i < wrench_pubs_.size(); ++i) wrench_listened_[i] = wrench_pubs_[i].getNumSubscribers() > 0;
    imu_listened_ = imu_pub_.getNumSubscribers() > 0;
  }
  sim_->step();
  const std::uint64_t n = sim_->stepCount();
  if (n % clock_every_ == 0) publishClock();
  if (n % sensor_every_ == 0) publishSensors();
  if (n % state_every_ == 0) {
    publishState();
    const double wall = (ros::WallTime::now() - rate_wall_).toSec();
    if (wall >= 1.0) {
      measured_rtf_ = (sim_->time() - rate_sim_) / wall;
      rate_wall_ = ros::WallTime::now();
      rate_sim_ = sim_->time();
    }
    diagnostics_.update();
  }
  // Contacts at the state rate, and at once when a new one begins (a brief knock is not missed).
  if (n % state_every_ == 0 || sim_->bodyContactOnsets() != published_onsets_) {
    published_onsets_ = sim_->bodyContactOnsets();
    publishBodyContacts();
  }
  publishCameras();
  if (host_) host_->afterTick();
  if (sim_->fallen() && !fallen_published_) {
    std_msgs::Bool fallen;
    fallen.data = true;
    fallen_pub_.publish(fallen);
    fallen_published_ = true;
    ROS_WARN_STREAM_NAMED("chidori_sim", "chidori_sim: the robot fell at t = " << sim_->time() << " s");
  }
}

void ChidoriSimRos::publishClock() {
  const ros::Time now(sim_->time());
  publish_queue_.post([this, now] {
    rosgraph_msgs::Clock clock;
    clock.clock = now;
    clock_pub_.publish(clock);
  });
}

void ChidoriSimRos::publishState() {
  const ros::Time stamp(sim_->time());
  const sim::RobotModel& model = sim_->model();
  const sim::RobotState& state = sim_->state();
  std::vector<double> position(state.q.data(), state.q.data() + state.q.size());
  std::vector<double> velocity(state.dq.data(), state.dq.data() + state.dq.size());
  publish_queue_.post([this, &model, stamp, position = std::move(position), velocity = std::move(velocity)] {
    sensor_msgs::JointState joints;
    joints.header.stamp = stamp;
    joints.name = model.dofNames();
    joints.position = position;
    joints.velocity = velocity;
    joint_state_pub_.publish(joints);
  });

  // With a hosted controller, odom -> base_link is its estimate and map -> odom the perfect
  // localisation (mapFromOdom: the waist's heading error, the soles' middle where the simulator has
  // it); without one, odom is the truth.
  const std::string& base = description_.hardware.root_link;
  const Eigen::Isometry3d truth = sim_->linkPose(base);
  if (!host_) {
    publish_queue_.post([this, &base, truth, stamp] {
      tf_broadcaster_.sendTransform(transformMsg(truth, odom_frame_, base, stamp));
    });
  } else if (host_->host().estimate().valid) {
    const auto& estimate = host_->host().estimate();
    const std::array<Eigen::Isometry3d, 2> soles{sim_->linkPose(description_.forceSensor(Leg::kLeft).sole_frame),
                                                 sim_->linkPose(description_.forceSensor(Leg::kRight).sole_frame)};
    const Eigen::Isometry3d map_to_odom =
        mapFromOdom(sim_->linkPose(description_.hardware.waist_link), soles, estimate.waist, estimate.sole);
    publish_queue_.post([this, map_to_odom, stamp] {
      tf_broadcaster_.sendTransform(transformMsg(map_to_odom, map_frame_, odom_frame_, stamp));
    });
  }
}

void ChidoriSimRos::publishSensors() {
  const ros::Time stamp(sim_->time());
  const sim::RobotState& state = sim_->state();
  const auto& sensors = sim_->config().robot.force_sensors;
  published_wrench_time_.resize(sensors.size(), -1.0);
  for (std::size_t i = 0; i < sensors.size() && i < state.wrenches.size(); ++i) {
    // A sensor in a dropout sends nothing: its stamp does not advance.
    if (i < state.wrench_time.size() && state.wrench_time[i] <= published_wrench_time_[i]) continue;
    published_wrench_time_[i] = i < state.wrench_time.size() ? state.wrench_time[i] : sim_->time();
    if (i >= wrench_listened_.size() || !wrench_listened_[i]) continue;
    const ros::Time wrench_stamp(published_wrench_time_[i]);
    const sim::Wrench wrench = state.wrenches[i];
    // The simulator's configuration outlives the queue (its last member): its frame names are read there.
    const std::string& frame = sensors[i].frame;
    publish_queue_.post([this, i, &frame, wrench_stamp, wrench] {
      geometry_msgs::WrenchStamped w;
      w.header.stamp = wrench_stamp;
      w.header.frame_id = frame;
      w.wrench.force.x = wrench.force.x();
      w.wrench.force.y = wrench.force.y();
      w.wrench.force.z = wrench.force.z();
      w.wrench.torque.x = wrench.torque.x();
      w.wrench.torque.y = wrench.torque.y();
      w.wrench.torque.z = wrench.torque.z();
      wrench_pubs_[i].publish(w);
    });
  }
  if (!imu_listened_) return;
  sensor_msgs::Imu imu;
  imu.header.stamp = stamp;
  imu.orientation = tf2::toMsg(state.imu.orientation);
  imu.angular_velocity.x = state.imu.angular_velocity.x();
  imu.angular_velocity.y = state.imu.angular_velocity.y();
  imu.angular_velocity.z = state.imu.angular_velocity.z();
  imu.linear_acceleration.x = state.imu.linear_acceleration.x();
  imu.linear_acceleration.y = state.imu.linear_acceleration.y();
  imu.linear_acceleration.z = state.imu.linear_acceleration.z();
  const double gyro_var = std::pow(sim_->config().gyro_noise, 2);
  const double accel_var = std::pow(sim_->config().accel_noise, 2);
  for (int i = 0; i < 3; ++i) {
    imu.angular_velocity_covariance[4 * i] = gyro_var;
    imu.linear_acceleration_covariance[4 * i] = accel_var;
    imu.orientation_covariance[4 * i] = 1e-6;  // ground truth
  }
  const std::string& imu_frame = sim_->config().robot.imu_frame;
  publish_queue_.post([this, &imu_frame, imu]() mutable {
    imu.header.frame_id = imu_frame;
    imu_pub_.publish(imu);
  });
}

void ChidoriSimRos::publishBodyContacts() {
  // While any contact lasts, and once more (empty) when the last one ended.
  const std::vector<sim::BodyContact>& contacts = sim_->bodyContacts();
  if (contacts.empty() && !contacts_published_) return;
  contacts_published_ = !contacts.empty();
  if (body_contact_pub_.getNumSubscribers() == 0) return;
  BodyContactArray msg;
  msg.header.stamp = ros::Time(sim_->time());
  msg.header.frame_id = map_frame_;
  for (const sim::BodyContact& c : contacts) {
    BodyContact m;
    m.link = c.link;
    m.object = c.object;
    m.position.x = c.position.x(), m.position.y = c.position.y(), m.position.z = c.position.z();
    m.force.x = c.force.x(), m.force.y = c.force.y(), m.force.z = c.force.z();
    m.points = static_cast<std::uint32_t>(c.points);
    msg.contacts.push_back(m);
  }
  body_contact_pub_.publish(msg);
}

void ChidoriSimRos::publishCameras() {
  for (std::size_t c = 0; c < sim_->cameraCount(); ++c) {
    const sim::CameraFrame& frame = sim_->cameraFrame(c);
    if (frame.sequence == published_frames_[c]) continue;
    published_frames_[c] = frame.sequence;
    const CameraPublishers& p = camera_pubs_[c];
    std_msgs::Header header;
    header.stamp = ros::Time(frame.stamp);
    header.frame_id = sim_->config().robot.cameras[c].frame;
    header.seq = static_cast<std::uint32_t>(frame.sequence);
    const std::uint32_t w = frame.intrinsics.width;
    const std::uint32_t h = frame.intrinsics.height;
    if (p.rgb.getNumSubscribers() > 0) {
      sensor_msgs::Image rgb;
      rgb.header = header;
      rgb.width = w, rgb.height = h, rgb.encoding = sensor_msgs::image_encodings::RGB8, rgb.step = 3 * w;
      rgb.data = frame.rgb;
      p.rgb.publish(rgb);
    }
    if (p.depth.getNumSubscribers() > 0) {
      sensor_msgs::Image depth;
      depth.header = header;
      depth.width = w, depth.height = h, depth.encoding = sensor_msgs::image_encodings::TYPE_32FC1, depth.step = 4 * w;
      depth.data.resize(depth.step * h);
      std::memcpy(depth.data.data(), frame.depth.data(), depth.data.size());
      p.depth.publish(depth);
    }
    if (p.label.getNumSubscribers() > 0) {
      sensor_msgs::Image label;
      label.header = header;
      label.width = w, label.height = h, label.encoding = sensor_msgs::image_encodings::MONO8, label.step = w;
      label.data = frame.label;
      p.label.publish(label);
    }
    const sensor_msgs::CameraInfo info = cameraInfo(frame.intrinsics, header);
    p.rgb_info.publish(info);
    p.depth_info.publish(info);
  }
}

void ChidoriSimRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  if (sim_->fallen()) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "the robot has fallen; call ~reset");
  } else if (paused_) {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "paused");
  } else if (real_time_factor_ > 0.0 && measured_rtf_ < 0.9 * real_time_factor_) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "slower than the requested real-time factor");
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "running");
  }
  status.add("world", sim_->scenario().name);
  status.add("sim_time [s]", sim_->time());
  status.add("real_time_factor (measured)", measured_rtf_);
  status.add("real_time_factor (requested, 0 = max)", real_time_factor_);
  status.add("camera render time [s]", sim_->cameraSeconds());
  status.add("body contacts (links touching now, soles aside)", sim_->bodyContacts().size());
  status.add("body contacts (begun since the reset)", sim_->bodyContactOnsets());
}

void ChidoriSimRos::onJointReferences(const sensor_msgs::JointState::ConstPtr& message) {
  // All or nothing: a message with one bad entry changes no reference.
  if (message->name.size() != message->position.size()) {
    ROS_WARN_THROTTLE_NAMED(1.0, "chidori_sim", "joint_references: %zu names but %zu positions; ignored",
                            message->name.size(), message->position.size());
    return;
  }
  for (std::size_t i = 0; i < message->name.size(); ++i) {
    if (sim_->model().dofIndex(message->name[i]) < 0 || !std::isfinite(message->position[i])) {
      ROS_WARN_THROTTLE_NAMED(1.0, "chidori_sim", "joint_references: bad entry '%s' = %f; message ignored",
                              message->name[i].c_str(), message->position[i]);
      return;
    }
  }
  for (std::size_t i = 0; i < message->name.size(); ++i) {
    sim_->setJointReference(message->name[i], message->position[i]);
  }
}

bool ChidoriSimRos::onReset(ResetSimulation::Request& request, ResetSimulation::Response& response) {
  const std::string path = request.world.empty() ? world_path_ : request.world;
  scenario::Scenario scenario;
  std::string error;
  if (!loadWorld(path, scenario, error)) {
    // NOT_FOUND for a file that is not there; anything else (a NUL in the path, a directory, a
    // device, a FIFO, a file too large, not a scenario) is the request's fault. The world stays.
    std::error_code exists_error;
    const bool missing = path.find('\0') == std::string::npos && !path.empty() &&
                         !std::filesystem::exists(path, exists_error) && !exists_error;
    response.status = status(missing ? Status::NOT_FOUND : Status::INVALID_ARGUMENT,
                             "cannot load world, previous world kept: " + error);
    return true;
  }
  const std::uint32_t seed = request.seed == 0 ? sim_->config().seed : request.seed;
  try {
    sim_->reset(std::move(scenario), seed);
  } catch (const std::exception& e) {
    response.status = status(Status::INVALID_ARGUMENT, std::string("world rejected, previous world kept: ") + e.what());
    return true;
  }
  world_path_ = path;
  published_frames_.assign(sim_->cameraCount(), 0);
  published_wrench_time_.clear();
  published_onsets_ = 0;
  contacts_published_ = true;  // an empty message tells listeners the old world's contacts ended
  fallen_published_ = false;
  std_msgs::Bool fallen;
  fallen.data = false;
  fallen_pub_.publish(fallen);
  pace_wall_start_ = ros::WallTime::now();
  pace_sim_start_ = sim_->time();
  rate_wall_ = ros::WallTime::now();
  rate_sim_ = sim_->time();
  publishClock();
  publishState();
  publish_queue_.flush();
  response.status = status(Status::OK, "world '" + sim_->scenario().name + "' loaded, seed " + std::to_string(seed));
  return true;
}

bool ChidoriSimRos::onStep(StepSimulation::Request& request, StepSimulation::Response& response) {
  switch (request.command) {
    case StepSimulation::Request::PAUSE:
      paused_ = true;
      response.status = status(Status::OK, "paused");
      break;
    case StepSimulation::Request::RESUME:
      paused_ = false;
      response.status = status(Status::OK, "running");
      break;
    case StepSimulation::Request::STEP:
      if (!paused_) {
        response.status = status(Status::BUSY, "pause the simulation before stepping it");
        break;
      }
      if (request.steps > 600000) {
        response.status = status(Status::INVALID_ARGUMENT, "at most 600000 steps per call");
        break;
      }
      for (std::uint32_t i = 0; i < request.steps; ++i) stepOnce();
      publishClock();
      publish_queue_.flush();  // the reply after the steps' messages, as when they left from here
      response.status = status(Status::OK, "stepped " + std::to_string(request.steps));
      break;
    default:
      response.status = status(Status::INVALID_ARGUMENT, "command must be PAUSE (0), RESUME (1) or STEP (2)");
  }
  response.sim_time = ros::Time(sim_->time());
  return true;
}

}  // namespace safe_locomotion
