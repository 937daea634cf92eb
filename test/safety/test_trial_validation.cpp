// What a trial, a manual cost and a manual stiffness must satisfy before the database stores them.
#include "safe_locomotion/safety/trial_validation.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

using namespace safe_locomotion::safety;

namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// The sponge of Table IV: dF = 18.1 N, dP = 2.24 mm.
Trial sponge() {
  Trial trial;
  trial.label = "sponge";
  trial.foothold.frame_id = "map";
  trial.foothold.position = Eigen::Vector3d(1.2, 0.3, 0.02);
  trial.delta_force = 18.1;
  trial.delta_position = 2.24e-3;
  return trial;
}

// sponge() as it is stored: stamp, stiffness, cost and source filled in.
Trial storedSponge() {
  Trial trial = sponge();
  trial.stamp = 1765579000.5;
  trial.stiffness = trial.delta_force / trial.delta_position;
  trial.safety_cost = 8.586;
  trial.source = "ascertainment";
  return trial;
}

struct Case {
  const char* name;
  std::function<void(Trial&)> change;
  bool valid;
};

}  // namespace

TEST(TrialValidation, NewTrials) {
  const Case cases[] = {
      {"Table IV sponge", [](Trial&) {}, true},
      {"stamp and stiffness left 0 (filled in on record)", [](Trial& t) { t.stamp = 0.0; t.stiffness = 0.0; }, true},
      {"stiffness 1.9 % above dF/dP", [](Trial& t) { t.stiffness = 1.019 * t.delta_force / t.delta_position; }, true},
      {"empty label", [](Trial& t) { t.label.clear(); }, false},
      {"NaN dF", [](Trial& t) { t.delta_force = kNan; }, false},
      {"Inf dF", [](Trial& t) { t.delta_force = kInf; }, false},
      {"zero dF", [](Trial& t) { t.delta_force = 0.0; }, false},
      {"negative dP", [](Trial& t) { t.delta_position = -2.24e-3; }, false},
      {"Inf dP", [](Trial& t) { t.delta_position = kInf; }, false},
      {"negative stiffness", [](Trial& t) { t.stiffness = -8.08e3; }, false},
      {"stiffness 3 % below dF/dP", [](Trial& t) { t.stiffness = 0.97 * t.delta_force / t.delta_position; }, false},
      {"quaternion of norm 2", [](Trial& t) { t.foothold.orientation = Eigen::Quaterniond(2, 0, 0, 0); }, false},
      {"zero quaternion", [](Trial& t) { t.foothold.orientation = Eigen::Quaterniond(0, 0, 0, 0); }, false},
      {"Inf position", [](Trial& t) { t.foothold.position.z() = kInf; }, false},
      {"negative stamp", [](Trial& t) { t.stamp = -1.0; }, false},
  };
  for (const Case& c : cases) {
    Trial trial = sponge();
    c.change(trial);
    const std::string problem = validateNewTrial(trial);
    EXPECT_EQ(problem.empty(), c.valid) << c.name << ": '" << problem << "'";
  }
}

TEST(TrialValidation, StoredTrialsNeedEveryFieldSet) {
  const Case cases[] = {
      {"complete", [](Trial&) {}, true},
      {"stamp 0", [](Trial& t) { t.stamp = 0.0; }, false},
      {"stiffness 0", [](Trial& t) { t.stiffness = 0.0; }, false},
      {"negative cost", [](Trial& t) { t.safety_cost = -1.0; }, false},
      {"NaN cost", [](Trial& t) { t.safety_cost = kNan; }, false},
      {"empty source", [](Trial& t) { t.source.clear(); }, false},
      {"a bad new-trial field (dP 0)", [](Trial& t) { t.delta_position = 0.0; }, false},
  };
  for (const Case& c : cases) {
    Trial trial = storedSponge();
    c.change(trial);
    const std::string problem = validateStoredTrial(trial);
    EXPECT_EQ(problem.empty(), c.valid) << c.name << ": '" << problem << "'";
  }
}

TEST(TrialValidation, ManualCost) {
  EXPECT_TRUE(validateManualCost(0.0).empty());
  EXPECT_TRUE(validateManualCost(8.59).empty());
  for (double bad : {-1e-9, kNan, kInf, -kInf}) EXPECT_FALSE(validateManualCost(bad).empty()) << bad;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
