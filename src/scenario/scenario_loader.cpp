// Reads and validates config/worlds/*.yaml into a Scenario. The schema is docs/scenario_format.md;
// every default below is listed there (and only there besides this file and scenario.hpp).
#include "safe_locomotion/scenario/scenario.hpp"

#include "safe_locomotion/common/text_file.hpp"

#include "yaml_field.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

namespace safe_locomotion::scenario {
namespace {

using detail::YamlField;

// Material names become classifier class names and database labels: keep them plain.
bool isPlainName(const std::string& name) {
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return false;
  }
  return !name.empty();
}

std::string readName(const YamlField& field) {
  const std::string name = field.text();
  if (!isPlainName(name)) field.fail("'" + name + "' may contain only letters, digits, '_', '-' and '.'");
  return name;
}

Eigen::Vector3d unitColor(const YamlField& field) {
  const std::vector<double> rgb = field.numbers(3);
  for (std::size_t i = 0; i < 3; ++i) {
    if (rgb[i] < 0.0 || rgb[i] > 1.0) field.elements()[i].fail("colour components must be in [0, 1]");
  }
  return {rgb[0], rgb[1], rgb[2]};
}

Appearance readAppearance(const YamlField& field) {
  field.expectMap({"color", "texture", "texture_scale", "texture_contrast"});
  Appearance appearance;
  if (auto f = field.optional("color")) appearance.color = unitColor(*f);
  if (auto f = field.optional("texture")) {
    static const std::set<std::string> kTextures{"plain", "checker", "stripes", "noise", "dots"};
    appearance.texture = f->text();
    if (kTextures.count(appearance.texture) == 0) {
      f->fail("unknown texture '" + appearance.texture + "' (allowed: plain, checker, stripes, noise, dots)");
    }
  }
  if (auto f = field.optional("texture_scale")) appearance.texture_scale = f->positive("[m]");
  if (auto f = field.optional("texture_contrast")) {
    appearance.texture_contrast = f->number();
    if (appearance.texture_contrast < 0.0 || appearance.texture_contrast > 1.0) f->fail("must be in [0, 1]");
  }
  return appearance;
}

Material readMaterial(const std::string& name, const YamlField& field) {
  field.expectMap({"label_id", "stiffness", "damping", "friction", "collapse_force", "appearance"});
  Material material;
  material.name = name;
  material.label_id = static_cast<std::uint8_t>(field.required("label_id").integer(0, 255));
  material.stiffness = field.required("stiffness").positive("[N/m]");
  if (auto f = field.optional("damping")) material.damping = f->positive("[N s/m]");
  if (auto f = field.optional("friction")) material.friction = f->nonNegative("[-]");
  if (auto f = field.optional("collapse_force")) material.collapse_force = f->positive("[N]");
  if (auto f = field.optional("appearance")) material.appearance = readAppearance(*f);
  return material;
}

std::map<std::string, Material> readMaterials(const YamlField& field) {
  std::map<std::string, Material> materials;
  std::map<int, std::string> owner_of_label;
  const auto entries = field.entries();
  if (entries.empty()) field.fail("at least one material is required");
  for (const auto& [name, value] : entries) {
    if (!isPlainName(name)) value.fail("material name '" + name + "' may contain only letters, digits, '_', '-' and '.'");
    Material material = readMaterial(name, value);
    const auto [it, inserted] = owner_of_label.emplace(material.label_id, name);
    if (!inserted) {
      value.required("label_id").fail("duplicate label_id " + std::to_string(material.label_id) +
                                      " (already used by material '" + it->second + "')");
    }
    materials.emplace(name, std::move(material));
  }
  return materials;
}

// Bounds that keep a world simulable (a reset request names any file): lengths, coordinates and the
// number of objects. The shipped worlds are far inside them.
constexpr double kMaxObjectLength = 100.0;  // [m]
constexpr double kMaxCoordinate = 1000.0;   // [m]
constexpr std::size_t kMaxObjects = 4096;

void expectAtMost(const YamlField& field, double value, double bound) {
  if (std::abs(value) > bound) {
    std::ostringstream why;
    why << "must be at most " << bound << " in magnitude [m], got " << value;
    field.fail(why.str());
  }
}

Eigen::Isometry3d readPose(const YamlField& field) {
  field.expectMap({"position", "rpy"});
  const std::vector<double> p = field.required("position").numbers(3);
  const std::vector<YamlField> coordinates = field.required("position").elements();
  for (std::size_t i = 0; i < 3; ++i) expectAtMost(coordinates[i], p[i], kMaxCoordinate);
  std::vector<double> rpy{0.0, 0.0, 0.0};
  if (auto f = field.optional("rpy")) rpy = f->numbers(3);
  // Fixed-axis roll (x), pitch (y), yaw (z), as in URDF: R = Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  pose.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

Shape readShape(const YamlField& field) {
  const std::string shape = field.text();
  if (shape == "box") return Shape::kBox;
  if (shape == "cylinder") return Shape::kCylinder;
  if (shape == "sphere") return Shape::kSphere;
  field.fail("unknown shape '" + shape + "' (allowed: box, cylinder, sphere)");
}

// box: [x, y, z]; cylinder: [radius, height] -> (r, r, h); sphere: [radius] -> (r, r, r).
Eigen::Vector3d readSize(const YamlField& field, Shape shape) {
  const std::size_t count = shape == Shape::kBox ? 3 : shape == Shape::kCylinder ? 2 : 1;
  const std::vector<double> values = field.numbers(count);
  const std::vector<YamlField> elements = field.elements();
  for (std::size_t i = 0; i < count; ++i) expectAtMost(elements[i], elements[i].positive("[m]"), kMaxObjectLength);
  if (shape == Shape::kBox) return {values[0], values[1], values[2]};
  if (shape == Shape::kCylinder) return {values[0], values[0], values[1]};
  return {values[0], values[0], values[0]};
}

Object readObject(const YamlField& field, const std::map<std::string, Material>& materials) {
  field.expectMap({"name", "shape", "size", "pose", "material", "fixed", "mass"});
  Object object;
  object.name = readName(field.required("name"));
  if (auto f = field.optional("shape")) object.shape = readShape(*f);
  object.size = readSize(field.required("size"), object.shape);
  object.pose = readPose(field.required("pose"));
  const YamlField material = field.required("material");
  object.material = material.text();
  if (materials.count(object.material) == 0) material.fail("unknown material '" + object.material + "'");
  if (auto f = field.optional("fixed")) object.fixed = f->boolean();
  if (auto f = field.optional("mass")) object.mass = f->nonNegative("[kg]");
  if (!object.fixed && object.mass <= 0.0) {
    (field.optional("mass") ? *field.optional("mass") : field).fail("a free object (fixed: false) needs a mass > 0 [kg]");
  }
  return object;
}

std::vector<Object> readObjects(const YamlField& field, const std::map<std::string, Material>& materials) {
  std::vector<Object> objects;
  std::map<std::string, std::size_t> index_of_name;
  const std::vector<YamlField> elements = field.elements();
  if (elements.size() > kMaxObjects) field.fail("at most " + std::to_string(kMaxObjects) + " objects");
  for (std::size_t i = 0; i < elements.size(); ++i) {
    Object object = readObject(elements[i], materials);
    const auto [it, inserted] = index_of_name.emplace(object.name, i);
    if (!inserted) {
      elements[i].required("name").fail("duplicate object name '" + object.name + "' (also objects[" +
                                        std::to_string(it->second) + "])");
    }
    objects.push_back(std::move(object));
  }
  return objects;
}

Floor readFloor(const YamlField& field) {
  field.expectMap({"material", "height", "size", "center"});
  Floor floor;
  if (auto f = field.optional("material")) floor.material = f->text();
  if (auto f = field.optional("height")) expectAtMost(*f, floor.height = f->number(), kMaxCoordinate);
  if (auto f = field.optional("size")) {
    const std::vector<YamlField> elements = f->elements();
    f->numbers(2);
    floor.size = {elements[0].positive("[m]"), elements[1].positive("[m]")};
    for (std::size_t i = 0; i < 2; ++i) expectAtMost(elements[i], floor.size[static_cast<Eigen::Index>(i)], 2.0 * kMaxCoordinate);
  }
  if (auto f = field.optional("center")) {
    const std::vector<double> c = f->numbers(2);
    const std::vector<YamlField> elements = f->elements();
    for (std::size_t i = 0; i < 2; ++i) expectAtMost(elements[i], c[i], kMaxCoordinate);
    floor.center = {c[0], c[1]};
  }
  return floor;
}

Pose2D readPose2D(const YamlField& field) {
  field.expectMap({"x", "y", "yaw"});
  Pose2D pose;
  pose.x = field.required("x").number();
  pose.y = field.required("y").number();
  if (auto f = field.optional("yaw")) pose.yaw = f->number();
  return pose;
}

void expectOnFloor(const YamlField& field, const Pose2D& pose, const Floor& floor) {
  const Eigen::Vector2d offset = Eigen::Vector2d(pose.x, pose.y) - floor.center;
  if (std::abs(offset.x()) > floor.size.x() / 2.0 || std::abs(offset.y()) > floor.size.y() / 2.0) {
    std::ostringstream why;
    why << "(" << pose.x << ", " << pose.y << ") lies outside the floor";
    field.fail(why.str());
  }
}

std::string stemOf(const std::string& source_name) {
  const std::string stem = std::filesystem::path(source_name).stem().string();
  return stem.empty() ? source_name : stem;
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node document;
  try {
    document = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source_name + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                        ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ": YAML error: " + e.what());
  }
  const YamlField root(document, source_name);
  if (document.IsNull()) root.fail("the document is empty; expected a map with 'materials' and 'robot'");
  root.expectMap({"name", "description", "frame_id", "floor", "materials", "objects", "robot", "goal"});

  Scenario scenario;
  scenario.name = stemOf(source_name);
  if (auto f = root.optional("name")) scenario.name = readName(*f);
  if (auto f = root.optional("description")) scenario.description = f->text();
  if (auto f = root.optional("frame_id")) scenario.frame_id = f->text();
  scenario.materials = readMaterials(root.required("materials"));

  const std::optional<YamlField> floor_field = root.optional("floor");
  if (floor_field) scenario.floor = readFloor(*floor_field);
  const auto floor_material = scenario.materials.find(scenario.floor.material);
  const YamlField floor_at = floor_field ? floor_field->optional("material").value_or(*floor_field) : root;
  if (floor_material == scenario.materials.end()) {
    floor_at.fail("unknown floor material '" + scenario.floor.material + "'");
  }
  if (floor_material->second.label_id != 0) {
    floor_at.fail("the floor material '" + scenario.floor.material + "' must have label_id 0, has " +
                  std::to_string(floor_material->second.label_id));
  }

  if (auto f = root.optional("objects")) scenario.objects = readObjects(*f, scenario.materials);

  const YamlField robot = root.required("robot");
  robot.expectMap({"start"});
  const YamlField start = robot.required("start");
  scenario.robot_start = readPose2D(start);
  expectOnFloor(start, scenario.robot_start, scenario.floor);
  if (auto f = root.optional("goal")) {
    scenario.goal = readPose2D(*f);
    expectOnFloor(*f, *scenario.goal, scenario.floor);
  }
  return scenario;
}

Scenario loadScenario(const std::string& path) {
  if (path.empty()) throw ScenarioError("the scenario path is empty");
  if (path.find('\0') != std::string::npos) throw ScenarioError("the scenario path holds a NUL character");
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw ScenarioError(path + ": no such file");
  if (!std::filesystem::is_regular_file(path, error)) throw ScenarioError(path + ": not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxTextFileBytes)
    throw ScenarioError(path + ": larger than " + std::to_string(kMaxTextFileBytes >> 20) + " MiB");
  const std::optional<std::string> text = readWholeFile(path);
  if (!text) throw ScenarioError(path + ": cannot open or read it");
  return parseScenario(*text, path);
}

}  // namespace safe_locomotion::scenario
