// The controller host against a fake robot interface (no simulator, no master): a kinematic CHIDORI
// whose joints follow the references exactly and whose lower sole carries the weight. Checks the
// walking goal state machine: start-up, walk, replace, cancel, refusals, fall and reset.
#include "safe_locomotion/control/controller_host.hpp"
#include "safe_locomotion/control/leg_kinematics.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace safe_locomotion::control {
namespace {

constexpr double kDt = 0.001;  // control period [s]

class FakeRobot : public robot::RobotInterface {
 public:
  explicit FakeRobot(const robot::RobotDescription& d) : model_(makeHostRobotModel(d, Eigen::Vector3d::Zero())) {
    m_.q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.model.dofNames().size()));
    for (const auto& [joint, angle] : d.hardware.initial_posture) m_.q[d.model.dofIndex(joint)] = angle;
    m_.dq = Eigen::VectorXd::Zero(m_.q.size());
    m_.wrenches.resize(2);
    weight_ = d.mass() * 9.80665;
  }
  const robot::RobotMeasurement& read() override {
    m_.time = time_;
    // The lower sole (in the waist frame) carries the weight; level soles share it.
    std::array<double, 2> depth{};
    for (std::size_t leg = 0; leg < 2; ++leg) {
      LegJoints q;
      for (std::size_t j = 0; j < 6; ++j) q[j] = m_.q[model_.dof[leg][j]];
      depth[leg] = -legForwardKinematics(model_.body.legs[leg], q).translation().z();
    }
    const double d = depth[0] - depth[1];
    // A sole 0.2 mm above the other is in the air: the fake has no contact dynamics, so a foot that
    // lifts unloads at once, and the host's anchor switches one tick later (0.2 mm + one tick of lift).
    const double left = std::abs(d) < 0.0002 ? 0.5 : (d > 0 ? 1.0 : 0.0);
    m_.wrenches[0].force = Eigen::Vector3d(0, 0, left * weight_);
    m_.wrenches[1].force = Eigen::Vector3d(0, 0, (1.0 - left) * weight_);
    m_.imu.orientation = tilt_;
    return m_;
  }
  void write(const Eigen::VectorXd& q_ref) override {
    m_.q = q_ref;
    ++writes_;
  }
  void advance(double dt) { time_ += dt; }
  void resetClock() { time_ = 0.0; }
  void tilt(double angle) { tilt_ = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY())); }
  int writes() const { return writes_; }

 private:
  HostRobotModel model_;
  robot::RobotMeasurement m_;
  double weight_{0.0};
  double time_{0.0};
  int writes_{0};
  Eigen::Quaterniond tilt_{Eigen::Quaterniond::Identity()};
};

// The fake's legs are rigid: no compliance for the host to compensate or to model.
robot::RobotDescription rigidChidori() {
  robot::RobotDescription d = robot::loadRobotDescription("urdf/chidori.urdf", "config/chidori_robot.yaml");
  d.hardware.leg_compliance.enabled = false;
  d.hardware.sole.rubber_stiffness = 1e12;
  return d;
}

class ControllerHostTest : public ::testing::Test {
 protected:
  ControllerHostTest() : description_(rigidChidori()), robot_(description_) {
    WalkingControllerConfig config = loadWalkingControllerConfig("config/walking_controller.yaml");
    config.preview.dt = config.stance.dt = kDt;
    host_ = std::make_unique<ControllerHost>(description_, config, robot_);
  }
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i) {
      robot_.advance(kDt);
      host_->tick();
      while (std::optional<WalkOutcome> o = host_->takeOutcome()) outcomes_.push_back(*o);
    }
  }
  std::vector<Footstep> forward(int n, double stride) const {
    std::vector<Footstep> steps;
    const Eigen::Isometry3d left = host_->estimate().sole[0], right = host_->estimate().sole[1];
    for (int i = 0; i < n; ++i) {
      const Leg leg = i % 2 == 0 ? Leg::kRight : Leg::kLeft;
      Eigen::Isometry3d sole = leg == Leg::kLeft ? left : right;
      sole.translation().x() += stride * std::min(i + 1, n - 1);
      steps.push_back({leg, sole});
    }
    return steps;
  }
  const WalkOutcome* outcomeOf(std::uint64_t goal) const {
    for (const WalkOutcome& o : outcomes_)
      if (o.goal == goal) return &o;
    return nullptr;
  }

  robot::RobotDescription description_;
  FakeRobot robot_;
  std::unique_ptr<ControllerHost> host_;
  std::vector<WalkOutcome> outcomes_;
};

TEST_F(ControllerHostTest, StartsAfterTheStartupTimeAndComesToRest) {
  Outcome status;
  EXPECT_EQ(host_->walk(forward(2, 0.1), std::nullopt, &status), 0u);
  EXPECT_EQ(status.code, StatusCode::kRobotNotReady);
  run(0.1);
  EXPECT_EQ(robot_.writes(), 0) << "references written before the controller started";
  run(3.0);
  EXPECT_GT(robot_.writes(), 0);
  EXPECT_TRUE(host_->controller().atRest());
  EXPECT_TRUE(host_->estimate().valid);
}

