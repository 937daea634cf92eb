// What a trial, a manual cost and a manual stiffness must satisfy before the database stores them.
#include "safe_locomotion/safety/trial_validation.hpp"

#include "safe_locomotion/safety/safety_cost.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
      // The ranges: Eq. 5 and Eq. 6 stay finite for everything accepted.
      {"dF and dP at their smallest (k = 1e3 N/m)", [](Trial& t) { t.delta_force = kMinDeltaForce; t.delta_position = kMinDeltaPosition; }, true},
      {"dF and dP at their largest (k = 1e6 N/m)", [](Trial& t) { t.delta_force = kMaxDeltaForce; t.delta_position = kMaxDeltaPosition; }, true},
      {"denormal dF over 1 m (k = 1e-320 N/m, c_s was inf)", [](Trial& t) { t.delta_force = 1e-320; t.delta_position = 1.0; }, false},
      {"1e308 N over 1e-308 m (k = inf, was an exception)", [](Trial& t) { t.delta_force = 1e308; t.delta_position = 1e-308; }, false},
      {"dF just below its range", [](Trial& t) { t.delta_force = 0.999e-3; }, false},
      {"dF above its range", [](Trial& t) { t.delta_force = 1.001e6; t.delta_position = 0.5; }, false},
      {"dP below its range", [](Trial& t) { t.delta_position = 0.999e-6; t.delta_force = 1e-3; }, false},
      {"dP above its range", [](Trial& t) { t.delta_position = 1.001; t.delta_force = 1e3; }, false},
      {"dF/dP below 1 N/m", [](Trial& t) { t.delta_force = 1e-3; t.delta_position = 1.1e-3; }, false},
      {"dF/dP above 1e9 N/m", [](Trial& t) { t.delta_force = 1e4; t.delta_position = 9e-6; }, false},
      {"dF/dP of 5e8 N/m", [](Trial& t) { t.delta_force = 5e2; t.delta_position = 1e-6; }, true},
      {"given stiffness 1e300", [](Trial& t) { t.stiffness = 1e300; }, false},
      {"given stiffness denormal", [](Trial& t) { t.stiffness = 1e-320; }, false},
      {"position 1e6 m", [](Trial& t) { t.foothold.position.x() = -1e6; }, true},
      {"position 1e300 m", [](Trial& t) { t.foothold.position.y() = 1e300; }, false},
      // Text fields.
      {"label of 128 bytes", [](Trial& t) { t.label = std::string(kMaxLabelBytes, 'a'); }, true},
      {"label of 129 bytes", [](Trial& t) { t.label = std::string(kMaxLabelBytes + 1, 'a'); }, false},
      {"label of 10^5 bytes", [](Trial& t) { t.label = std::string(100000, 'a'); }, false},
      {"UTF-8 label", [](Trial& t) { t.label = "Schaumstoff_\xC3\xA4_\xE2\x82\xAC"; }, true},
      {"label starting with NUL", [](Trial& t) { t.label = std::string("\0sponge", 7); }, false},
      {"label with an embedded NUL", [](Trial& t) { t.label = std::string("spo\0nge", 7); }, false},
      {"label with a newline", [](Trial& t) { t.label = "sponge\nboard"; }, false},
      {"label with DEL", [](Trial& t) { t.label = "sponge\x7F"; }, false},
      {"label with a stray continuation byte", [](Trial& t) { t.label = "sponge\x80"; }, false},
      {"label with a truncated sequence", [](Trial& t) { t.label = "sponge\xE2\x82"; }, false},
      {"label with an overlong NUL", [](Trial& t) { t.label = "sponge\xC0\x80"; }, false},
      {"label with an overlong slash", [](Trial& t) { t.label = "sponge\xE0\x80\xAF"; }, false},
      {"label with a surrogate", [](Trial& t) { t.label = "sponge\xED\xA0\x80"; }, false},
      {"label beyond U+10FFFF", [](Trial& t) { t.label = "sponge\xF4\x90\x80\x80"; }, false},
      {"empty frame (not given)", [](Trial& t) { t.foothold.frame_id.clear(); }, true},
      {"frame unknown to anyone (stored as given)", [](Trial& t) { t.foothold.frame_id = "no_such_frame"; }, true},
      {"frame with a NUL", [](Trial& t) { t.foothold.frame_id = std::string("map\0", 4); }, false},
      {"frame of 257 bytes", [](Trial& t) { t.foothold.frame_id = std::string(kMaxFrameIdBytes + 1, 'f'); }, false},
      {"source with a tab", [](Trial& t) { t.source = "by\thand"; }, false},
      {"source of 257 bytes", [](Trial& t) { t.source = std::string(kMaxSourceBytes + 1, 's'); }, false},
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
  for (double good : {0.0, 8.59, kMaxManualCost}) EXPECT_TRUE(validateManualCost(good).empty()) << good;
  for (double bad : {-1e-9, kNan, kInf, -kInf, 1e300, 1.000001 * kMaxManualCost}) {
    EXPECT_FALSE(validateManualCost(bad).empty()) << bad;
  }
}

TEST(TrialValidation, ManualStiffness) {
  for (double good : {kMinStiffness, 8.08e3, kMaxStiffness}) EXPECT_TRUE(validateManualStiffness(good).empty()) << good;
  for (double bad : {0.0, -1.0, 0.999, 1e-320, 1.001e9, 1e300, kNan, kInf}) {
    EXPECT_FALSE(validateManualStiffness(bad).empty()) << bad;
  }
}

TEST(TrialValidation, EveryAcceptedStiffnessGivesAFiniteCost) {
  // Eq. 6 at both ends of the stiffness range, with the paper's and with extreme parameters.
  for (const SafetyCostParameters& parameters :
       {SafetyCostParameters{}, SafetyCostParameters{1e3, 1e9}, SafetyCostParameters{1e-6, 1e-6}}) {
    for (double k : {kMinStiffness, kMaxStiffness}) {
      const double cost = safetyCost(k, parameters);
      EXPECT_TRUE(std::isfinite(cost) && cost >= 0.0) << "k = " << k << " w = " << parameters.weight << ": " << cost;
    }
  }
}

TEST(TrialValidation, MessagesNameTheFieldAndTheRange) {
  Trial trial = sponge();
  trial.delta_force = 1e-320;
  trial.delta_position = 1.0;
  const std::string problem = validateNewTrial(trial);
  EXPECT_NE(problem.find("delta_force"), std::string::npos) << problem;
  EXPECT_NE(problem.find("[0.001, 1e+06] N"), std::string::npos) << problem;
  trial = sponge();
  trial.label = std::string("\0sponge", 7);
  EXPECT_NE(validateNewTrial(trial).find("control character"), std::string::npos) << validateNewTrial(trial);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
