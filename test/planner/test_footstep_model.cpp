// The footstep model file, step limits, planner parameters and the lattice successor table.
#include "safe_locomotion/planner/footstep_model.hpp"
#include "safe_locomotion/planner/lattice_successors.hpp"
#include "safe_locomotion/planner/planner_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace safe_locomotion::planner;

namespace {
const char* kModelFile = "config/chidori_footsteps.yaml";
const char* kParameterFile = "config/footstep_planner.yaml";
constexpr double kDeg = M_PI / 180.0;

const char* kMinimalModel = R"(
sole: {length: 0.22, width: 0.13}
nominal_separation: 0.2
limits: {max_forward: 0.3, max_backward: 0.15, min_lateral: 0.16, max_lateral: 0.32,
         max_turn_out_deg: 20, max_turn_in_deg: 20, max_step_up: 0.1, max_step_down: 0.1}
successors: {dx: [0.0, 0.1], lateral: [0.2], turn_deg: [0]}
)";
}  // namespace

TEST(FootstepModel, ChidoriFileHasThePaperRobotsLimits) {
  const FootstepModel model = loadFootstepModel(kModelFile);
  EXPECT_DOUBLE_EQ(model.sole.length, 0.22);
  EXPECT_DOUBLE_EQ(model.sole.width, 0.13);
  EXPECT_DOUBLE_EQ(model.limits.max_forward, 0.30);
  EXPECT_DOUBLE_EQ(model.limits.max_backward, 0.15);
  EXPECT_DOUBLE_EQ(model.limits.min_lateral, 0.16);
  EXPECT_DOUBLE_EQ(model.limits.max_lateral, 0.32);
  EXPECT_NEAR(model.limits.max_turn_out, 20 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(model.limits.max_step_up, 0.10);
  EXPECT_GT(model.successors.size(), 100u);
  EXPECT_TRUE(validate(model).empty()) << validate(model);
  for (const StepOffset& s : model.successors) {
    EXPECT_TRUE(withinStepLimits(model, {}, {s.dx, s.lateral, s.turn}, Leg::kLeft))
        << s.dx << " " << s.lateral << " " << s.turn;
  }
}

TEST(FootstepModel, ParseErrorsNameTheKey) {
  struct Case {
    const char* name;
    std::string from, to;  // replaced in the minimal model
    const char* expected;  // in the message
  };
  const Case cases[] = {
      {"missing sole", "sole: {length: 0.22, width: 0.13}", "", "sole"},
      {"non-number", "max_forward: 0.3", "max_forward: far", "max_forward"},
      {"lateral limits inverted", "max_lateral: 0.32", "max_lateral: 0.1", "lateral"},
      {"empty successor list", "dx: [0.0, 0.1]", "dx: []", "dx"},
      {"every successor outside the limits", "dx: [0.0, 0.1]", "dx: [0.5]", "successor set is empty"},
      {"syntax", "nominal_separation: 0.2", "nominal_separation: [", "YAML"},
  };
  EXPECT_NO_THROW(parseFootstepModel(kMinimalModel));
  for (const Case& c : cases) {
    std::string text = kMinimalModel;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.name;
    text.replace(at, c.from.size(), c.to);
    try {
      parseFootstepModel(text, "model.yaml");
      ADD_FAILURE() << c.name << ": no error";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("model.yaml"), std::string::npos) << c.name;
    }
  }
  EXPECT_THROW(loadFootstepModel("no/such/file.yaml"), std::runtime_error);
}

TEST(FootstepModel, StepLimitsTable) {
  const FootstepModel model = loadFootstepModel(kModelFile);
  struct Case {
    const char* name;
    FootPose2D stance, swing;
    Leg swing_leg;
    bool allowed;
  };
  const Case cases[] = {
      {"left forward", {0, 0, 0}, {0.3, 0.2, 0}, Leg::kLeft, true},
      {"too far forward", {0, 0, 0}, {0.31, 0.2, 0}, Leg::kLeft, false},
      {"backward", {0, 0, 0}, {-0.15, 0.2, 0}, Leg::kLeft, true},
      {"too far back", {0, 0, 0}, {-0.16, 0.2, 0}, Leg::kLeft, false},
      {"right foot on the right", {0, 0, 0}, {0.1, -0.2, 0}, Leg::kRight, true},
      {"right foot crossing to the left", {0, 0, 0}, {0.1, 0.2, 0}, Leg::kRight, false},
      {"too close", {0, 0, 0}, {0.0, 0.15, 0}, Leg::kLeft, false},
      {"too wide", {0, 0, 0}, {0.0, 0.33, 0}, Leg::kLeft, false},
      {"turn out 20 deg", {0, 0, 0}, {0.0, 0.24, 20 * kDeg}, Leg::kLeft, true},
      {"turn out 25 deg", {0, 0, 0}, {0.0, 0.24, 25 * kDeg}, Leg::kLeft, false},
      {"inward turn making the toes touch", {0, 0, 0}, {0.0, 0.16, -20 * kDeg}, Leg::kLeft, false},
      {"rotated stance frame", {1, 1, M_PI / 2}, {0.8, 1.2, M_PI / 2}, Leg::kLeft, true},
  };
  for (const Case& c : cases) {
    std::string why;
    EXPECT_EQ(withinStepLimits(model, c.stance, c.swing, c.swing_leg, &why), c.allowed) << c.name << " " << why;
    if (!c.allowed) {
      EXPECT_FALSE(why.empty()) << c.name;
    }
  }
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI / 2 - 2 * M_PI), -M_PI / 2, 1e-12);
  const FootPose2D left = stanceFoot({1.0, 2.0, M_PI / 2}, Leg::kLeft, 0.2);
  EXPECT_NEAR(left.x, 0.9, 1e-12);
  EXPECT_NEAR(left.y, 2.0, 1e-12);
}

