// Builds a terrain map straight from a scenario (config/worlds/*.yaml), to plan without perception.
// ROS-free.
//
// Each cell takes the highest top surface above its centre: the floor, then every object (box,
// cylinder, sphere, in any orientation) by a vertical ray cast through the cell centre. A cell whose
// top belongs to a free object gets kFlagFreeObject. Labels are the scenario's material names with
// confidence 1; roughness is 0 (the shapes are smooth; tilt is seen by the sole query).
#pragma once

#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/terrain/terrain_map.hpp"

#include <optional>

namespace safe_locomotion::terrain {

struct RasterOptions {
  double resolution{0.02};  ///< cell edge [m], in (0, 0.02]
  double margin{0.0};       ///< unobserved border added around the floor [m], >= 0
};

/// The map of `scenario`'s floor and objects. Throws std::invalid_argument on bad options or a
/// floor that would exceed the cell limit of validate(GridGeometry).
TerrainMap rasterizeScenario(const scenario::Scenario& scenario, const RasterOptions& options = {});

/// Height of the top surface of `object` above the point (x, y) [m], or nullopt when the vertical
/// line through (x, y) misses it.
std::optional<double> objectTopHeight(const scenario::Object& object, double x, double y);

}  // namespace safe_locomotion::terrain
