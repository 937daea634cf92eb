// Scenario: the world a simulation or a plan runs in (config/worlds/*.yaml).
// ROS-free. The file schema is documented in docs/scenario_format.md; this header is its C++ form.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace safe_locomotion::scenario {

/// How a material looks to the simulated cameras.
struct Appearance {
  Eigen::Vector3d color{0.5, 0.5, 0.5};  ///< base RGB in [0, 1]
  std::string texture{"plain"};          ///< "plain", "checker", "stripes", "noise", "dots"
  double texture_scale{0.05};            ///< size of one texture period [m]
  double texture_contrast{0.2};          ///< relative brightness variation of the texture [0, 1]
};

/// Physical truth of a material, known to the simulator only (the robot must measure it).
struct Material {
  std::string name;            ///< label, e.g. "sponge"; also the classifier's class name
  std::uint8_t label_id{0};    ///< pixel value in label images; unique per scenario, 0 = floor by convention
  double stiffness{1.0e6};     ///< true contact stiffness [N/m] (whole sole)
  double damping{1.0e3};       ///< contact damping [N s/m]
  double friction{0.8};        ///< Coulomb friction coefficient mu [-]
  double collapse_force{0.0};  ///< 0: never gives way; else an object of it stops carrying (collapses) once a sole presses it with more [N]
  Appearance appearance;
};

enum class Shape { kBox, kCylinder, kSphere };

/// A rigid object on the floor.
struct Object {
  std::string name;
  Shape shape{Shape::kBox};
  Eigen::Vector3d size{0.1, 0.1, 0.1};  ///< box: x, y, z lengths; cylinder: radius, radius, height; sphere: radius x3 [m]
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< centre of the shape in the world frame [m]
  std::string material;                 ///< key into Scenario::materials
  bool fixed{true};                     ///< false: a free body that slides or tips
  double mass{0.0};                     ///< [kg], > 0 when not fixed
};

/// A planar pose on the floor: position [m] and heading [rad].
struct Pose2D {
  double x{0.0};
  double y{0.0};
  double yaw{0.0};
};

struct Floor {
  std::string material{"floor"};                 ///< key into Scenario::materials
  double height{0.0};                            ///< floor surface z [m]
  Eigen::Vector2d size{10.0, 10.0};              ///< extent in x, y, centred on `center` [m]
  Eigen::Vector2d center{0.0, 0.0};              ///< [m]
};

struct Scenario {
  std::string name;
  std::string description;
  std::string frame_id{"map"};                   ///< the world frame of every pose
  Floor floor;
  std::map<std::string, Material> materials;     ///< by name
  std::vector<Object> objects;
  Pose2D robot_start;                            ///< mid-point between the soles at start
  std::optional<Pose2D> goal;                    ///< mid-point between the soles at the goal

  /// Material of an object or the floor; throws std::out_of_range if absent (never after load()).
  const Material& materialOf(const Object& object) const { return materials.at(object.material); }
};

/// A scenario file could not be read or is not valid; what() names the file, the key and why.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads and validates a scenario file. Throws ScenarioError (missing file, YAML syntax, missing,
/// unknown or wrong-typed key, unknown material or shape, non-positive size or stiffness, free object
/// without mass, duplicate names or label ids, NaN anywhere); docs/scenario_format.md lists every rule.
Scenario loadScenario(const std::string& path);

/// Same, from YAML text; `source_name` is used in error messages.
Scenario parseScenario(const std::string& yaml_text, const std::string& source_name = "<string>");

}  // namespace safe_locomotion::scenario
