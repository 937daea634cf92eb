// The ODE world behind sim::Simulator (private to src/sim): handles, the robot's bodies and
// joints, the environment's geoms, and the steps that build and collide them.
#pragma once

#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/body_contact.hpp"
#include "safe_locomotion/sim/camera.hpp"
#include "safe_locomotion/sim/contact_model.hpp"
#include "safe_locomotion/sim/robot_model.hpp"
#include "safe_locomotion/sim/sim_config.hpp"
#include "sensor_errors.hpp"

#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <random>
#include <vector>

namespace safe_locomotion::sim::detail {

/// dInitODE2 once per process.
inline void initOdeOnce() {
  static std::once_flag flag;
  std::call_once(flag, [] { dInitODE2(0); });
}

inline Eigen::Matrix3d toEigen(const dReal* r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i * 4 + j];
  return m;
}

inline void toOde(const Eigen::Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0.0;
  }
}

inline Eigen::Vector3d toEigen3(const dReal* v) { return {v[0], v[1], v[2]}; }

inline Eigen::Isometry3d bodyPose(dBodyID body) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = toEigen(dBodyGetRotation(body));
  t.translation() = toEigen3(dBodyGetPosition(body));
  return t;
}

inline void setBodyPose(dBodyID body, const Eigen::Isometry3d& pose) {
  dMatrix3 r;
  toOde(pose.linear(), r);
  dBodySetRotation(body, r);
  dBodySetPosition(body, pose.translation().x(), pose.translation().y(), pose.translation().z());
}

inline Eigen::Isometry3d planarPose(const scenario::Pose2D& p, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.x, p.y, z);
  return t;
}


struct OdeWorld {
  dWorldID world{nullptr};
  dSpaceID space{nullptr};
  dJointGroupID contacts{nullptr};

  // Robot: one body per group of links joined by fixed joints.
  std::vector<dBodyID> bodies;
  std::vector<Eigen::Vector3d> group_com;      ///< COM in the group's root-link frame
  std::vector<double> group_mass;
  std::vector<int> link_group;                 ///< per link
  std::vector<Eigen::Isometry3d> link_in_group;  ///< link frame in the group's root-link frame
  /// How a movable joint is simulated: its own hinge or slider, or one axis of an ODE universal
  /// joint that replaces two revolute joints with intersecting perpendicular axes.
  enum class DofKind { kHinge, kSlider, kUniversal1, kUniversal2, kBall };
  std::vector<dJointID> dof_joints;            ///< per movable joint
  std::vector<DofKind> dof_kind;
  std::vector<double> dof_lower, dof_upper, dof_effort, dof_velocity;
  dJointID base_fix{nullptr};

  /// Three revolute joints with mutually perpendicular axes through one point (a spherical hip:
  /// yaw, roll, pitch) as an ODE ball joint plus a 3-axis motor: 6 constraint rows and two bodies
  /// instead of 12 rows and three bodies. The motor's axes are the joints' reciprocal basis, set
  /// every step, so that each motor row drives (and its force limit bounds) one joint alone.
  struct BallJoint {
    dJointID ball{nullptr};
    dJointID motor{nullptr};
    int parent_link{-1};                 ///< link before the first joint
    int child_link{-1};                  ///< link after the last joint (its own body)
    Eigen::Matrix3d frame{Eigen::Matrix3d::Identity()};  ///< first joint's origin rotation in the parent link
    std::array<Eigen::Vector3d, 3> axis;  ///< the joints' axes in `frame` at q = 0
    std::array<int, 3> dof{{-1, -1, -1}};
    Eigen::Vector3d q{Eigen::Vector3d::Zero()};   ///< joint angles, as of the last readout [rad]
    Eigen::Vector3d dq{Eigen::Vector3d::Zero()};  ///< joint rates [rad/s]
    Eigen::Matrix3d world_axes{Eigen::Matrix3d::Identity()};  ///< columns: the joint axes in the world, as of q
  };
  std::vector<BallJoint> balls;
  std::vector<int> dof_ball;       ///< per movable joint: its BallJoint, or -1
  std::vector<int> dof_ball_axis;  ///< ... and which of its three joints it is