TEST_F(ControllerHostTest, WalksAGoalToItsFootsteps) {
  run(3.0);
  const std::vector<Footstep> steps = forward(4, 0.1);
  Outcome status;
  const std::uint64_t goal = host_->walk(steps, std::nullopt, &status);
  ASSERT_NE(goal, 0u) << status.message;
  EXPECT_EQ(host_->activeGoal(), goal);
  run(15.0);
  const WalkOutcome* o = outcomeOf(goal);
  ASSERT_NE(o, nullptr) << "no outcome";
  EXPECT_EQ(o->status.code, StatusCode::kOk) << o->status.message;
  EXPECT_EQ(o->steps_completed, 4u);
  EXPECT_EQ(host_->activeGoal(), 0u);
  // A kinematic robot lands exactly where it is told: the estimate is at the last footsteps.
  EXPECT_LT((o->soles[0].translation() - steps[3].sole.translation()).norm(), 2e-3);
  EXPECT_LT((o->soles[1].translation() - steps[2].sole.translation()).norm(), 2e-3);
}

TEST_F(ControllerHostTest, ANewGoalReplacesAPendingOneAndPreemptsAWalkingOne) {
  run(3.0);
  Outcome status;
  const std::uint64_t first = host_->walk(forward(4, 0.1), std::nullopt, &status);
  const std::uint64_t second = host_->walk(forward(2, 0.1), std::nullopt, &status);
  ASSERT_NE(first, 0u);
  ASSERT_NE(second, 0u);
  run(0.01);
  ASSERT_NE(outcomeOf(first), nullptr);
  EXPECT_EQ(outcomeOf(first)->status.code, StatusCode::kPreempted);
  EXPECT_EQ(outcomeOf(first)->status.message, "replaced by a new goal");
  run(3.0);  // the second is walking now
  ASSERT_TRUE(host_->walking());
  const std::uint64_t third = host_->walk(forward(2, 0.05), std::nullopt, &status);
  run(20.0);
  ASSERT_NE(outcomeOf(second), nullptr);
  EXPECT_EQ(outcomeOf(second)->status.code, StatusCode::kPreempted);
  // It says why, and how far it got (it was answered with code 0 and no message before).
  EXPECT_EQ(outcomeOf(second)->status.message.rfind("replaced by a new goal: stopped in double support after ", 0), 0u)
      << outcomeOf(second)->status.message;
  EXPECT_GE(outcomeOf(second)->steps_completed, 1u);
  ASSERT_NE(outcomeOf(third), nullptr);
  EXPECT_EQ(outcomeOf(third)->status.code, StatusCode::kOk) << outcomeOf(third)->status.message;
}

TEST_F(ControllerHostTest, CancelStopsInDoubleSupport) {
  run(3.0);
  Outcome status;
  const std::uint64_t goal = host_->walk(forward(10, 0.1), std::nullopt, &status);
  run(4.0);
  host_->cancel();
  run(10.0);
  ASSERT_NE(outcomeOf(goal), nullptr);
  EXPECT_EQ(outcomeOf(goal)->status.code, StatusCode::kPreempted);
  EXPECT_LT(outcomeOf(goal)->steps_completed, 10u);
  EXPECT_TRUE(host_->controller().atRest());
}

TEST_F(ControllerHostTest, RefusalsChangeNothing) {
  run(3.0);
  Outcome status;
  std::vector<Footstep> steps = forward(2, 0.1);
  steps[1].sole.translation().x() = std::nan("");
  EXPECT_EQ(host_->walk(steps, std::nullopt, &status), 0u);
  EXPECT_EQ(status.code, StatusCode::kInvalidArgument);
  EXPECT_EQ(host_->activeGoal(), 0u);
  // Steps outside the step envelope are refused before the robot moves: too far, crossed feet, a
  // 90 deg turn, too high.
  const struct { double dx, dy, dz, yaw; const char* why; } outside[] = {
      {0.5, 0.0, 0.0, 0.0, "max_forward"}, {0.0, 0.3, 0.0, 0.0, "min_lateral"},
      {0.0, 0.0, 0.0, 1.57, "max_turn"}, {0.0, 0.0, 0.2, 0.0, "max_step_up"}};
  for (const auto& o : outside) {
    steps = forward(2, 0.1);
    steps[0].sole.translation() += Eigen::Vector3d(o.dx, o.dy, o.dz);
    steps[0].sole.rotate(Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()));
    EXPECT_EQ(host_->walk(steps, std::nullopt, &status), 0u) << o.why;
    EXPECT_EQ(status.code, StatusCode::kUnreachableStep) << o.why;
    EXPECT_NE(status.message.find(o.why), std::string::npos) << status.message;
    EXPECT_EQ(host_->activeGoal(), 0u);
  }
  // Gait values out of range are refused as such: a 2 m swing, a double support ratio of 1, a step
  // of 1e300 s, per goal or per footstep.
  GaitParameters high = host_->controller().config().gait;
  high.swing_height = 2.0;
  GaitParameters ratio = host_->controller().config().gait;
  ratio.double_support_ratio = 1.0;
  std::vector<Footstep> slow = forward(2, 0.1);
  slow[1].step_time = 1e300;
  const struct { std::vector<Footstep> steps; std::optional<GaitParameters> gait; const char* what; } bad_gaits[] = {
      {forward(2, 0.1), high, "swing 2 m"}, {forward(2, 0.1), ratio, "ratio 1"}, {slow, std::nullopt, "1e300 s step"}};
  for (const auto& b : bad_gaits) {
    EXPECT_EQ(host_->walk(b.steps, b.gait, &status), 0u) << b.what;
    EXPECT_EQ(status.code, StatusCode::kInvalidArgument) << b.what << ": " << status.message;
  }
  // Stance commands are refused while a goal is active.
  const std::uint64_t walking = host_->walk(forward(2, 0.1), std::nullopt, &status);
  StanceTarget stance;
  stance.cog = host_->controller().output().target.cog;
  EXPECT_EQ(host_->stance(stance).code, StatusCode::kBusy);
  run(10.0);
  EXPECT_EQ(outcomeOf(walking)->status.code, StatusCode::kOk);
}

