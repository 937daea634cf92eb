// What makes a trial acceptable to store: shared by the database's recordTrial() and importYaml().
#pragma once

#include "safe_locomotion/safety/trial.hpp"

#include <string>

namespace safe_locomotion::safety {

/// A given stiffness may differ from dF/dP (Eq. 5) by at most this fraction.
constexpr double kStiffnessTolerance = 0.02;
/// A quaternion is unit when | |q| - 1 | is at most this.
constexpr double kQuaternionNormTolerance = 1e-3;

/// Empty when a trial to be recorded is valid, else the reason. stamp 0 and stiffness 0 are allowed
/// (they are filled in on record).
std::string validateNewTrial(const Trial& trial);

/// Empty when a complete trial (as exported: stamp, stiffness, safety cost and source set) is valid.
std::string validateStoredTrial(const Trial& trial);

/// Empty when a manual safety cost is valid (finite, >= 0), else the reason.
std::string validateManualCost(double safety_cost);

}  // namespace safe_locomotion::safety
