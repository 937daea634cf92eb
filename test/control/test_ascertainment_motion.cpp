// The 7-stage motion generator against a kinematic robot: the stance mode moves the soles, the
// balancer ticks beside it, the foothold is a linear spring under the target. The stages come in
// order with the configured windows, Eq. 5 gives the spring back, in every stepping direction and at
// any update rate; refusals and aborts end as the contract says.
#include "safe_locomotion/control/ascertainment_config.hpp"
#include "safe_locomotion/control/ascertainment_motion.hpp"
#include "safe_locomotion/control/stance_mode.hpp"
#include "safe_locomotion/common/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <tuple>

namespace safe_locomotion::control {
namespace {

constexpr double kDt = 0.001;

Eigen::Isometry3d pose(double x, double y, double z = 0.0, double yaw = 0.0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

// A kinematic robot: soles go where the stance mode puts them; the swing sole pressing into the
// spring feels F = k (surface - z); P_z is its height above the support sole.
struct KinematicRobot {
  StanceMode stance{[] {
    StanceParameters p;
    p.dt = kDt;
    return p;
  }()};
  ForceBalancer balancer;
  double k{1.0e4};
  double surface{0.0};
  Eigen::Vector2d target_xy{0.3, -0.1};
  double t{0.0};
  Leg swing{Leg::kRight};
  double collapse_at{1e9};
  bool collapsed{false};
  std::function<bool(double)> fresh = [](double) { return true; };
  std::optional<StanceTarget> last;

  explicit KinematicRobot(const std::array<Eigen::Isometry3d, 2>& soles) {
    BodyTarget b;
    b.sole = soles;
    b.cog = Eigen::Vector3d(0.5 * (soles[0].translation().x() + soles[1].translation().x()),
                            0.5 * (soles[0].translation().y() + soles[1].translation().y()), 0.7);
    stance.start(b);
  }
  double force() const {
    if (collapsed || !stance.target().swing_leg) return 0.0;
    const Eigen::Vector3d p = stance.current().sole[index(swing)].translation();
    if ((p.head<2>() - target_xy).norm() > 0.05) return 0.0;
    return std::max(0.0, k * (surface - p.z()));
  }
  double position() const {
    return stance.current().sole[index(swing)].translation().z() - stance.current().sole[index(otherLeg(swing))].translation().z();
  }
  void apply(const MotionOutput& out) {
    if (out.balancer_changed) {
      EXPECT_EQ(balancer.command(out.balancer, t), "");
    }
    if (out.stance_changed) {
      StanceTarget s = out.stance;
      const BalancerOutput& b = balancer.output();
      if (b.stop_stepping && s.swing_leg) s.swing_sole.translation().z() = std::max(s.swing_sole.translation().z(), hold);
      EXPECT_EQ(stance.command(s), "") << "t " << t;
      last = s;
    }
  }
  double hold{-1e9};
  void tick() {
    const Leg support = otherLeg(swing);
    BalancerInput in;
    in.time = t;
    in.support_origin = stance.current().sole[index(support)].translation().head<2>();
    in.support_yaw = yawOf(stance.current().sole[index(support)]);
    in.swing = stance.current().sole[index(swing)].translation().head<2>();
    in.force = force();
    in.force_fresh = fresh(t);
    in.commanded_height = in.measured_height = position();
    const BalancerOutput& b = balancer.update(in);
    if (b.stop_stepping && hold < -1e8 && last) {  // the host's hold
      hold = stance.current().sole[index(swing)].translation().z();
      StanceTarget s = *last;
      s.swing_sole = stance.current().sole[index(swing)];
      stance.command(s);
    }
    stance.step();
    if (force() > collapse_at) collapsed = true;
    t += kDt;
  }
};

AscertainmentConfig shippedConfig() {
  AscertainmentConfig c;
  loadAscertainmentConfig("config/foothold_ascertainment.yaml", c);
  return c;
}

struct MotionRun {
  AscertainmentOutcome outcome;
  std::vector<AscertainmentStage> stages;
  std::vector<double> stage_start;
  double end_time{0.0};
  bool ended_stance{false};
  double max_offset{0.0};
};

MotionRun run(const AscertainmentConfig& c, KinematicRobot& robot, const AscertainmentRequest& request, double update_period,
        const std::function<void(KinematicRobot&)>& each = {}) {
  AscertainmentMotion motion(c.motion, c.balancer, robot::StepEnvelope{}, c.estimator);
  AscertainmentStart start;
  start.time = 0.0;
  start.soles = robot.stance.current().sole;
  start.cog = robot.stance.current().cog;
  start.standing = true;
  const Outcome o = motion.start(request, start);
  EXPECT_TRUE(o.isOk()) << o.message;
  MotionRun r;
  double next = 0.0;
  while (motion.active() && robot.t < 200.0) {
    if (robot.t + 1e-9 >= next) {
      next += update_period;
      MotionInput in;
      in.time = robot.t;
      in.force = robot.force();
      in.position = robot.position();
      in.balancer_aborted = robot.balancer.output().aborted;
      in.balancer_abort = robot.balancer.output().abort;
      in.reference_force = robot.balancer.output().reference_force;
      const MotionOutput& out = motion.update(in);
      robot.apply(out);
      if (r.stages.empty() || r.stages.back() != out.stage) {
        r.stages.push_back(out.stage);
        r.stage_start.push_back(robot.t);
      }
      r.ended_stance = r.ended_stance || out.end_stance;
    }
    if (each) each(robot);
    r.max_offset = std::max(r.max_offset, robot.balancer.output().cog_offset.norm());
    robot.tick();
  }
  r.outcome = motion.outcome();
  r.end_time = robot.t;
  return r;
}

const std::array<Eigen::Isometry3d, 2> kStance{pose(0.0, 0.1), pose(0.0, -0.1)};

TEST(AscertainmentMotion, SevenStagesInOrderAndTheSpringComesBack) {
  const AscertainmentConfig c = shippedConfig();
  KinematicRobot robot(kStance);
  robot.target_xy = {0.3, -0.1};
  AscertainmentRequest req;
  req.swing_leg = Leg::kRight;
  req.target = pose(0.3, -0.1);
  const MotionRun r = run(c, robot, req, kDt);
  ASSERT_TRUE(r.outcome.status.isOk()) << r.outcome.status.message;
  const std::vector<AscertainmentStage> expected{AscertainmentStage::kShiftToSupport, AscertainmentStage::kLiftAboveTarget,
                                                 AscertainmentStage::kStepOn,         AscertainmentStage::kWait,
                                                 AscertainmentStage::kCheck,          AscertainmentStage::kStepOff,
                                                 AscertainmentStage::kReturn,         AscertainmentStage::kDone};
  EXPECT_EQ(r.stages, expected);
  EXPECT_TRUE(r.ended_stance);
  // The windows are the configured 5 s each.
  for (int s : {3, 4, 5, 6}) EXPECT_NEAR(r.outcome.stage_durations[static_cast<std::size_t>(s - 1)], 5.0, 1.5 * kDt) << s;
  // The kinematic robot is exact: k within 0.5 % of the spring's; Eq. 6 from it.
  EXPECT_NEAR(r.outcome.estimate.stiffness / robot.k, 1.0, 0.005) << r.outcome.estimate.message;
  EXPECT_NEAR(r.outcome.safety_cost, -5.0 * std::log(r.outcome.estimate.stiffness / 4.5e4), 1e-9);
  // 1e4 N/m pressed 12 mm would be 120 N: stepping on stopped at f_ref^max = 100 N.
  EXPECT_NEAR(r.outcome.estimate.force_converged, 100.0, 3.0);
  EXPECT_NEAR(r.outcome.max_reference_force, 100.0, 1.0);
  EXPECT_NEAR(r.max_offset, std::hypot(0.04, 0.03), 1e-6) << "Eq. 1 limited per axis by x_Z^lim (0.0457, 0.0304 asked)";
  // The robot is back where it started.
  EXPECT_TRUE(robot.stance.current().sole[1].translation().isApprox(kStance[1].translation(), 1e-6));
  EXPECT_FALSE(robot.stance.target().swing_leg);
}

// The swing sole clears what the planner found between the feet and the target: the footstep's
// swing height when it is above the configured lift (on the way to the Fig. 9 metal frame debris
// stands 10-15 cm tall; a 5 cm lift swept a debris piece and the robot fell).
TEST(AscertainmentMotion, TheSwingClearsThePlannersSwingHeight) {
  const AscertainmentConfig c = shippedConfig();
  for (const double swing_height : {0.0, 0.15}) {
    KinematicRobot robot(kStance);
    robot.target_xy = {0.3, -0.1};
    AscertainmentRequest req;
    req.swing_leg = Leg::kRight;
    req.target = pose(0.3, -0.1);
    req.swing_height = swing_height;
    double apex = 0.0;
    const MotionRun r = run(c, robot, req, kDt, [&](KinematicRobot& k) {
      apex = std::max(apex, k.stance.current().sole[1].translation().z());
    });
    ASSERT_TRUE(r.outcome.status.isOk()) << r.outcome.status.message;
    EXPECT_NEAR(apex, std::max(c.motion.lift_height, swing_height), 1e-3) << swing_height;
  }
}

TEST(AscertainmentMotion, SameStiffnessAtAnyUpdateRate) {
  const AscertainmentConfig c = shippedConfig();
  double k[3];
  const double periods[3] = {0.001, 0.01, 0.05};
  for (int i = 0; i < 3; ++i) {
    KinematicRobot robot(kStance);
    robot.k = 2.72e4;
    AscertainmentRequest req;
    req.target = pose(0.3, -0.1);
    const MotionRun r = run(c, robot, req, periods[i]);
    ASSERT_TRUE(r.outcome.status.isOk()) << periods[i] << ": " << r.outcome.status.message;
    k[i] = r.outcome.estimate.stiffness;
  }
  EXPECT_NEAR(k[1] / k[0], 1.0, 0.005);
  EXPECT_NEAR(k[2] / k[0], 1.0, 0.005);
}

TEST(AscertainmentMotion, AheadBesideAndBehindFromAStaggeredStance) {
  const AscertainmentConfig c = shippedConfig();
  // The feet are not aligned on the way to a goal: the left one 0.1 m ahead.
  const std::array<Eigen::Isometry3d, 2> staggered{pose(0.1, 0.1, 0.0, 0.1), pose(0.0, -0.1)};
  struct Case {
    const char* name;
    Eigen::Isometry3d target;
    SteppingDirection direction;
  };
  for (const Case& cs : {Case{"ahead", pose(0.35, -0.1, 0.02), SteppingDirection::kForward},
                         Case{"beside", pose(0.1, -0.17, 0.0), SteppingDirection::kSideways},
                         Case{"behind", pose(-0.02, -0.1, -0.01), SteppingDirection::kBackward}}) {
    KinematicRobot robot(staggered);
    robot.k = 1.41e4;
    robot.surface = cs.target.translation().z();
    robot.target_xy = cs.target.translation().head<2>();
    AscertainmentRequest req;
    req.target = cs.target;
    const MotionRun r = run(c, robot, req, 0.005);
    ASSERT_TRUE(r.outcome.status.isOk()) << cs.name << ": " << r.outcome.status.message;
    EXPECT_EQ(r.outcome.direction, cs.direction) << cs.name;
    EXPECT_NEAR(r.outcome.estimate.stiffness / robot.k, 1.0, 0.005) << cs.name;
    EXPECT_LE(r.max_offset, std::hypot(c.balancer.zmp.forward.limit, c.balancer.zmp.sideways.limit) + 1e-9) << cs.name;
  }
}

TEST(AscertainmentMotion, RefusesWhatItCannotDo) {
  const AscertainmentConfig c = shippedConfig();
  AscertainmentMotion motion(c.motion, c.balancer, robot::StepEnvelope{}, c.estimator);
  AscertainmentStart s;
  s.soles = kStance;
  s.cog = Eigen::Vector3d(0, 0, 0.7);
  s.standing = true;
  AscertainmentRequest req;
  req.target = pose(0.3, -0.1);
  AscertainmentStart walking = s;
  walking.standing = false;
  EXPECT_EQ(motion.start(req, walking).code, StatusCode::kRobotNotReady);
  AscertainmentStart fallen = s;
  fallen.fallen = true;
  EXPECT_EQ(motion.start(req, fallen).code, StatusCode::kRobotNotReady);
  AscertainmentRequest far = req;
  far.target = pose(0.7, -0.1);
  const Outcome o = motion.start(far, s);
  EXPECT_EQ(o.code, StatusCode::kUnreachableStep);
  EXPECT_NE(o.message.find("forward"), std::string::npos) << o.message;
  AscertainmentRequest nan = req;
  nan.target.translation().x() = std::nan("");
  EXPECT_EQ(motion.start(nan, s).code, StatusCode::kInvalidArgument);
  for (const double h : {-0.01, 0.3, std::nan("")}) {
    AscertainmentRequest bad = req;
    bad.swing_height = h;
    EXPECT_EQ(motion.start(bad, s).code, StatusCode::kInvalidArgument) << "swing height " << h;
  }
  EXPECT_FALSE(motion.active());
  EXPECT_TRUE(motion.start(req, s).isOk());
  EXPECT_EQ(motion.start(req, s).code, StatusCode::kBusy);
}

TEST(AscertainmentMotion, AnAbortRetractsReturnsAndIsReported) {
  const AscertainmentConfig c = shippedConfig();
  KinematicRobot robot(kStance);
  robot.k = 2.0e4;
  robot.collapse_at = 70.0;
  AscertainmentRequest req;
  req.target = pose(0.3, -0.1);
  const MotionRun r = run(c, robot, req, 0.01);
  EXPECT_TRUE(r.outcome.aborted);
  EXPECT_EQ(r.outcome.status.code, StatusCode::kFootholdCollapsed) << r.outcome.status.message;
  EXPECT_TRUE(r.ended_stance);
  EXPECT_EQ(r.stages.back(), AscertainmentStage::kDone);
  EXPECT_TRUE(robot.stance.current().sole[1].translation().isApprox(kStance[1].translation(), 1e-6)) << "foot back at its start";
  EXPECT_TRUE(robot.balancer.output().cog_offset.isZero());
}

TEST(AscertainmentMotion, SensorDropoutAborts) {
  const AscertainmentConfig c = shippedConfig();
  KinematicRobot robot(kStance);
  double dropout_from = 1e9;
  robot.fresh = [&](double t) { return t < dropout_from; };
  AscertainmentRequest req;
  req.target = pose(0.3, -0.1);
  const MotionRun r = run(c, robot, req, 0.01, [&](KinematicRobot& k) {
    if (k.force() > 50.0 && dropout_from > 1e8) dropout_from = k.t;
  });
  EXPECT_EQ(r.outcome.status.code, StatusCode::kSensorTimeout) << r.outcome.status.message;
  EXPECT_TRUE(r.outcome.aborted);
}

TEST(AscertainmentConfig, ShippedFileSaysTheDefaults) {
  const AscertainmentConfig d;
  const AscertainmentConfig c = shippedConfig();
  EXPECT_EQ(c.method, d.method);
  const MotionParameters &a = c.motion, &b = d.motion;
  for (const auto& [x, y, name] : {std::tuple{a.cog_speed, b.cog_speed, "cog_speed"}, {a.swing_speed, b.swing_speed, "swing_speed"},
                                   {a.lift_height, b.lift_height, "lift_height"}, {a.approach_height, b.approach_height, "approach_height"},
                                   {a.settle_time, b.settle_time, "settle_time"}, {a.step_on_time, b.step_on_time, "step_on_time"},
                                   {a.wait_time, b.wait_time, "wait_time"}, {a.check_time, b.check_time, "check_time"},
                                   {a.step_off_time, b.step_off_time, "step_off_time"}, {a.stepping_amount, b.stepping_amount, "stepping_amount"},
                                   {a.force_only_extra, b.force_only_extra, "force_only_extra"},
                                   {a.envelope_tolerance, b.envelope_tolerance, "envelope_tolerance"}})
    EXPECT_EQ(x, y) << name;
  const BalancerParameters &p = c.balancer, &q = d.balancer;
  for (const auto& [x, y, name] : {std::tuple{p.force.gain, q.force.gain, "gain"}, {p.force.update_rate, q.force.update_rate, "update_rate"},
                                   {p.force.blend_time, q.force.blend_time, "blend_time"}, {p.force.max_force, q.force.max_force, "max_force"},
                                   {p.contact_threshold, q.contact_threshold, "contact_threshold"},
                                   {p.force_only_reference, q.force_only_reference, "force_only_reference"},
                                   {p.stepping.tolerance, q.stepping.tolerance, "stepping_tolerance"},
                                   {p.force_filter_time, q.force_filter_time, "force_filter_time"},
                                   {p.collapse_ratio, q.collapse_ratio, "collapse_ratio"}, {p.collapse_min_peak, q.collapse_min_peak, "collapse_min_peak"},
                                   {p.sensor_timeout, q.sensor_timeout, "sensor_timeout"}, {p.abort_time, q.abort_time, "abort_time"},
                                   {p.mass, q.mass, "mass"}, {p.gravity, q.gravity, "gravity"},
                                   {p.zmp.forward.limit, q.zmp.forward.limit, "forward.limit"},
                                   {p.zmp.backward.rear_margin, q.zmp.backward.rear_margin, "backward.rear_margin"},
                                   {p.zmp.sideways.front_margin, q.zmp.sideways.front_margin, "sideways.front_margin"},
                                   {p.zmp.sideways.max_stride, q.zmp.sideways.max_stride, "sideways.max_stride"},
                                   {c.estimator.max_force_std, d.estimator.max_force_std, "max_force_std"},
                                   {c.estimator.crossing_force_band, d.estimator.crossing_force_band, "crossing_force_band"},
                                   {c.estimator.max_position_drift, d.estimator.max_position_drift, "max_position_drift"}})
    EXPECT_EQ(x, y) << name;
}

TEST(AscertainmentConfig, ShippedFileLoadsAndBadFilesAreRejected) {
  AscertainmentConfig c = shippedConfig();
  EXPECT_EQ(validate(c), "");
  EXPECT_EQ(c.motion.check_time, 5.0);
  EXPECT_EQ(c.balancer.force.gain, 0.02);
  AscertainmentConfig before = c;
  try {
    loadAscertainmentConfigText("zmp_limit:\n  forward: {limit: 0.01, rear_margin: 0.02}\n", "bad.yaml", c);
    FAIL() << "Eq. 4 violation accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Eq. 4"), std::string::npos) << what;
    EXPECT_NE(what.find("0.0457"), std::string::npos) << what;
  }
  EXPECT_EQ(c.balancer.zmp.forward.limit, before.balancer.zmp.forward.limit) << "unchanged on error";
  EXPECT_THROW(loadAscertainmentConfigText("motion: {wait_tme: 5}\n", "typo.yaml", c), ConfigError);
  EXPECT_THROW(loadAscertainmentConfigText("motion: {wait_time: -5}\n", "neg.yaml", c), ConfigError);
  EXPECT_THROW(loadAscertainmentConfigText("method: sideways\n", "m.yaml", c), ConfigError);
  loadAscertainmentConfigText("motion: {wait_time: 1.0, check_time: 1.0}\nmethod: force_only\n", "fast.yaml", c);
  EXPECT_EQ(c.motion.wait_time, 1.0);
  EXPECT_EQ(c.method, BalanceMethod::kForceOnly);
}

}  // namespace
}  // namespace safe_locomotion::control

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
