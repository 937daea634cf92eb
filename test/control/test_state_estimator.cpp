// State estimation from encoders, F/T and IMU: with exact joint readings the estimate reproduces the
// true soles and waist; the anchor moves to the other sole when that one bears most of the load
// (a compliant foothold then does not drift the height); the leg
// compliance is folded in from the force; the IMU's heading is not trusted, its gyro is (with its
// bias learned while standing still); bad samples are refused.
#include "safe_locomotion/control/leg_kinematics.hpp"
#include "safe_locomotion/control/state_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::control {
namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw = 0.0, double pitch = 0.0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  return p;
}

struct Rig {
  EstimatorModel model;
  std::array<LegJoints, 2> joints(const Eigen::Isometry3d& waist, const std::array<Eigen::Isometry3d, 2>& soles) const {
    std::array<LegJoints, 2> q;
    for (std::size_t j = 0; j < 2; ++j) {
      const IkResult ik = solveLegIkWorld(model.legs[j], waist, soles[j]);
      EXPECT_EQ(ik.status, IkStatus::kOk) << "leg " << j;
      q[j] = ik.joints;
    }
    return q;
  }
};

double distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) { return (a.translation() - b.translation()).norm(); }

TEST(StateEstimator, FollowsAWalkThroughAnchorSwitches) {
  Rig rig;
  StateEstimator estimator(rig.model, {});
  std::array<Eigen::Isometry3d, 2> soles{pose(0.0, 0.1, 0.0), pose(0.0, -0.1, 0.0)};
  ASSERT_EQ(estimator.reset(soles), "");
  // Phases: (waist, soles, forces). The right foot steps to 0.2, then the left to 0.4 on a 5 cm block.
  struct Phase { Eigen::Isometry3d waist; std::array<Eigen::Isometry3d, 2> soles; std::array<double, 2> force; Leg anchor; };
  const Phase phases[] = {
      {pose(0.0, 0.0, 0.6), {pose(0.0, 0.1, 0.0), pose(0.0, -0.1, 0.0)}, {330, 330}, Leg::kLeft},
      {pose(0.02, 0.08, 0.6), {pose(0.0, 0.1, 0.0), pose(0.0, -0.1, 0.0)}, {650, 10}, Leg::kLeft},
      {pose(0.05, 0.08, 0.6, 0.1), {pose(0.0, 0.1, 0.0), pose(0.1, -0.1, 0.05, 0.2)}, {650, 0}, Leg::kLeft},
      {pose(0.1, 0.0, 0.6, 0.1), {pose(0.0, 0.1, 0.0), pose(0.2, -0.1, 0.0, 0.2)}, {330, 330}, Leg::kLeft},
      {pose(0.2, -0.08, 0.6, 0.1), {pose(0.0, 0.1, 0.0), pose(0.2, -0.1, 0.0, 0.2)}, {5, 650}, Leg::kRight},
      {pose(0.25, -0.05, 0.62, 0.2), {pose(0.2, 0.1, 0.1, 0.2), pose(0.2, -0.1, 0.0, 0.2)}, {0, 650}, Leg::kRight},
      {pose(0.3, 0.0, 0.63, 0.2), {pose(0.4, 0.1, 0.05, 0.2), pose(0.2, -0.1, 0.0, 0.2)}, {330, 330}, Leg::kRight},
  };
  for (const Phase& p : phases) {
    const StateEstimate& e = estimator.update(0.001, rig.joints(p.waist, p.soles), p.force,
                                              Eigen::Quaterniond(p.waist.linear()));
    ASSERT_TRUE(e.valid);
    EXPECT_EQ(e.anchor, p.anchor);
    EXPECT_LT(distance(e.waist, p.waist), 1e-5) << "waist " << e.waist.translation().transpose();
    EXPECT_LT(distance(e.sole[0], p.soles[0]), 1e-5) << "left " << e.sole[0].translation().transpose();
    EXPECT_LT(distance(e.sole[1], p.soles[1]), 1e-5) << "right " << e.sole[1].translation().transpose();
    EXPECT_NEAR(wrapAngle(yawOf(e.sole[1]) - yawOf(p.soles[1])), 0.0, 1e-6);
  }
}

