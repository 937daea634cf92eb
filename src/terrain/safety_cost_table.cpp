#include "safe_locomotion/terrain/safety_cost_table.hpp"

#include <cmath>

namespace safe_locomotion::terrain {

bool SafetyCostTable::set(const std::string& label, double safety_cost) {
  if (label.empty() || !std::isfinite(safety_cost) || safety_cost < 0.0) return false;
  costs_[label] = safety_cost;
  return true;
}

bool SafetyCostTable::erase(const std::string& label) { return costs_.erase(label) > 0; }

void SafetyCostTable::clear() { costs_.clear(); }

std::optional<double> SafetyCostTable::find(const std::string& label) const {
  const auto found = costs_.find(label);
  if (found == costs_.end()) return std::nullopt;
  return found->second;
}

}  // namespace safe_locomotion::terrain
