#include "safe_locomotion/planner/lattice_successors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace safe_locomotion::planner {

LatticeSuccessors::LatticeSuccessors(const FootstepModel& model, double resolution, int heading_count)
    : heading_count_(heading_count), resolution_(resolution) {
  if (!std::isfinite(resolution) || resolution <= 0.0 || heading_count < 1) {
    throw std::invalid_argument("lattice needs a resolution > 0 [m] and at least one heading");
  }
  const double dtheta = 2.0 * M_PI / heading_count;
  steps_.resize(static_cast<std::size_t>(heading_count) * 2);
  constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  std::size_t slots = 16;
  while (slots < 2 * model.successors.size()) slots *= 2;
  std::vector<std::uint64_t> seen(slots, kEmpty);
  const auto insert = [&](int x, int y, int dh) {
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint16_t>(x)) << 32) |
                              (static_cast<std::uint64_t>(static_cast<std::uint16_t>(y)) << 16) |
                              static_cast<std::uint64_t>(static_cast<std::uint16_t>(dh));
    for (std::size_t i = (key * 0x9E3779B97F4A7C15ull) >> 40 & (slots - 1);; i = (i + 1) & (slots - 1)) {
      if (seen[i] == key) return false;
      if (seen[i] == kEmpty) {
        seen[i] = key;
        return true;
      }
    }
  };
  for (int h = 0; h < heading_count; ++h) {
    const FootPose2D stance{0.0, 0.0, h * dtheta};
    const double c = std::cos(stance.yaw);
    const double s = std::sin(stance.yaw);
    for (Leg swing : {Leg::kLeft, Leg::kRight}) {
      const double side = swing == Leg::kLeft ? 1.0 : -1.0;
      // Snapped steps already in the list: an open-addressing set of packed (x, y, dh), at most half full.
      std::fill(seen.begin(), seen.end(), kEmpty);
      auto& list = steps_[static_cast<std::size_t>(h) * 2 + static_cast<std::size_t>(swing)];
      for (const StepOffset& step : model.successors) {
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
        // Stable (equal errors keep their scan order): an insertion sort of the four.
        for (std::size_t i = 1; i < n; ++i) {
          for (std::size_t j = i; j > 0 && candidates[j].error < candidates[j - 1].error; --j) {
            std::swap(candidates[j], candidates[j - 1]);
          }
        }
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
        if (!std::isfinite(best) || !insert(best_x, best_y, dh)) continue;
        list.push_back({static_cast<std::int16_t>(best_x), static_cast<std::int16_t>(best_y), static_cast<std::int16_t>(dh),
                        static_cast<float>(relativeStep(stance, {best_x * resolution, best_y * resolution, (h + dh) * dtheta}, swing).dx)});
        one_step_reach_ = std::max(one_step_reach_, resolution * std::hypot(best_x, best_y));
      }
    }
  }
  // Two consecutive steps: leg A from B at heading h, then leg B from A at h + dh (squared cell
  // distances, one square root at the end). |a + b|^2 is convex in b, so over a list of second
  // steps it is largest at a vertex of their convex hull: each first step is tried against the
  // hull's vertices only (the same largest pair as over the whole list; a fresh planner built this
  // table in 7 % of a cold Fig. 6 plan, most of it here).
  std::vector<std::vector<std::pair<long, long>>> hulls(steps_.size());
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    std::vector<std::pair<long, long>> points;
    points.reserve(steps_[i].size());
    for (const LatticeStep& b : steps_[i]) points.emplace_back(b.dx, b.dy);
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.size() < 3) {
      hulls[i] = points;
      continue;
    }
    // Andrew's monotone chain (collinear points dropped: they lie between two vertices).
    const auto cross = [](const std::pair<long, long>& o, const std::pair<long, long>& a, const std::pair<long, long>& b) {
      return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
    };
    std::vector<std::pair<long, long>> hull(2 * points.size());
    std::size_t k = 0;
    for (std::size_t j = 0; j < points.size(); ++j) {
      while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[j]) <= 0) --k;
      hull[k++] = points[j];
    }
    for (std::size_t j = points.size() - 1, lower = k + 1; j > 0; --j) {
      while (k >= lower && cross(hull[k - 2], hull[k - 1], points[j - 1]) <= 0) --k;
      hull[k++] = points[j - 1];
    }
    hull.resize(k - 1);  // the last point is the first
    hulls[i] = std::move(hull);
  }
  long two_step_squared = 0;
  for (int h = 0; h < heading_count; ++h) {
    for (Leg first : {Leg::kLeft, Leg::kRight}) {
      for (const LatticeStep& a : steps(h, first)) {
        const int h2 = ((h + a.dheading) % heading_count + heading_count) % heading_count;
        for (const auto& [bx, by] : hulls[static_cast<std::size_t>(h2) * 2 + static_cast<std::size_t>(otherLeg(first))]) {
          const long x = a.dx + bx, y = a.dy + by;
          two_step_squared = std::max(two_step_squared, x * x + y * y);
        }
      }
    }
  }
  two_step_reach_ = std::max(two_step_reach_, resolution * std::sqrt(static_cast<double>(two_step_squared)));
}

}  // namespace safe_locomotion::planner
