// ODE simulation of the robot (from its URDF) in a scenario: soft per-material contacts under a
// fixed grid of sole points, velocity-motor position servos, F/T sensors from joint feedback, IMU,
// fall detection and ray-cast RGBD cameras. ROS-free; deterministic for a given scenario and seed.
#pragma once

#include "safe_locomotion/robot/robot_interface.hpp"
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/body_contact.hpp"
#include "safe_locomotion/sim/camera.hpp"
#include "safe_locomotion/sim/robot_model.hpp"
#include "safe_locomotion/sim/sim_config.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <vector>

namespace safe_locomotion::sim {

using robot::ImuReading;
using robot::Wrench;

/// What the robot's own sensors report after a step (the controller's input).
struct RobotState {
  double time{0.0};                ///< simulated time [s]
  Eigen::VectorXd q;               ///< joint positions, RobotModel::dofNames() order [rad]
  Eigen::VectorXd dq;              ///< joint velocities [rad/s]
  std::vector<Wrench> wrenches;    ///< per RobotConfig::force_sensors, in the sensor frame, on the leg
  /// When each wrench was sampled [s]: `time`, except for a sensor in a dropout, whose wrench and
  /// stamp hold (a driver publishes a wrench only when its stamp advanced).
  std::vector<double> wrench_time;
  ImuReading imu;
  bool fallen{false};
};

/// Called once per physics step before the step, with the sensors of the previous step; it may
/// change the joint position references `q_ref` [rad] (dofNames() order).
using ControlHook = std::function<void(const RobotState& state, Eigen::VectorXd& q_ref)>;

class Simulator {
 public:
  /// Builds the world; throws ConfigError / RobotModelError on inconsistent inputs (unknown frame,
  /// bad step, scenario material missing). Nothing is half-built on a throw.
  Simulator(RobotModel model, SimConfig config, scenario::Scenario scenario);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Rebuilds the world from the current scenario: robot at the start pose, time 0.
  void reset();
  /// Replaces scenario and seed, then resets. On a throw the previous world stays.
  void reset(scenario::Scenario scenario, std::uint32_t seed);

  /// Advances one physics step of config().time_step [s].
  void step();
  /// Advances by `duration` [s], rounded to whole steps (<= 0: none); throws std::invalid_argument on NaN/Inf.
  void run(double duration);
  double time() const { return time_; }                  ///< [s]
  std::uint64_t stepCount() const { return step_count_; }

  const RobotModel& model() const { return model_; }
  const SimConfig& config() const { return config_; }
  const scenario::Scenario& scenario() const { return scenario_; }

  /// Joint position references [rad], dofNames() order; throws std::invalid_argument on a wrong
  /// size or a non-finite entry. Values are clamped to the URDF limits.
  void setJointReferences(const Eigen::VectorXd& q_ref);
  /// One joint's reference [rad]; false (and nothing changes) for an unknown joint or NaN.
  bool setJointReference(const std::string& joint, double q_ref);
  const Eigen::VectorXd& jointReferences() const { return q_ref_; }
  /// Installs the per-step controller (empty function: none).
  void setControlHook(ControlHook hook) { hook_ = std::move(hook); }

  /// Welds the root link to the world where it is now (a test rig) or releases it.
  void setBaseFixed(bool fixed);
  /// Adds a force [N] at a world point [m] on a free object during the next step; false for an
  /// unknown or fixed object.
  bool applyObjectForce(const std::string& object, const Eigen::Vector3d& force, const Eigen::Vector3d& point);

  /// Fault injection: force sensor `sensor` (RobotConfig::force_sensors order) stops streaming
  /// from simulated time `from` until `until` [s] (its wrench and wrench_time hold); kept across
  /// resets, like config().force_dropout_*. Throws std::out_of_range for a sensor that does not
  /// exist and std::invalid_argument unless from <= until, both finite; nothing changes then.
  void setForceSensorDropout(std::size_t sensor, double from, double until);

  /// Sensor state after the last step.
  const RobotState& state() const { return state_; }
  /// True once the waist fell below fall_waist_height or tilted beyond fall_tilt (latched until reset).
  bool fallen() const { return state_.fallen; }

