// What makes a trial, a label or a manual setting acceptable to store: shared by the database's
// requests (record, set, get, list, reset) and its YAML import. ROS-free.
//
// Every numeric field has a closed valid range (docs/safety_cost_database.md, "Valid ranges"). The
// ranges are wide enough for any foothold a legged robot can press, and narrow enough that Eq. 5
// and Eq. 6 stay finite: with k in [kMinStiffness, kMaxStiffness], c_s = max(0, -w ln(k / k_off)) is
// a finite number for every valid w and k_off. Text fields are UTF-8 without control characters
// (NUL included), so that SQLite, the YAML export and every ROS client read them back unchanged.
#pragma once

#include "safe_locomotion/safety/trial.hpp"

#include <cstddef>
#include <string>

namespace safe_locomotion::safety {

/// A given stiffness may differ from dF/dP (Eq. 5) by at most this fraction.
constexpr double kStiffnessTolerance = 0.02;
/// A quaternion is unit when | |q| - 1 | is at most this.
constexpr double kQuaternionNormTolerance = 1e-3;

constexpr double kMinDeltaForce = 1e-3;          ///< smallest dF_z [N]
constexpr double kMaxDeltaForce = 1e6;           ///< largest dF_z [N]
constexpr double kMinDeltaPosition = 1e-6;       ///< smallest dP_z [m]
constexpr double kMaxDeltaPosition = 1.0;        ///< largest dP_z [m]
constexpr double kMinStiffness = 1.0;            ///< smallest k, given or dF/dP [N/m]
constexpr double kMaxStiffness = 1e9;            ///< largest k, given or dF/dP [N/m]
constexpr double kMaxManualCost = 1e6;           ///< largest manual safety cost [-] (smallest: 0)
constexpr double kMaxPositionMagnitude = 1e6;    ///< largest |x|, |y|, |z| of a foothold [m]
constexpr std::size_t kMaxLabelBytes = 128;      ///< longest material label [bytes of UTF-8]
constexpr std::size_t kMaxFrameIdBytes = 256;    ///< longest foothold frame name [bytes of UTF-8]
constexpr std::size_t kMaxSourceBytes = 256;     ///< longest trial source [bytes of UTF-8]

/// Empty when `text` is valid UTF-8 of at most `max_bytes` bytes without control characters
/// (U+0000-U+001F, U+007F), and non-empty unless `may_be_empty`; else the reason, naming `field`.
std::string validateText(const std::string& field, const std::string& text, std::size_t max_bytes,
                         bool may_be_empty);

/// Empty when `label` is a valid material label (non-empty, see validateText), else the reason.
std::string validateLabel(const std::string& label);

/// Empty when a trial to be recorded is valid, else the reason. stamp 0, stiffness 0 and source ""
/// are allowed (they are filled in on record); the frame name may be empty (not given).
std::string validateNewTrial(const Trial& trial);

/// Empty when a complete trial (as exported: stamp, stiffness, safety cost and source set) is valid.
std::string validateStoredTrial(const Trial& trial);

/// Empty when a manual safety cost is valid (in [0, kMaxManualCost]), else the reason.
std::string validateManualCost(double safety_cost);

/// Empty when a manual stiffness is valid (in [kMinStiffness, kMaxStiffness] N/m), else the reason.
std::string validateManualStiffness(double stiffness);

}  // namespace safe_locomotion::safety
