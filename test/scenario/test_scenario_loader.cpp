// Scenario loader: the shipped worlds load and say what they should; bad files fail with the key path.
// Runs with the package root as working directory (paths below are relative to it).
#include "safe_locomotion/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace sc = safe_locomotion::scenario;

namespace {

const char* const kShippedWorlds[] = {"config/worlds/flat.yaml", "config/worlds/fig6.yaml",
                                      "config/worlds/fig9.yaml", "config/worlds/table3_bench.yaml"};

// Stiffness of the robot's own sole rubber and leg servos in series [N/m] (the worlds' design value).
constexpr double kRobotStiffness = 3.4e4;

// Series stiffness the robot measures on a material [N/m].
double measuredStiffness(double true_stiffness) { return 1.0 / (1.0 / true_stiffness + 1.0 / kRobotStiffness); }

// Highest point of a box, whatever its tilt [m].
double topOf(const sc::Object& o) {
  double top = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d local((corner & 1 ? 0.5 : -0.5) * o.size.x(), (corner & 2 ? 0.5 : -0.5) * o.size.y(),
                                (corner & 4 ? 0.5 : -0.5) * o.size.z());
    top = std::max(top, (o.pose * local).z());
  }
  return top;
}

double footprintArea(const sc::Object& o) { return o.size.x() * o.size.y(); }

// Objects of one material, e.g. the footholds.
std::vector<sc::Object> objectsOf(const sc::Scenario& s, const std::string& material) {
  std::vector<sc::Object> result;
  for (const auto& o : s.objects) {
    if (o.material == material) result.push_back(o);
  }
  return result;
}

// x-range covered by all objects of a material (centres +- half their x size; debris is small).
std::pair<double, double> xRangeOf(const sc::Scenario& s, const std::string& material) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& o : objectsOf(s, material)) {
    lo = std::min(lo, o.pose.translation().x() - o.size.x() / 2.0);
    hi = std::max(hi, o.pose.translation().x() + o.size.x() / 2.0);
  }
  return {lo, hi};
}

double distanceToLine(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d r = p - a;
  return std::abs(d.x() * r.y() - d.y() * r.x());
}

Eigen::Vector2d xy(const sc::Pose2D& p) { return {p.x, p.y}; }
Eigen::Vector2d xy(const sc::Object& o) { return o.pose.translation().head<2>(); }

}  // namespace

// ---------------------------------------------------------------- shipped worlds

TEST(ShippedWorlds, EveryWorldLoadsAndReferencesOnlyItsOwnMaterials) {
  for (const char* path : kShippedWorlds) {
    sc::Scenario s;
    ASSERT_NO_THROW(s = sc::loadScenario(path)) << path;
    EXPECT_FALSE(s.name.empty()) << path;
    EXPECT_FALSE(s.description.empty()) << path;
    EXPECT_EQ(s.frame_id, "map") << path;
    ASSERT_EQ(s.materials.count(s.floor.material), 1u) << path;
    EXPECT_EQ(s.materials.at(s.floor.material).label_id, 0) << path;
    for (const auto& o : s.objects) {
      EXPECT_EQ(s.materials.count(o.material), 1u) << path << ": " << o.name;
      EXPECT_TRUE(o.fixed || o.mass > 0.0) << path << ": " << o.name;
    }
    // Every material a world declares is used by the floor or an object.
    for (const auto& [name, material] : s.materials) {
      const bool used = name == s.floor.material || !objectsOf(s, name).empty();
      EXPECT_TRUE(used) << path << ": material " << name << " is declared but unused";
    }
  }
}

TEST(ShippedWorlds, MaterialsAreTheSameInEveryWorld) {
  // The classifier is trained on all worlds: one name must mean one label id and one physics.
  std::map<std::string, sc::Material> first;
  for (const char* path : kShippedWorlds) {
    const sc::Scenario s = sc::loadScenario(path);
    for (const auto& [name, m] : s.materials) {
      const auto [it, inserted] = first.emplace(name, m);
      if (inserted) continue;
      EXPECT_EQ(m.label_id, it->second.label_id) << path << ": " << name;
      EXPECT_EQ(m.stiffness, it->second.stiffness) << path << ": " << name;
      EXPECT_EQ(m.friction, it->second.friction) << path << ": " << name;
      EXPECT_EQ(m.appearance.color, it->second.appearance.color) << path << ": " << name;
      EXPECT_EQ(m.appearance.texture, it->second.appearance.texture) << path << ": " << name;
    }
  }
  std::map<int, std::string> name_of_label;
  for (const auto& [name, m] : first) {
    const auto [it, inserted] = name_of_label.emplace(m.label_id, name);
    EXPECT_TRUE(inserted) << name << " and " << it->second << " share label_id " << int(m.label_id);
  }
}