TEST(StateEstimator, ImuHeadingIsIgnoredItsTiltIsUsed) {
  Rig rig;
  StateEstimator estimator(rig.model, {});
  const std::array<Eigen::Isometry3d, 2> soles{pose(0.0, 0.1, 0.0), pose(0.0, -0.1, 0.0)};
  ASSERT_EQ(estimator.reset(soles), "");
  const Eigen::Isometry3d waist = pose(0.0, 0.0, 0.6, 0.0, 0.05);  // leaning forward 0.05 rad
  const std::array<LegJoints, 2> q = rig.joints(waist, soles);
  // The IMU says the same tilt but a heading 0.3 rad off (drift): the heading comes from the anchor.
  const Eigen::Quaterniond imu(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::Quaterniond(waist.linear()));
  const StateEstimate& e = estimator.update(0.001, q, {330, 330}, imu);
  EXPECT_NEAR(yawOf(e.waist), 0.0, 1e-9);
  EXPECT_LT(distance(e.waist, waist), 1e-6);
  EXPECT_LT(distance(e.sole[1], soles[1]), 1e-6);
}

// A loaded sole on a soft foothold pitches and rolls under its load; only its heading is the
// ground's. The old estimate kept the anchor's whole orientation from when it took the load, which
// turned a later tilt of a turned sole into a heading error (0.7 deg after the Fig. 9 metal-frame
// crossing).
TEST(StateEstimator, AnAnchorThatTiltsUnderItsLoadKeepsItsHeading) {
  Rig rig;
  StateEstimator estimator(rig.model, {});
  const Eigen::Isometry3d left = pose(0.0, 0.1, 0.0, 0.35), right = pose(0.0, -0.1, 0.0);
  ASSERT_EQ(estimator.reset({left, right}), "");
  ASSERT_TRUE(estimator.update(0.001, rig.joints(pose(0.0, 0.0, 0.6, 0.17), {left, right}), {650, 0},
                               Eigen::Quaterniond(pose(0.0, 0.0, 0.6, 0.17).linear()))
                  .valid);
  // The left sole (turned 20 deg) tilts 0.13 rad about a horizontal axis (no twist about the
  // vertical), the waist stays upright.
  Eigen::Isometry3d tilted = left;
  tilted.linear() = Eigen::AngleAxisd(0.13, Eigen::Vector3d(0.8, 0.6, 0.0)).toRotationMatrix() * left.linear();
  const Eigen::Isometry3d waist = pose(0.0, 0.0, 0.6, 0.17);
  Eigen::Isometry3d swing = pose(0.05, -0.12, 0.05);
  const StateEstimate& e =
      estimator.update(0.001, rig.joints(waist, {tilted, swing}), {650, 0}, Eigen::Quaterniond(waist.linear()));
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(wrapAngle(yawOf(e.waist) - 0.17), 0.0, 1e-4) << "waist heading";
  EXPECT_LT((e.sole[0].linear() - tilted.linear()).norm(), 1e-4) << "anchor orientation";
  EXPECT_LT(distance(e.sole[1], swing), 1e-4) << e.sole[1].translation().transpose();
}

TEST(StateEstimator, LegComplianceAndRubberAreSpringDampersDrivenByTheForce) {
  Rig rig;
  rig.model.leg_stiffness = 4.0e4;
  rig.model.leg_damping = 1.6e3;  // time constant 40 ms
  rig.model.rubber_stiffness = 3.0e5;
  StateEstimator estimator(rig.model, {});
  const std::array<Eigen::Isometry3d, 2> soles{pose(0, 0.1, 0), pose(0, -0.1, 0)};
  const std::array<LegJoints, 2> q = rig.joints(pose(0, 0, 0.6), soles);
  const double rigid = estimator.soleInWaist(Leg::kLeft, q[0], 0.0).translation().z();
  EXPECT_NEAR(estimator.soleInWaist(Leg::kLeft, q[0], 0.01).translation().z() - rigid, 0.01, 1e-12);
  ASSERT_EQ(estimator.reset(soles), "");
  estimator.update(0.001, q, {400, 0}, std::nullopt);  // the first sample settles the springs
  EXPECT_NEAR(estimator.legDeflection()[0], 400 / 4.0e4, 1e-12);
  EXPECT_NEAR(estimator.rubberCompression()[0], 400 / 3.0e5, 1e-12);
  EXPECT_NEAR(estimator.legDeflection()[1], 0.0, 1e-12);
  // A step of the force to 800 N: after one time constant the deflection made 63 % of the way.
  for (int i = 0; i < 40; ++i) estimator.update(0.001, q, {800, 0}, std::nullopt);
  EXPECT_NEAR(estimator.legDeflection()[0], 0.01 + 0.01 * (1 - std::exp(-1.0)), 1e-6);
  EXPECT_NEAR(estimator.rubberCompression()[0], 800 / 3.0e5, 1e-9) << "no damping: the rubber follows at once";
  // The anchor sole sinks with the rubber's compression; the ground under it stays.
  EXPECT_NEAR(estimator.estimate().sole[0].translation().z(), -(800 - 400) / 3.0e5, 1e-9);
}