  /// Ground-truth pose of a URDF link or frame in the world [m]; throws std::out_of_range if unknown.
  Eigen::Isometry3d linkPose(const std::string& link) const;
  /// Ground-truth poses of all links, RobotModel::links() order.
  std::vector<Eigen::Isometry3d> linkPoses() const;
  /// Ground-truth world pose of a scenario object [m]; throws std::out_of_range if unknown.
  Eigen::Isometry3d objectPose(const std::string& object) const;
  /// Total robot mass [kg].
  double robotMass() const { return model_.totalMass(); }
  /// Series stiffness the robot adds to any foothold, 1/k = 1/k_rubber + 1/k_leg [N/m].
  double robotStiffness() const;
  /// Number of sole contact points touching anything, per force sensor.
  std::vector<int> soleContactCount() const;
  /// Contacts other than the soles' in the last step (body_contacts), one per (link, object).
  const std::vector<BodyContact>& bodyContacts() const { return body_contacts_; }
  /// (link, object) pairs that began touching since the last reset.
  std::uint64_t bodyContactOnsets() const { return body_contact_onsets_; }
  /// Robot links that can touch the world: those with collision primitives, and the sole frames.
  std::size_t collidingLinks() const;

  /// The camera scene with every object at its current pose.
  SceneView sceneView() const;
  /// Number of cameras (RobotConfig::cameras).
  std::size_t cameraCount() const { return cameras_.size(); }
  /// Latest frame of camera i (rendered at its rate when cameras_enabled); empty before the first.
  /// With a camera_latency its stamp is the capture time, camera_latency before it appeared.
  const CameraFrame& cameraFrame(std::size_t i) const { return frames_.at(i); }
  /// Renders camera i now into its latest frame (whatever cameras_enabled says); frames still being
  /// rendered on the worker thread are finished and shown first.
  void renderCamera(std::size_t i);
  /// Switches the rendering of camera i at its rate on or off (on by default when cameras_enabled);
  /// a driver turns off cameras nobody listens to.
  void setCameraActive(std::size_t i, bool active) { camera_active_.at(i) = active; }
  /// Wall time spent rendering the frames shown so far, on whichever thread [s].
  double cameraSeconds() const { return camera_seconds_; }
  /// Steps between a frame's capture and its appearance in cameraFrame() for camera i (0: rendered
  /// inside step()).
  std::uint64_t cameraLatencySteps(std::size_t i) const { return camera_lead_.at(i); }

 private:
  struct World;  // ODE handles and the robot's bodies and joints
  void build();
  void readSensors();
  void renderDueCameras();
  void publishDueFrames(bool all);
  void dropPendingFrames();

  /// Frames captured at one step and rendered on a worker thread until their publication step.
  struct PendingFrames {
    std::uint64_t publish_step{0};
    std::vector<std::size_t> cameras;
    std::vector<std::uint64_t> seeds;  ///< noise seed per camera, fixed at capture
    std::vector<CameraFrame> frames;
    double seconds{0.0};  ///< render time, written by the worker [s]
    std::future<void> done;
  };

  RobotModel model_;
  SimConfig config_;
  scenario::Scenario scenario_;
  std::unique_ptr<World> world_;
  ControlHook hook_;
  Eigen::VectorXd q_ref_;
  RobotState state_;
  double time_{0.0};
  std::uint64_t step_count_{0};
  std::vector<RayCastCamera> cameras_;
  std::vector<int> camera_links_;
  std::vector<CameraFrame> frames_;
  std::vector<std::uint64_t> camera_steps_;  ///< steps between frames per camera
  std::vector<std::uint64_t> camera_lead_;   ///< steps from capture to publication per camera
  std::vector<bool> camera_active_;
  double camera_seconds_{0.0};
  std::deque<std::unique_ptr<PendingFrames>> pending_;  ///< in publication order; last member: drained first
  struct Dropout {
    std::size_t sensor{0};
    double from{0.0}, until{0.0};  ///< [s]
  };
  std::vector<Dropout> dropouts_;  ///< F/T streams that stop (setForceSensorDropout, config)
  std::vector<Wrench> held_wrenches_;  ///< scratch: the readings before this step's, while dropouts exist
  std::vector<double> held_times_;
  std::vector<BodyContact> body_contacts_, previous_contacts_;
  std::uint64_t body_contact_onsets_{0};
};

}  // namespace safe_locomotion::sim