TEST(ShippedWorlds, SeriesStiffnessMatchesTableIIIWholeContact) {
  const sc::Scenario s = sc::loadScenario("config/worlds/table3_bench.yaml");
  const struct {
    const char* material;
    double paper_k;  // Table III, whole contact [N/m]
  } rows[] = {{"metal_frame", 2.72e4}, {"board", 1.41e4}, {"sponge", 9.79e3}};
  for (const auto& row : rows) {
    ASSERT_EQ(s.materials.count(row.material), 1u) << row.material;
    const double k = measuredStiffness(s.materials.at(row.material).stiffness);
    EXPECT_NEAR(k / row.paper_k, 1.0, 0.005) << row.material << ": measured " << k;
  }
  // The floor is rigid compared with the robot: it measures as the robot's own stiffness.
  EXPECT_GT(measuredStiffness(s.materials.at("floor").stiffness), 0.99 * kRobotStiffness);
}

TEST(ShippedWorlds, FlatIsAnEmptyFloorWithTheGoalTwoMetresAhead) {
  const sc::Scenario s = sc::loadScenario("config/worlds/flat.yaml");
  EXPECT_TRUE(s.objects.empty());
  ASSERT_TRUE(s.goal.has_value());
  EXPECT_DOUBLE_EQ(s.robot_start.x, 0.0);
  EXPECT_DOUBLE_EQ(s.robot_start.y, 0.0);
  EXPECT_NEAR((xy(*s.goal) - xy(s.robot_start)).norm(), 2.0, 1e-9);
  EXPECT_NEAR(s.goal->x - s.robot_start.x, 2.0, 1e-9) << "the goal is straight ahead (+x)";
}

// fig6 and fig9 share one layout idea: a debris band across the floor, crossed on one of two footholds.
struct CrossingCase {
  const char* path;
  double min_start_goal;  // [m]
  double max_start_goal;  // [m]
};

class CrossingWorld : public ::testing::TestWithParam<CrossingCase> {};