// Both soles on a compliant foothold (the Fig. 9 metal frame: 1.36e5 N/m, 4.9 mm under the whole
// weight), which the encoders cannot see: the weight shifts from foot to foot eight times, each sole
// sinking and springing back with its load. Each shift loses (2 share - 1) of the sink: the unseen
// spring-back of the old anchor down to 1 - share of its load, less the unseen sink of the new one
// from share up. Held until unloaded (share 1), each shift lost the whole spring-back.
TEST(StateEstimator, ACompliantFootholdDriftsTheHeightByTheHandoverShare) {
  Rig rig;
  const double weight = 660.0, ground_stiffness = 1.36e5, sink = weight / ground_stiffness;
  const int shifts = 8;
  const auto height_error_after_shifts = [&](const EstimatorParameters& parameters) {
    StateEstimator estimator(rig.model, parameters);
    const Eigen::Isometry3d waist = pose(0.0, 0.0, 0.6);
    const auto soles_under = [&](const std::array<double, 2>& force) {
      return std::array<Eigen::Isometry3d, 2>{pose(0.0, 0.1, -force[0] / ground_stiffness),
                                              pose(0.0, -0.1, -force[1] / ground_stiffness)};
    };
    EXPECT_EQ(estimator.reset(soles_under({weight, 0.0})), "");
    for (int shift = 0; shift < shifts; ++shift) {
      for (int i = 0; i <= 1000; ++i) {
        const double to_right = (shift % 2 == 0 ? i : 1000 - i) / 1000.0;
        const std::array<double, 2> force{weight * (1.0 - to_right), weight * to_right};
        EXPECT_TRUE(estimator.update(0.001, rig.joints(waist, soles_under(force)), force, Eigen::Quaterniond::Identity()).valid);
      }
    }
    return std::abs(estimator.estimate().waist.translation().z() - waist.translation().z());
  };
  const double share = EstimatorParameters{}.anchor_handover_share;
  EXPECT_NEAR(height_error_after_shifts({}), shifts * (2 * share - 1) * sink, 0.05 * shifts * sink);
  EstimatorParameters hold_until_unloaded;
  hold_until_unloaded.anchor_handover_share = 1.0;
  const double held = height_error_after_shifts(hold_until_unloaded);
  EXPECT_NEAR(held, shifts * sink, 0.1 * shifts * sink);
  EXPECT_LT(height_error_after_shifts({}), 0.25 * held);
}

// A loaded sole that twists on the ground turns the whole robot with it; the joints do not change,
// so only the gyro sees it. Its bias is learned while both feet stand still.
TEST(StateEstimator, TheGyroSeesATwistOfTheLoadedSoleAndItsBiasIsLearnedAtRest) {
  Rig rig;
  StateEstimator estimator(rig.model, {});
  const std::array<Eigen::Isometry3d, 2> soles{pose(0.0, 0.1, 0.0), pose(0.0, -0.1, 0.0)};
  ASSERT_EQ(estimator.reset(soles), "");
  const Eigen::Isometry3d waist = pose(0.0, 0.0, 0.6);
  const Eigen::Quaterniond upright(waist.linear());
  const std::array<LegJoints, 2> standing = rig.joints(waist, soles);
  const Eigen::Vector3d bias(0.002, -0.003, 0.004);
  // 3 s standing: the gyro reads only its bias.
  for (int i = 0; i < 3000; ++i) ASSERT_TRUE(estimator.update(0.001, standing, {330, 330}, upright, bias).valid);
  EXPECT_LT((estimator.gyroBias() - bias).norm(), 1e-9);
  EXPECT_NEAR(yawOf(estimator.estimate().waist), 0.0, 1e-9);
  // On the left foot alone, the robot twists 0.01 rad about that sole over 0.5 s: same joints, the
  // gyro reads the turn plus its bias.
  const Eigen::Isometry3d swing = pose(0.0, -0.1, 0.05);
  const std::array<LegJoints, 2> single = rig.joints(waist, {soles[0], swing});
  const double twist = 0.01;
  for (int i = 0; i < 500; ++i) {
    const double yaw = twist * (i + 1) / 500.0;
    const Eigen::Quaterniond imu(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * upright);
    ASSERT_TRUE(estimator.update(0.001, single, {660, 0}, imu, bias + Eigen::Vector3d(0, 0, twist / 0.5)).valid);
  }
  const StateEstimate& e = estimator.estimate();
  EXPECT_NEAR(yawOf(e.waist), twist, 1e-5);
  EXPECT_NEAR(yawOf(e.sole[0]), twist, 1e-5) << "the anchor turned with the robot";
  EXPECT_LT(distance(e.sole[0], soles[0]), 1e-9) << "about its own place";
  EXPECT_LT((estimator.gyroBias() - bias).norm(), 1e-9) << "nothing learned while on one foot";
  // Without the gyro the anchor's kinematics keep the old heading: the twist is invisible.
  EstimatorParameters kinematic_only;
  kinematic_only.use_gyro_heading = false;
  StateEstimator blind(rig.model, kinematic_only);
  ASSERT_EQ(blind.reset(soles), "");
  blind.update(0.001, standing, {330, 330}, upright, bias);
  blind.update(0.001, single, {660, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(twist, Eigen::Vector3d::UnitZ()) * upright),
               bias + Eigen::Vector3d(0, 0, twist / 0.001));
  EXPECT_NEAR(yawOf(blind.estimate().waist), 0.0, 1e-9);
}