  struct Sensor {
    dJointID joint{nullptr};
    int above_group{-1};
    int below_group{-1};
    int frame_link{-1};
    std::vector<dGeomID> points;
    std::vector<bool> corner;  ///< per point: a corner of the grid (carries the sole when reduced)
    std::vector<int> side_x;   ///< per point: -1, 0 or +1, its side of the sole along x
    std::vector<int> side_y;   ///< per point: along y
    /// Stiction: where each point first touched its geom (world) and which geom (-1: none).
    std::vector<Eigen::Vector3d> anchor;
    std::vector<int> anchor_env;
    std::vector<bool> hit;  ///< scratch: the point touches something this step
    int collapsible_env{-1};  ///< an env geom of a material with a collapse_force this sole touches (-1: none)
  };
  std::vector<Sensor> sensors;
  std::vector<dJointFeedback> feedback;  ///< sized once: ODE keeps pointers into it
  std::vector<int> touching;             ///< sole points in contact, per sensor

  // Environment.
  struct EnvGeom {
    dGeomID geom{nullptr};
    int material{0};
    dBodyID body{nullptr};  ///< null for fixed geometry
    double aabb[6]{};
    bool collapsed{false};  ///< its material's collapse_force was exceeded: it no longer carries a sole
  };
  std::vector<EnvGeom> env;               ///< [0] is the floor, then objects in scenario order
  std::vector<int> free_env;              ///< indices into env of the free objects (with a body)
  std::vector<int> sole_candidates;       ///< scratch: env geoms near the sole being collided
  std::vector<scenario::Material> materials;
  std::vector<SoftConstraint> sole_soft;  ///< per material: sole point on it
  std::vector<SoftConstraint> sole_soft_corners;  ///< per material: a corner carrying a quarter of the sole
  int corner_points{4};                   ///< corners of the sole grid (1, 2 or 4)
  /// Where a reduced corner contact acts, as a fraction of the corner's offset from the sole
  /// centre along x and y: the grid's RMS offset, so that the corners' tilt stiffness is the grid's.
  double corner_inset[2]{1.0, 1.0};
  /// Scratch of one sole's contacts before reduction: the contact, its env geom, its point.
  struct SoleHit {
    dContact contact;
    int env;
    int point;
  };
  std::vector<SoleHit> sole_hits;
  std::vector<double> sole_mu;

  // Whole-body contact: every robot link's collision primitives (robot_builder.cpp builds them,
  // body_contacts.cpp collides them with the environment and the two legs with each other).
  struct BodyGeom {
    dGeomID geom{nullptr};
    int link{-1};
    int group{-1};     ///< body the contact forces act on
    bool placed{false};  ///< a middle link (no body of its own): posed from linkPose() every step
    Eigen::Isometry3d in_link{Eigen::Isometry3d::Identity()};
    int leg{-1};       ///< force sensor (leg) whose chain it belongs to; -1: the upper body
    int foot{-1};      ///< force sensor whose sole points share its body (the foot plate); -1: none
    double aabb[6]{};
  };
  std::vector<BodyGeom> body_geoms;
  std::vector<std::pair<int, int>> self_pairs;  ///< body_geoms of the left leg x the right leg
  std::vector<std::string> env_names;           ///< per env geom: "floor" or the object's name
  /// One contact joint of this step between a robot geom and an env geom (env >= 0) or another
  /// robot geom (other >= 0), with its feedback slot (-1: pool exhausted, force not reported).
  struct BodyContactJoint {
    int geom{-1};
    int env{-1};
    int other{-1};
    int feedback{-1};
    bool own_first{true};  ///< the robot geom's body is the joint's first (its force is f1, else f2)
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  };
  std::vector<BodyContactJoint> body_joints;
  std::vector<dJointFeedback> body_feedback;  ///< sized once (ODE keeps pointers into it)
  std::vector<int> body_candidates;           ///< scratch: env geoms near the robot
  std::vector<std::vector<int>> sole_touched_env;  ///< per sensor: env geoms its sole points touch this step

  SceneView view;
  int imu_link{-1};
  int waist_link{-1};
  Eigen::Vector3d imu_velocity{Eigen::Vector3d::Zero()};
  std::mt19937_64 rng;
  SensorBiases biases;  ///< this run's sensor offsets (drawn from rng at build)
  unsigned long ode_rand{0};  ///< this world's state of ODE's global generator (quickstep reordering)