TEST_P(CrossingWorld, TwoFootholdsBridgeADebrisBandBetweenStartAndGoal) {
  const CrossingCase c = GetParam();
  const sc::Scenario s = sc::loadScenario(c.path);
  ASSERT_TRUE(s.goal.has_value()) << c.path;
  const Eigen::Vector2d start = xy(s.robot_start), goal = xy(*s.goal);
  const double distance = (goal - start).norm();
  EXPECT_GE(distance, c.min_start_goal) << c.path;
  EXPECT_LE(distance, c.max_start_goal) << c.path;

  const auto sponges = objectsOf(s, "sponge");
  const auto frames = objectsOf(s, "metal_frame");
  const auto debris = objectsOf(s, "debris");
  ASSERT_EQ(sponges.size(), 1u) << c.path;
  ASSERT_EQ(frames.size(), 1u) << c.path;
  ASSERT_GE(debris.size(), 30u) << c.path << ": the band is a field of pieces";
  const sc::Object& yellow = sponges.front();
  const sc::Object& gray = frames.front();

  EXPECT_GT(footprintArea(yellow), footprintArea(gray)) << c.path << ": the sponge is the larger foothold";
  EXPECT_LT(distanceToLine(xy(yellow), start, goal), distanceToLine(xy(gray), start, goal))
      << c.path << ": the sponge is the straighter crossing";

  // Footholds are fixed, a few cm tall, resting on the floor.
  for (const sc::Object* f : {&yellow, &gray}) {
    EXPECT_TRUE(f->fixed) << c.path << ": " << f->name;
    EXPECT_LE(f->size.z(), 0.10) << c.path << ": " << f->name;
    EXPECT_NEAR(f->pose.translation().z() - f->size.z() / 2.0, s.floor.height, 1e-9) << c.path << ": " << f->name;
  }

  // The band lies between start and goal, and each foothold spans its whole depth.
  const auto [band_lo, band_hi] = xRangeOf(s, "debris");
  EXPECT_GT(band_lo, start.x()) << c.path;
  EXPECT_LT(band_hi, goal.x()) << c.path;
  for (const sc::Object* f : {&yellow, &gray}) {
    EXPECT_LE(f->pose.translation().x() - f->size.x() / 2.0, band_lo + 1e-9) << c.path << ": " << f->name;
    EXPECT_GE(f->pose.translation().x() + f->size.x() / 2.0, band_hi - 1e-9) << c.path << ": " << f->name;
  }

  // The band reaches both side edges of the floor (less one debris cell): no way around it.
  double y_lo = INFINITY, y_hi = -INFINITY;
  for (const auto& d : debris) {
    y_lo = std::min(y_lo, d.pose.translation().y());
    y_hi = std::max(y_hi, d.pose.translation().y());
  }
  EXPECT_LT(y_lo, s.floor.center.y() - s.floor.size.y() / 2.0 + 0.10) << c.path;
  EXPECT_GT(y_hi, s.floor.center.y() + s.floor.size.y() / 2.0 - 0.10) << c.path;

  // Debris is unsteppable by shape: small footprints, standing taller than the footholds.
  const double foothold_top = std::max(topOf(yellow), topOf(gray));
  for (const auto& d : debris) {
    EXPECT_EQ(d.shape, sc::Shape::kBox) << c.path << ": " << d.name;
    EXPECT_LE(std::max(d.size.x(), d.size.y()), 0.12) << c.path << ": " << d.name;
    EXPECT_GT(topOf(d), foothold_top) << c.path << ": " << d.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Fig6AndFig9, CrossingWorld,
                         ::testing::Values(CrossingCase{"config/worlds/fig6.yaml", 2.3, 2.7},
                                           CrossingCase{"config/worlds/fig9.yaml", 2.5, 3.5}),
                         [](const ::testing::TestParamInfo<CrossingCase>& info) {
                           return std::string(info.param.path).find("fig6") != std::string::npos ? "fig6" : "fig9";
                         });

TEST(ShippedWorlds, Table3BenchHasOneBlockPerMaterialInARow) {
  const sc::Scenario s = sc::loadScenario("config/worlds/table3_bench.yaml");
  EXPECT_FALSE(s.goal.has_value());
  ASSERT_EQ(s.objects.size(), 3u);
  std::map<std::string, int> count;
  for (const auto& o : s.objects) {
    ++count[o.material];
    EXPECT_TRUE(o.fixed) << o.name;
    EXPECT_NEAR(o.pose.translation().x(), s.objects.front().pose.translation().x(), 1e-9) << o.name << ": in a row";
    EXPECT_GT(o.pose.translation().x(), s.robot_start.x) << o.name << ": in front of the start";
    EXPECT_LT(o.pose.translation().x() - s.robot_start.x, 0.5) << o.name << ": near the start";
  }
  EXPECT_EQ(count["metal_frame"], 1);
  EXPECT_EQ(count["board"], 1);
  EXPECT_EQ(count["sponge"], 1);
}

// ---------------------------------------------------------------- parsing details

TEST(ParseScenario, DefaultsApplyToOmittedKeys) {
  const sc::Scenario s = sc::parseScenario(
      "materials:\n"
      "  floor: {label_id: 0, stiffness: 1.0e7}\n"
      "objects:\n"
      "  - {name: b, size: [0.1, 0.2, 0.3], pose: {position: [1, 2, 0.15]}, material: floor}\n"
      "robot:\n"
      "  start: {x: 0.5, y: -0.5}\n",
      "worlds/minimal.yaml");
  EXPECT_EQ(s.name, "minimal") << "name defaults to the file stem";
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.frame_id, "map");
  EXPECT_EQ(s.floor.material, "floor");
  EXPECT_EQ(s.floor.height, 0.0);
  EXPECT_EQ(s.floor.size, Eigen::Vector2d(10.0, 10.0));
  EXPECT_EQ(s.floor.center, Eigen::Vector2d(0.0, 0.0));
  const sc::Material& m = s.materials.at("floor");
  EXPECT_EQ(m.name, "floor");
  EXPECT_EQ(m.damping, 1.0e3);
  EXPECT_EQ(m.friction, 0.8);
  EXPECT_EQ(m.appearance.color, Eigen::Vector3d(0.5, 0.5, 0.5));
  EXPECT_EQ(m.appearance.texture, "plain");
  EXPECT_EQ(m.appearance.texture_scale, 0.05);
  EXPECT_EQ(m.appearance.texture_contrast, 0.2);
  ASSERT_EQ(s.objects.size(), 1u);
  const sc::Object& o = s.objects[0];
  EXPECT_EQ(o.shape, sc::Shape::kBox);
  EXPECT_TRUE(o.fixed);
  EXPECT_EQ(o.mass, 0.0);
  EXPECT_TRUE(o.pose.linear().isApprox(Eigen::Matrix3d::Identity(), 0.0)) << "rpy defaults to zero";
  EXPECT_EQ(s.robot_start.yaw, 0.0);
  EXPECT_FALSE(s.goal.has_value());
}

