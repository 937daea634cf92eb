// A biped's legs: the one Leg type of every module (planner, control, robot). ROS-free.
#pragma once

#include <cstddef>
#include <cstdint>

namespace safe_locomotion {

/// A leg; numbered as Footstep.msg's LEFT / RIGHT.
enum class Leg : std::uint8_t { kLeft = 0, kRight = 1 };

/// The other leg.
constexpr Leg otherLeg(Leg leg) { return leg == Leg::kLeft ? Leg::kRight : Leg::kLeft; }

/// Index of a leg into per-leg arrays (0 left, 1 right).
constexpr std::size_t index(Leg leg) { return static_cast<std::size_t>(leg); }

/// "left" or "right".
constexpr const char* toString(Leg leg) { return leg == Leg::kLeft ? "left" : "right"; }

}  // namespace safe_locomotion