  ~OdeWorld() {
    if (contacts) dJointGroupDestroy(contacts);
    if (space) dSpaceDestroy(space);  // destroys its geoms
    if (world) dWorldDestroy(world);  // destroys bodies and joints
  }

  /// Links between the two axes of a universal joint: merged into the parent's body for the
  /// dynamics, posed from the parent and the first axis's angle.
  struct MidLink {
    int parent_link{-1};
    Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< first joint's origin in the parent
    Eigen::Vector3d axis{Eigen::Vector3d::UnitX()};
    dJointID joint{nullptr};  ///< universal joint whose first angle poses it, or null
    int ball{-1};             ///< else the BallJoint ...
    int ball_axis{0};         ///< ... and which of its angles
  };
  std::map<int, MidLink> mid_links;

  Eigen::Isometry3d linkPose(int link) const {
    const auto mid = mid_links.find(link);
    if (mid != mid_links.end()) {
      const double q = mid->second.joint ? dJointGetUniversalAngle1(mid->second.joint)
                                         : balls[static_cast<std::size_t>(mid->second.ball)].q[mid->second.ball_axis];
      return linkPose(mid->second.parent_link) * mid->second.origin *
             Eigen::Isometry3d(Eigen::AngleAxisd(q, mid->second.axis));
    }
    const int g = link_group[link];
    Eigen::Isometry3d t = bodyPose(bodies[g]);
    t.translation() -= t.linear() * group_com[g];
    return t * link_in_group[link];
  }
};

/// Creates the materials' sole contact parameters, the floor slab and the scenario's objects.
/// Throws ConfigError on an unknown material, a bad material value or a free object without mass.
void buildEnvironment(OdeWorld& world, const scenario::Scenario& scenario, const SimConfig& config);

/// Creates the robot's bodies, joints, sensor joints and sole contact points at the scenario's
/// start pose; returns the initial posture q0 [rad]. Throws ConfigError on inconsistent frames.
Eigen::VectorXd buildRobot(OdeWorld& world, const RobotModel& model, const SimConfig& config,
                           const scenario::Scenario& scenario);

/// Per joint index: the ball joint (0, 1, 2: its first, middle, last joint) that the joint belongs
/// to, from chains of three revolute joints whose axes are mutually perpendicular and meet at one
/// point, with massless-offset middle links (each middle link's COM on the first axis). -1: none.
std::vector<int> findBallJoints(const RobotModel& model);

/// Creates the ball joint and its motor for the chain ending at `last_joint` (the bodies exist, at
/// q = 0); registers its dofs and middle links.
void createBallJoint(OdeWorld& world, const RobotModel& model, int last_joint,
                     const Eigen::Isometry3d& world_from_root, const std::vector<Eigen::Isometry3d>& fk_zero);

/// Joint angles and rates of every ball joint from its bodies (before any link pose is read).
void readBallJoints(OdeWorld& world);

/// Sets each ball joint's motor axes (the reciprocal basis of its joint axes as of the last
/// readBallJoints) and velocity targets (gain x error, within the joints' speeds) and force limits
/// (the joints' efforts).
void commandBallJoints(OdeWorld& world, const SimConfig& config, const Eigen::VectorXd& q_ref);

/// Adds this step's contact joints: every sole point against the environment, free objects
/// against everything else. Counts the touching sole points per sensor.
void generateContacts(OdeWorld& world, const SimConfig& config);

/// Creates a geom per collision primitive of every robot link (the foot plate's starting
/// foot_clearance above its sole, whose grid of points carries the sole itself) and the pairs of
/// the two legs that may touch each other. Call after buildRobot.
void buildBodyGeoms(OdeWorld& world, const RobotModel& model, const SimConfig& config);

/// Adds this step's whole-body contact joints (after generateContacts, which finds what the soles
/// touch): robot geoms against the environment near the robot, the two legs against each other.
void generateBodyContacts(OdeWorld& world, const SimConfig& config);

/// The whole-body contacts of the last step (after the ODE step: forces from the joint feedback),
/// one per touching (link, object) pair, in the order the pairs first touched this step.
void readBodyContacts(const OdeWorld& world, const RobotModel& model, std::vector<BodyContact>& contacts);

}  // namespace safe_locomotion::sim::detail