TEST(ParseScenario, RoundNumbersParseExactly) {
  const sc::Scenario s = sc::parseScenario(
      "name: exact\n"
      "floor: {height: -0.1, size: [4.5, 3.0], center: [1.25, 0.0]}\n"
      "materials:\n"
      "  floor: {label_id: 0, stiffness: 1.375e4, damping: 8.0e2, friction: 0.7,\n"
      "          appearance: {color: [0.95, 0.82, 0.12], texture: dots, texture_scale: 0.008, texture_contrast: 0.25}}\n"
      "objects:\n"
      "  - {name: b, size: [0.3, 0.26, 0.05], pose: {position: [0.1, -0.55, +0.025]}, material: floor,\n"
      "     fixed: false, mass: 2.5}\n"
      "robot: {start: {x: 0.3, y: 0.2, yaw: 1.5707963267948966}}\n"
      "goal: {x: 2.5, y: -0.1, yaw: -3.0e-1}\n");
  const sc::Material& m = s.materials.at("floor");
  EXPECT_EQ(m.stiffness, 13750.0);
  EXPECT_EQ(m.damping, 800.0);
  EXPECT_EQ(m.friction, 0.7);
  EXPECT_EQ(m.appearance.color, Eigen::Vector3d(0.95, 0.82, 0.12));
  EXPECT_EQ(m.appearance.texture_scale, 0.008);
  EXPECT_EQ(s.floor.height, -0.1);
  EXPECT_EQ(s.floor.size, Eigen::Vector2d(4.5, 3.0));
  EXPECT_EQ(s.floor.center, Eigen::Vector2d(1.25, 0.0));
  EXPECT_EQ(s.objects[0].size, Eigen::Vector3d(0.3, 0.26, 0.05));
  EXPECT_EQ(s.objects[0].pose.translation(), Eigen::Vector3d(0.1, -0.55, 0.025));
  EXPECT_FALSE(s.objects[0].fixed);
  EXPECT_EQ(s.objects[0].mass, 2.5);
  EXPECT_EQ(s.robot_start.x, 0.3);
  EXPECT_EQ(s.robot_start.y, 0.2);
  EXPECT_EQ(s.robot_start.yaw, 1.5707963267948966);
  ASSERT_TRUE(s.goal.has_value());
  EXPECT_EQ(s.goal->x, 2.5);
  EXPECT_EQ(s.goal->y, -0.1);
  EXPECT_EQ(s.goal->yaw, -0.3);
}

TEST(ParseScenario, ShapesStoreTheirSizeAsDocumented) {
  const sc::Scenario s = sc::parseScenario(
      "materials: {floor: {label_id: 0, stiffness: 1.0e7}}\n"
      "objects:\n"
      "  - {name: c, shape: cylinder, size: [0.1, 0.4], pose: {position: [0, 0, 0.2]}, material: floor}\n"
      "  - {name: s, shape: sphere, size: [0.15], pose: {position: [1, 0, 0.15]}, material: floor}\n"
      "robot: {start: {x: 0, y: 0}}\n");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].shape, sc::Shape::kCylinder);
  EXPECT_EQ(s.objects[0].size, Eigen::Vector3d(0.1, 0.1, 0.4)) << "cylinder: radius, radius, height";
  EXPECT_EQ(s.objects[1].shape, sc::Shape::kSphere);
  EXPECT_EQ(s.objects[1].size, Eigen::Vector3d(0.15, 0.15, 0.15)) << "sphere: radius x3";
}

