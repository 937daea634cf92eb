// The stepping-amount guard of the foothold ascertainment (paper section III-B): stepping on stops
// when the actual stepping amount departs from the reference stepping amount by more than a
// tolerance. ROS-free.
#pragma once

#include <string>

namespace safe_locomotion::control {

struct SteppingGuardParameters {
  double reference_amount{0.012};  ///< how far the sole is to go below the foothold's surface [m], > 0
  double tolerance{0.002};         ///< largest |actual - reference| [m], > 0
};

/// Empty string when valid, else a sentence naming the parameter.
std::string validate(const SteppingGuardParameters& parameters);

/// Watches one step-on. The stepping amount is measured from where the sole first touched (F_z above
/// the contact threshold): the reference amount is the commanded sole's descent below that point,
/// bounded by `reference_amount`, the actual amount the measured sole's (P_z) descent below it. Trips
/// when |actual - reference| > tolerance, or when the actual amount exceeds reference_amount +
/// tolerance (the sole sinks further than planned: a foothold that gives way, or a force-controlled
/// sole that cannot find its force).
class SteppingGuard {
 public:
  /// Throws std::invalid_argument on invalid parameters.
  explicit SteppingGuard(const SteppingGuardParameters& parameters = {});

  /// Forgets the contact point (a new step-on).
  void reset();
  /// One sample: commanded and measured relative sole height [m], and whether the sole is in contact.
  /// Returns true once tripped (it stays tripped until reset()).
  bool update(double commanded_height, double measured_height, bool contact);

  bool tripped() const { return tripped_; }
  bool touched() const { return touched_; }
  /// The amounts of the last sample [m].
  double referenceAmount() const { return reference_; }
  double actualAmount() const { return actual_; }
  /// Why it tripped ("" before).
  const std::string& reason() const { return reason_; }
  const SteppingGuardParameters& parameters() const { return parameters_; }

 private:
  SteppingGuardParameters parameters_;
  bool touched_{false};
  bool tripped_{false};
  double contact_commanded_{0.0};
  double contact_measured_{0.0};
  double reference_{0.0};
  double actual_{0.0};
  std::string reason_;
};

}  // namespace safe_locomotion::control
