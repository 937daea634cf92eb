// What the planner knows about materials: label -> safety cost c_s (Eq. 6). ROS-free.
// A label that is absent is unknown (never ascertained), which is distinct from a known cost of 0.
// The ROS wrapper fills it from the database's MaterialCostArray topic; tests fill it by hand.
#pragma once

#include <map>
#include <optional>
#include <string>

namespace safe_locomotion::terrain {

class SafetyCostTable {
 public:
  /// Sets the known cost of `label` [-]. Returns false (and changes nothing) for an empty label or a
  /// cost that is not finite or < 0.
  bool set(const std::string& label, double safety_cost);
  /// Makes `label` unknown again. Returns false when it was not known.
  bool erase(const std::string& label);
  /// Forgets every label.
  void clear();
  /// The known cost of `label`, or nullopt when unknown.
  std::optional<double> find(const std::string& label) const;
  /// Number of known labels.
  std::size_t size() const { return costs_.size(); }
  /// Known labels and their costs, sorted by label.
  const std::map<std::string, double>& entries() const { return costs_; }

 private:
  std::map<std::string, double> costs_;
};

}  // namespace safe_locomotion::terrain