TEST(ParseScenario, RpyIsFixedAxisRollPitchYaw) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): with roll = yaw = 90 deg, x -> y and y -> z.
  const auto rotationOf = [](const std::string& rpy) {
    return sc::parseScenario("materials: {floor: {label_id: 0, stiffness: 1.0e7}}\n"
                             "objects: [{name: b, size: [1, 1, 1], pose: {position: [0, 0, 0], rpy: " +
                             rpy + "}, material: floor}]\n"
                             "robot: {start: {x: 0, y: 0}}\n")
        .objects[0]
        .pose.linear();
  };
  const struct {
    const char* rpy;
    Eigen::Vector3d axis, image;
  } cases[] = {
      {"[0, 0, 1.5707963267948966]", Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()},
      {"[0, 1.5707963267948966, 0]", Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ()},
      {"[1.5707963267948966, 0, 0]", Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
      {"[1.5707963267948966, 0, 1.5707963267948966]", Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()},
      {"[1.5707963267948966, 0, 1.5707963267948966]", Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
  };
  for (const auto& c : cases) {
    const Eigen::Vector3d image = rotationOf(c.rpy) * c.axis;
    EXPECT_TRUE(image.isApprox(c.image, 1e-12)) << "rpy " << c.rpy << " maps " << c.axis.transpose() << " to "
                                                << image.transpose();
  }
}

TEST(ParseScenario, TheDocumentedCompleteExampleLoads) {
  // docs/scenario_format.md ends with a complete example; it must stay valid.
  std::ifstream file("docs/scenario_format.md");
  ASSERT_TRUE(file) << "docs/scenario_format.md not found";
  std::stringstream text;
  text << file.rdbuf();
  const std::string doc = text.str();
  const std::size_t section = doc.find("## A complete example");
  ASSERT_NE(section, std::string::npos);
  const std::size_t begin = doc.find("```yaml\n", section);
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = doc.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const sc::Scenario s = sc::parseScenario(doc.substr(begin + 8, end - begin - 8), "docs example");
  EXPECT_EQ(s.name, "example");
  EXPECT_EQ(s.materials.size(), 2u);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_FALSE(s.objects[1].fixed);
  EXPECT_EQ(s.objects[1].mass, 0.3);
  EXPECT_EQ(s.objects[1].shape, sc::Shape::kCylinder);
  ASSERT_TRUE(s.goal.has_value());
}

// ---------------------------------------------------------------- errors

TEST(LoadScenario, MissingFileAndDirectoryAreErrors) {
  const struct {
    const char* path;
    const char* why;
  } cases[] = {{"config/worlds/no_such_world.yaml", "no such file"}, {"config/worlds", "not a regular file"}};
  for (const auto& c : cases) {
    try {
      sc::loadScenario(c.path);
      ADD_FAILURE() << c.path << ": no error";
    } catch (const sc::ScenarioError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.path), std::string::npos) << what;
      EXPECT_NE(what.find(c.why), std::string::npos) << what;
    }
  }
}

