// Fills the short unobserved gaps of a perceived 2.5D terrain: the shadow a low foothold casts on
// the floor behind it, and the rows of far floor that a camera's pixels skip. ROS-free.
#pragma once

#include "safe_locomotion/terrain/terrain_map.hpp"

#include <cstddef>

namespace safe_locomotion::mapping {

/// Along each row and each column of `map`, a run of at most `max_cells` unobserved cells between
/// two observed cells whose heights differ by at most `max_step` [m] takes the lower end's height,
/// label and confidence (roughness 0, observations 0: nothing saw it); of two ends within 0.01 m,
/// the one with the surer label. Only cells unobserved
/// before the call are filled, from cells observed before it (no chaining); a cell that both
/// passes fill takes the lower. Taller steps (debris, walls) keep their shadows. Throws
/// std::invalid_argument for max_cells < 0 or a negative or non-finite max_step. Returns the cells filled.
std::size_t fillShortGaps(terrain::TerrainMap& map, int max_cells, double max_step);

}  // namespace safe_locomotion::mapping