TEST(LatticeSuccessors, EverySnappedStepIsWithinTheLimits) {
  const FootstepModel model = loadFootstepModel(kModelFile);
  const LatticeSuccessors lattice(model, 0.02, 36);
  const double dtheta = 2 * M_PI / 36;
  std::size_t total = 0;
  for (int h = 0; h < 36; ++h) {
    for (Leg swing : {Leg::kLeft, Leg::kRight}) {
      const auto& steps = lattice.steps(h, swing);
      EXPECT_GT(steps.size(), model.successors.size() * 8 / 10) << "heading " << h;
      total += steps.size();
      for (const LatticeStep& s : steps) {
        const FootPose2D stance{0, 0, h * dtheta};
        const FootPose2D to{s.dx * 0.02, s.dy * 0.02, (h + s.dheading) * dtheta};
        std::string why;
        EXPECT_TRUE(withinStepLimits(model, stance, to, swing, &why)) << "heading " << h << ": " << why;
      }
    }
  }
  EXPECT_GT(total, 0u);
  // Two steps of 0.30 forward with the lateral change 0.16 move a foot sqrt(0.6^2 + 0.16^2) ~ 0.62 m;
  // turning steps reach a little further, never beyond two single steps.
  EXPECT_GE(lattice.twoStepReach(), std::hypot(0.6, 0.16) - 0.02);
  EXPECT_LE(lattice.twoStepReach(), 2.0 * lattice.oneStepReach());
  EXPECT_NEAR(lattice.oneStepReach(), std::hypot(0.30, 0.28), 0.02);
}

TEST(PlannerParameters, FileMatchesDefaultsAndBadValuesAreRejected) {
  const PlannerParameters file = loadPlannerParameters(kParameterFile);
  const PlannerParameters defaults;
  EXPECT_EQ(file.safety_weight, defaults.safety_weight);
  EXPECT_EQ(file.heuristic, defaults.heuristic);
  EXPECT_EQ(file.max_safety_cost, defaults.max_safety_cost);
  EXPECT_EQ(file.support.unknown_cost, defaults.support.unknown_cost);
  EXPECT_EQ(file.heading_count, defaults.heading_count);
  EXPECT_EQ(file.max_steps, defaults.max_steps);
  EXPECT_TRUE(validate(defaults).empty());
  struct Case {
    const char* name;
    const char* yaml;
  };
  const Case cases[] = {{"negative w_s", "safety_weight: -1"},
                        {"heuristic weight below 1", "heuristic_weight: 0.5"},
                        {"unknown heuristic", "heuristic: greedy"},
                        {"NaN c_max", "max_safety_cost: .nan"},
                        {"wrong type", "heading_count: many"},
                        {"zero time limit", "time_limit: 0"},
                        {"negative unknown cost", "unknown_cost: -2"},
                        {"lattice cell below the map cell", "lattice_resolution: 0.01"},
                        {"negative lattice cell", "lattice_resolution: -0.02"},
                        {"stale weight below 1", "stale_heuristic_weight: 0.9"},
                        {"stale weight above 2", "stale_heuristic_weight: 2.5"},
                        {"yaw tolerance below half a 10 degree bin", "goal_yaw_tolerance: 0.08"},
                        {"yaw tolerance below half a 20 degree bin", "heading_count: 18\ngoal_yaw_tolerance: 0.1"}};
  for (const Case& c : cases) {
    EXPECT_THROW(parsePlannerParameters(c.yaml), std::runtime_error) << c.name;
  }
  EXPECT_EQ(parsePlannerParameters("lattice_resolution: 0").lattice_resolution, 0.0) << "0 switches it off";
  HeuristicMode mode = HeuristicMode::kNone;
  EXPECT_TRUE(parseHeuristic("paper", &mode));
  EXPECT_EQ(mode, HeuristicMode::kPaper);
  EXPECT_FALSE(parseHeuristic("Paper", &mode));
  EXPECT_EQ(mode, HeuristicMode::kPaper);
}