namespace {

// A valid document; each bad case replaces one line of it (by its key) or appends lines.
const char* const kValid =
    "materials:\n"
    "  floor: {label_id: 0, stiffness: 1.0e7, damping: 2.0e4, friction: 0.8}\n"
    "  sponge: {label_id: 3, stiffness: 1.375e4, appearance: {color: [0.95, 0.82, 0.12], texture: dots}}\n"
    "objects:\n"
    "  - {name: pad, size: [0.6, 0.8, 0.05], pose: {position: [1.25, -0.2, 0.025]}, material: sponge}\n"
    "  - {name: rock, size: [0.1, 0.1, 0.1], pose: {position: [2.0, 0.0, 0.05]}, material: floor}\n"
    "robot:\n"
    "  start: {x: 0.0, y: 0.0, yaw: 0.0}\n"
    "goal: {x: 2.5, y: 0.0}\n";

const char* const kFloorOnly = "materials: {floor: {label_id: 0, stiffness: 1.0e7}}\n";

struct BadCase {
  const char* name;
  std::string yaml;
  std::vector<std::string> expected;  // substrings of the error message
};

// kValid with the line starting with `prefix` replaced by `line` (or removed when line is empty).
std::string withLine(const std::string& prefix, const std::string& line) {
  std::string text = kValid;
  const std::size_t at = text.find(prefix);
  if (at == std::string::npos) return "PREFIX NOT FOUND: " + prefix;
  const std::size_t end = text.find('\n', at);
  text.replace(at, end + 1 - at, line.empty() ? "" : line + "\n");
  return text;
}

std::string pad(const std::string& fields) {
  return withLine("  - {name: pad", "  - {name: pad, " + fields + "}");
}

std::vector<BadCase> badCases() {
  const std::string sponge = "  sponge: {label_id: 3, ";
  return {
      {"syntax error", "materials: [\n  floor: {label_id: 0\n", {"bad.yaml: ", "YAML syntax error at line"}},
      {"tab indentation", "materials:\n\tfloor: {}\n", {"YAML syntax error at line 2"}},
      {"empty document", "", {"top level", "empty"}},
      {"only a comment", "# nothing\n", {"top level", "empty"}},
      {"list at top level", "- a\n- b\n", {"top level", "expected a map"}},
      {"unknown top-level key", std::string(kValid) + "materails: {}\n", {"materails", "unknown key"}},
      {"duplicate top-level key", std::string(kValid) + "goal: {x: 1, y: 0}\n", {"goal", "duplicate key"}},
      {"missing materials", "robot: {start: {x: 0, y: 0}}\n", {"materials", "missing required key"}},
      {"missing robot", std::string(kFloorOnly), {"robot", "missing required key"}},
      {"missing robot.start", std::string(kFloorOnly) + "robot: {}\n", {"robot.start", "missing required key"}},
      {"robot.start misspelt", withLine("  start:", "  begin: {x: 0, y: 0}"), {"robot.begin", "unknown key"}},
      {"missing start.x", withLine("  start:", "  start: {y: 0.0}"), {"robot.start.x", "missing required key"}},
      {"wrong-typed start.x", withLine("  start:", "  start: {x: [0], y: 0.0}"), {"robot.start.x", "expected a number"}},
      {"start off the floor", withLine("  start:", "  start: {x: 7.0, y: 0.0}"), {"robot.start", "outside the floor"}},
      {"goal off the floor", withLine("goal:", "goal: {x: 0.0, y: -5.5}"), {"goal", "outside the floor"}},
      {"goal yaw text", withLine("goal:", "goal: {x: 2.5, y: 0.0, yaw: north}"), {"goal.yaw", "expected a number"}},
      {"no materials", "materials: {}\nrobot: {start: {x: 0, y: 0}}\n", {"materials", "at least one"}},
      {"materials is a list", "materials: [floor]\nrobot: {start: {x: 0, y: 0}}\n", {"materials", "expected a map"}},
      {"duplicate material name", withLine("  sponge:", "  floor: {label_id: 3, stiffness: 1.0e4}"),
       {"materials.floor", "duplicate key"}},
      {"duplicate label_id", withLine("  sponge:", sponge.substr(0, 10) + "{label_id: 0, stiffness: 1.0e4}"),
       {"materials.sponge.label_id", "duplicate label_id 0", "floor"}},
      {"missing label_id", withLine("  sponge:", "  sponge: {stiffness: 1.0e4}"),
       {"materials.sponge.label_id", "missing required key"}},
      {"fractional label_id", withLine("  sponge:", "  sponge: {label_id: 1.5, stiffness: 1.0e4}"),
       {"materials.sponge.label_id", "expected an integer"}},
      {"octal-looking label_id", withLine("  sponge:", "  sponge: {label_id: 0x3, stiffness: 1.0e4}"),
       {"materials.sponge.label_id", "expected an integer"}},
      {"label_id out of range", withLine("  sponge:", "  sponge: {label_id: 256, stiffness: 1.0e4}"),
       {"materials.sponge.label_id", "[0, 255]"}},
      {"negative label_id", withLine("  sponge:", "  sponge: {label_id: -1, stiffness: 1.0e4}"),
       {"materials.sponge.label_id", "[0, 255]"}},
      {"missing stiffness", withLine("  sponge:", "  sponge: {label_id: 3}"),
       {"materials.sponge.stiffness", "missing required key"}},
      {"stiffness text", withLine("  sponge:", sponge + "stiffness: soft}"),
       {"materials.sponge.stiffness", "expected a number", "'soft'"}},
      {"stiffness quoted", withLine("  sponge:", sponge + "stiffness: \"1.0e4\"}"),
       {"materials.sponge.stiffness", "quoted string"}},
      {"stiffness zero", withLine("  sponge:", sponge + "stiffness: 0}"), {"materials.sponge.stiffness", "> 0"}},
      {"stiffness negative", withLine("  sponge:", sponge + "stiffness: -1.0e4}"),
       {"materials.sponge.stiffness", "> 0"}},
      {"stiffness infinite", withLine("  sponge:", sponge + "stiffness: .inf}"),
       {"materials.sponge.stiffness", "infinity"}},
      {"stiffness out of range", withLine("  sponge:", sponge + "stiffness: 1e999}"),
       {"materials.sponge.stiffness", "out of range"}},
      {"damping zero", withLine("  sponge:", sponge + "stiffness: 1.0e4, damping: 0.0}"),
       {"materials.sponge.damping", "> 0"}},
      {"friction negative", withLine("  sponge:", sponge + "stiffness: 1.0e4, friction: -0.1}"),
       {"materials.sponge.friction", ">= 0"}},
      {"friction NaN", withLine("  sponge:", sponge + "stiffness: 1.0e4, friction: .nan}"),
       {"materials.sponge.friction", "NaN"}},
      {"collapse_force zero", withLine("  sponge:", sponge + "stiffness: 1.0e4, collapse_force: 0.0}"),
       {"materials.sponge.collapse_force", "> 0"}},
      {"unknown material key", withLine("  sponge:", sponge + "stiffness: 1.0e4, stifness: 2.0}"),
       {"materials.sponge.stifness", "unknown key"}},
      {"material name with space", withLine("  sponge:", "  soft sponge: {label_id: 3, stiffness: 1.0e4}"),
       {"materials.soft sponge", "may contain only"}},
      {"unknown texture", withLine("  sponge:", sponge + "stiffness: 1.0e4, appearance: {texture: marble}}"),
       {"materials.sponge.appearance.texture", "unknown texture 'marble'"}},
      {"colour above 1", withLine("  sponge:", sponge + "stiffness: 1.0e4, appearance: {color: [1.5, 0, 0]}}"),
       {"materials.sponge.appearance.color[0]", "[0, 1]"}},
      {"colour of two", withLine("  sponge:", sponge + "stiffness: 1.0e4, appearance: {color: [1, 0]}}"),
       {"materials.sponge.appearance.color", "list of 3"}},
      {"contrast above 1", withLine("  sponge:", sponge + "stiffness: 1.0e4, appearance: {texture_contrast: 2}}"),
       {"materials.sponge.appearance.texture_contrast", "[0, 1]"}},
      {"unknown appearance key", withLine("  sponge:", sponge + "stiffness: 1.0e4, appearance: {colour: [1, 0, 0]}}"),
       {"materials.sponge.appearance.colour", "unknown key"}},
      {"unknown floor material", withLine("robot:", "floor: {material: concrete}\nrobot:"),
       {"floor.material", "unknown floor material 'concrete'"}},
      {"floor material not label 0", withLine("robot:", "floor: {material: sponge}\nrobot:"),
       {"floor.material", "label_id 0"}},
      {"floor size zero", withLine("robot:", "floor: {size: [4.0, 0.0]}\nrobot:"), {"floor.size[1]", "> 0"}},
      {"floor size 1e300", withLine("robot:", "floor: {size: [1e300, 4.0]}\nrobot:"), {"floor.size[0]", "at most 2000"}},
      {"floor height 1e300", withLine("robot:", "floor: {height: 1e300}\nrobot:"), {"floor.height", "at most 1000"}},
      {"floor size of three", withLine("robot:", "floor: {size: [4.0, 1.0, 1.0]}\nrobot:"),
       {"floor.size", "list of 2"}},
      {"floor typo", withLine("robot:", "floor: {hieght: 0.1}\nrobot:"), {"floor.hieght", "unknown key"}},
      {"objects is a map", std::string(kFloorOnly) + "objects: {pad: {}}\nrobot: {start: {x: 0, y: 0}}\n",
       {"objects", "expected a list"}},
      {"missing object name", withLine("  - {name: pad", "  - {size: [1, 1, 1], pose: {position: [1, 0, 0.5]}, material: floor}"),
       {"objects[0].name", "missing required key"}},
      {"unknown material", pad("size: [0.6, 0.8, 0.05], pose: {position: [1, 0, 0]}, material: foam"),
       {"objects[0].material", "unknown material 'foam'"}},
      {"unknown shape", pad("shape: cone, size: [0.6, 0.8, 0.05], pose: {position: [1, 0, 0]}, material: sponge"),
       {"objects[0].shape", "unknown shape 'cone'"}},
      {"box size of two", pad("size: [0.6, 0.8], pose: {position: [1, 0, 0]}, material: sponge"),
       {"objects[0].size", "list of 3"}},
      {"cylinder size of three",
       pad("shape: cylinder, size: [0.1, 0.1, 0.4], pose: {position: [1, 0, 0]}, material: sponge"),
       {"objects[0].size", "list of 2"}},
      {"size zero", pad("size: [0.6, 0.8, 0.0], pose: {position: [1, 0, 0]}, material: sponge"),
       {"objects[0].size[2]", "> 0"}},
      {"size negative", pad("size: [-0.6, 0.8, 0.05], pose: {position: [1, 0, 0]}, material: sponge"),
       {"objects[0].size[0]", "> 0"}},
      // Bounds that keep a world simulable (a reset request names any file).
      {"size 1e300", pad("size: [1e300, 0.8, 0.05], pose: {position: [1, 0, 0]}, material: sponge"),
       {"objects[0].size[0]", "at most 100"}},
      {"position 1e300", pad("size: [0.6, 0.8, 0.05], pose: {position: [1, 1e300, 0]}, material: sponge"),
       {"objects[0].pose.position[1]", "at most 1000"}},
      {"size is a number", pad("size: 0.6, pose: {position: [1, 0, 0]}, material: sponge"),
       {"objects[0].size", "list of 3"}},
      {"missing pose", pad("size: [0.6, 0.8, 0.05], material: sponge"), {"objects[0].pose", "missing required key"}},
      {"pose typo", pad("size: [0.6, 0.8, 0.05], pose: {positon: [1, 0, 0]}, material: sponge"),
       {"objects[0].pose.positon", "unknown key"}},
      {"position NaN", pad("size: [0.6, 0.8, 0.05], pose: {position: [1, .NaN, 0]}, material: sponge"),
       {"objects[0].pose.position[1]", "NaN"}},
      {"position plain nan", pad("size: [0.6, 0.8, 0.05], pose: {position: [1, nan, 0]}, material: sponge"),
       {"objects[0].pose.position[1]", "NaN"}},
      {"rpy infinite", pad("size: [0.6, 0.8, 0.05], pose: {position: [1, 0, 0], rpy: [0, -.inf, 0]}, material: sponge"),
       {"objects[0].pose.rpy[1]", "infinity"}},
      {"fixed not a bool", pad("size: [0.6, 0.8, 0.05], pose: {position: [1, 0, 0]}, material: sponge, fixed: maybe"),
       {"objects[0].fixed", "true or false"}},
      {"free without mass", pad("size: [0.6, 0.8, 0.05], pose: {position: [1, 0, 0]}, material: sponge, fixed: false"),
       {"objects[0]", "needs a mass"}},
      {"free with zero mass",
       pad("size: [0.6, 0.8, 0.05], pose: {position: [1, 0, 0]}, material: sponge, fixed: false, mass: 0"),
       {"objects[0].mass", "needs a mass"}},
      {"negative mass", pad("size: [0.6, 0.8, 0.05], pose: {position: [1, 0, 0]}, material: sponge, mass: -1"),
       {"objects[0].mass", ">= 0"}},
      {"unknown object key", pad("size: [0.6, 0.8, 0.05], pose: {position: [1, 0, 0]}, material: sponge, colour: red"),
       {"objects[0].colour", "unknown key"}},
      {"duplicate object name",
       withLine("  - {name: rock", "  - {name: pad, size: [0.1, 0.1, 0.1], pose: {position: [2, 0, 0.05]}, material: floor}"),
       {"objects[1].name", "duplicate object name 'pad'", "objects[0]"}},
  };
}

}  // namespace

