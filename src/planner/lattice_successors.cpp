#include "safe_locomotion/planner/lattice_successors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <tuple>

namespace safe_locomotion::planner {

LatticeSuccessors::LatticeSuccessors(const FootstepModel& model, double resolution, int heading_count)
    : heading_count_(heading_count), resolution_(resolution) {
  if (!std::isfinite(resolution) || resolution <= 0.0 || heading_count < 1) {
    throw std::invalid_argument("lattice needs a resolution > 0 [m] and at least one heading");
  }
  const double dtheta = 2.0 * M_PI / heading_count;
  steps_.resize(static_cast<std::size_t>(heading_count) * 2);
  for (int h = 0; h < heading_count; ++h) {
    const FootPose2D stance{0.0, 0.0, h * dtheta};
    for (Leg swing : {Leg::kLeft, Leg::kRight}) {
      const double side = swing == Leg::kLeft ? 1.0 : -1.0;
      std::set<std::tuple<int, int, int>> seen;
      auto& list = steps_[static_cast<std::size_t>(h) * 2 + static_cast<std::size_t>(swing)];
      for (const StepOffset& step : model.successors) {
        const double c = std::cos(stance.yaw);
        const double s = std::sin(stance.yaw);
        const double wx = c * step.dx - s * side * step.lateral;
        const double wy = s * step.dx + c * side * step.lateral;
        const int dh = static_cast<int>(std::lround(side * step.turn / dtheta));
        const double fx = wx / resolution;
        const double fy = wy / resolution;
        // The nearest of the four surrounding lattice poses that is within the limits: the
        // candidates by distance (ties in their scan order), the limits (a sole-rectangle gap
        // test among them, most of a fresh planner's table) checked until one passes.
        struct Candidate {
          double error;
          int x, y;
        };
        std::array<Candidate, 4> candidates;
        std::size_t n = 0;
        for (int cx : {static_cast<int>(std::floor(fx)), static_cast<int>(std::ceil(fx))}) {
          for (int cy : {static_cast<int>(std::floor(fy)), static_cast<int>(std::ceil(fy))}) {
            candidates[n++] = {std::hypot(cx - fx, cy - fy), cx, cy};
          }
        }
        std::stable_sort(candidates.begin(), candidates.end(),
                         [](const Candidate& a, const Candidate& b) { return a.error < b.error; });
        double best = std::numeric_limits<double>::infinity();
        int best_x = 0, best_y = 0;
        for (const Candidate& candidate : candidates) {
          const FootPose2D pose{candidate.x * resolution, candidate.y * resolution, (h + dh) * dtheta};
          if (!withinStepLimits(model, stance, pose, swing)) continue;
          best = candidate.error;
          best_x = candidate.x;
          best_y = candidate.y;
          break;
        }
        if (!std::isfinite(best) || !seen.insert({best_x, best_y, dh}).second) continue;
        list.push_back({static_cast<std::int16_t>(best_x), static_cast<std::int16_t>(best_y), static_cast<std::int16_t>(dh),
                        static_cast<float>(relativeStep(stance, {best_x * resolution, best_y * resolution, (h + dh) * dtheta}, swing).dx)});
        one_step_reach_ = std::max(one_step_reach_, resolution * std::hypot(best_x, best_y));
      }
    }
  }
  // Two consecutive steps: leg A from B at heading h, then leg B from A at h + dh (squared cell
  // distances, one square root at the end). |a + b| <= |a| + the longest b: a first step that
  // cannot beat the largest so far skips its 2.3 M / 72 / 150 pairs (a fresh planner built this
  // table in 7 % of a cold Fig. 6 plan).
  std::vector<double> longest(steps_.size(), 0.0);  // per (heading, swing leg) [cells]
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    for (const LatticeStep& b : steps_[i]) longest[i] = std::max(longest[i], std::hypot(b.dx, b.dy));
  }
  long two_step_squared = 0;
  for (int h = 0; h < heading_count; ++h) {
    for (Leg first : {Leg::kLeft, Leg::kRight}) {
      for (const LatticeStep& a : steps(h, first)) {
        const int h2 = ((h + a.dheading) % heading_count + heading_count) % heading_count;
        const double reach = std::hypot(a.dx, a.dy) +
                             longest[static_cast<std::size_t>(h2) * 2 + static_cast<std::size_t>(otherLeg(first))];
        if (reach * reach < static_cast<double>(two_step_squared) - 1e-6) continue;
        for (const LatticeStep& b : steps(h2, otherLeg(first))) {
          const long x = a.dx + b.dx, y = a.dy + b.dy;
          two_step_squared = std::max(two_step_squared, x * x + y * y);
        }
      }
    }
  }
  two_step_reach_ = std::max(two_step_reach_, resolution * std::sqrt(static_cast<double>(two_step_squared)));
}

}  // namespace safe_locomotion::planner