TEST(StateEstimator, ResetAtOriginPutsTheFrameBetweenTheFeet) {
  Rig rig;
  StateEstimator estimator(rig.model, {});
  const std::array<LegJoints, 2> q = rig.joints(pose(0.3, 0.2, 0.6, 0.5), {pose(0.3, 0.3, 0, 0.5), pose(0.3, 0.1, 0, 0.5)});
  ASSERT_EQ(estimator.resetAtOrigin(q, {300, 300}), "");
  const StateEstimate& e = estimator.update(0.001, q, {300, 300}, std::nullopt);
  ASSERT_TRUE(e.valid);
  const Eigen::Vector3d middle = 0.5 * (e.sole[0].translation() + e.sole[1].translation());
  EXPECT_LT(middle.norm(), 1e-9);
  EXPECT_NEAR(yawOf(e.sole[0]), 0.0, 1e-9);
  EXPECT_NEAR(e.waist.translation().z(), 0.6, 1e-6);
}

TEST(StateEstimator, BadSamplesAndParametersAreRefused) {
  Rig rig;
  StateEstimator estimator(rig.model, {});
  std::array<LegJoints, 2> q{LegJoints::Zero(), LegJoints::Zero()};
  EXPECT_FALSE(estimator.update(0.001, q, {300, 300}, std::nullopt).valid) << "before reset";
  ASSERT_EQ(estimator.reset({pose(0, 0.1, 0), pose(0, -0.1, 0)}), "");
  q[1](2) = std::nan("");
  EXPECT_FALSE(estimator.update(0.001, q, {300, 300}, std::nullopt).valid);
  q[1](2) = 0.0;
  EXPECT_FALSE(estimator.update(0.001, q, {300, std::nan("")}, std::nullopt).valid);
  EXPECT_TRUE(estimator.update(0.001, q, {300, 300}, std::nullopt).valid);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.linear() *= 0.0;
  EXPECT_NE(estimator.reset({bad, bad}), "");
  EstimatorParameters p;
  p.contact_off = p.contact_on;
  EXPECT_THROW(StateEstimator(rig.model, p), std::invalid_argument);
  EstimatorParameters no_bias_time;
  no_bias_time.gyro_bias_time = 0.0;
  EXPECT_THROW(StateEstimator(rig.model, no_bias_time), std::invalid_argument);
  for (const double share : {0.4, 1.1, std::nan("")}) {
    EstimatorParameters bad_share;
    bad_share.anchor_handover_share = share;
    EXPECT_THROW(StateEstimator(rig.model, bad_share), std::invalid_argument) << share;
  }
  const Eigen::Vector3d nan_rate(0.0, 0.0, std::nan(""));
  EXPECT_FALSE(estimator.update(0.001, q, {300, 300}, Eigen::Quaterniond::Identity(), nan_rate).valid) << "NaN gyro";
}

}  // namespace
}  // namespace safe_locomotion::control

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