TEST_F(ControllerHostTest, GoalSizeIsBoundedAndLongGoalsKeepRealTime) {
  run(3.0);
  Outcome status;
  const std::size_t max = host_->parameters().max_footsteps;
  EXPECT_EQ(max, 1000u);
  EXPECT_EQ(host_->walk({}, std::nullopt, &status), 0u);
  EXPECT_EQ(status.code, StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message, "no footsteps");
  // 10^5 footsteps froze the simulator: refused by their count, before any per-step check (the
  // last one is not even valid), and at once.
  std::vector<Footstep> huge(100000, forward(1, 0.1)[0]);
  huge.back().sole.translation().x() = std::nan("");
  const auto started = std::chrono::steady_clock::now();
  EXPECT_EQ(host_->walk(huge, std::nullopt, &status), 0u);
  const double refuse_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(status.code, StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message, "100000 footsteps; at most 1000 per goal");
  EXPECT_LT(refuse_s, 0.01);
  huge.resize(max + 1);
  EXPECT_EQ(host_->walk(huge, std::nullopt, &status), 0u);
  EXPECT_EQ(status.code, StatusCode::kInvalidArgument);
  EXPECT_EQ(host_->activeGoal(), 0u);
  // The longest goal is taken, and every tick stays cheap: the steps-completed count per tick was
  // O(n^2) (2e6 operations per tick at 1000 steps, slower than real time); now it is O(log n).
  const std::uint64_t goal = host_->walk(forward(static_cast<int>(max), 0.1), std::nullopt, &status);
  ASSERT_NE(goal, 0u) << status.message;
  const auto walking = std::chrono::steady_clock::now();
  run(4.0);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - walking).count();
  ASSERT_TRUE(host_->walking());
  EXPECT_GE(host_->controller().stepResults().size(), 1u);
  EXPECT_LT(wall_s, 4.0) << "4 s of a 1000-step walk took " << wall_s << " s of wall time";
  host_->cancel();
  run(5.0);
  ASSERT_NE(outcomeOf(goal), nullptr);
  EXPECT_EQ(outcomeOf(goal)->status.code, StatusCode::kPreempted);
  EXPECT_EQ(outcomeOf(goal)->status.message.rfind("cancelled: stopped in double support after ", 0), 0u)
      << outcomeOf(goal)->status.message;
}

TEST_F(ControllerHostTest, AFallAbortsTheGoal) {
  run(3.0);
  Outcome status;
  const std::uint64_t goal = host_->walk(forward(4, 0.1), std::nullopt, &status);
  run(2.0);
  robot_.tilt(1.0);
  run(0.1);
  EXPECT_TRUE(host_->fallen());
  ASSERT_NE(outcomeOf(goal), nullptr);
  EXPECT_EQ(outcomeOf(goal)->status.code, StatusCode::kFallDetected);
  EXPECT_EQ(host_->walk(forward(2, 0.1), std::nullopt, &status), 0u);
  EXPECT_EQ(status.code, StatusCode::kRobotNotReady);
}

TEST_F(ControllerHostTest, AResetEndsTheGoalAndStartsOver) {
  run(3.0);
  Outcome status;
  const std::uint64_t goal = host_->walk(forward(4, 0.1), std::nullopt, &status);
  run(2.0);
  robot_.resetClock();
  run(0.1);
  ASSERT_NE(outcomeOf(goal), nullptr);
  EXPECT_EQ(outcomeOf(goal)->status.code, StatusCode::kRobotNotReady);
  run(3.0);
  EXPECT_TRUE(host_->controller().atRest());
}

}  // namespace
}  // namespace safe_locomotion::control

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