TEST(ParseScenario, TheValidBaseDocumentLoads) {
  // The bad cases below differ from this document in one place each.
  const sc::Scenario s = sc::parseScenario(kValid, "bad.yaml");
  EXPECT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.objects.size(), 2u);
}

TEST(ParseScenario, BadDocumentsThrowWithFileKeyPathAndReason) {
  for (const BadCase& c : badCases()) {
    try {
      sc::parseScenario(c.yaml, "bad.yaml");
      ADD_FAILURE() << c.name << ": no error for\n" << c.yaml;
    } catch (const sc::ScenarioError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("bad.yaml: ", 0), 0u) << c.name << ": " << what;
      for (const std::string& expected : c.expected) {
        EXPECT_NE(what.find(expected), std::string::npos) << c.name << ": '" << expected << "' not in: " << what;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.name << ": not a ScenarioError: " << e.what();
    }
  }
}

TEST(ParseScenario, ErrorsNameTheLine) {
  // Line 5 is the `pad` object in kValid; its size is on that line.
  try {
    sc::parseScenario(pad("size: [0.6, 0.8, 0.0], pose: {position: [1, 0, 0]}, material: sponge"), "bad.yaml");
    ADD_FAILURE() << "no error";
  } catch (const sc::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("(line 5)"), std::string::npos) << e.what();
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
