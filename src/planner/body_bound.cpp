#include "safe_locomotion/planner/body_bound.hpp"

namespace safe_locomotion::planner {
namespace {
/// Largest body-point move of the steps from stance heading `h` with the offset (ox, oy) [cells].
double largestMove(const LatticeSuccessors& successors, int h, double ox, double oy) {
  const int headings = successors.headingCount();
  const double bin = 2.0 * M_PI / headings;
  const auto offset = [&](int heading, Leg leg, double* x, double* y) {
    const double side = leg == Leg::kLeft ? -1.0 : 1.0;  // towards the other foot
    const double c = std::cos(heading * bin), s = std::sin(heading * bin);
    *x = c * ox - s * side * oy;
    *y = s * ox + c * side * oy;
  };
  double largest = 0.0;
  for (Leg swing : {Leg::kLeft, Leg::kRight}) {
    double sx, sy;
    offset(h, otherLeg(swing), &sx, &sy);
    for (const LatticeStep& step : successors.steps(h, swing)) {
      double tx, ty;
      offset(h + step.dheading, swing, &tx, &ty);
      largest = std::max(largest, std::hypot(step.dx + tx - sx, step.dy + ty - sy));
    }
  }
  return largest;
}
}  // namespace

void BodyBound::bodyOffset(double yaw, Leg leg, float* out) const {
  const double side = leg == Leg::kLeft ? -1.0 : 1.0;
  const double c = std::cos(yaw), s = std::sin(yaw);
  out[0] = static_cast<float>(c * ox_ - s * side * oy_);
  out[1] = static_cast<float>(s * ox_ + c * side * oy_);
}

void BodyBound::configure(const FootstepGraph& graph) {
  const LatticeSuccessors& successors = graph.successors();
  resolution_ = successors.resolution();
  const int headings = successors.headingCount();
  // The offset that makes the move smallest, searched on the straight-ahead heading's steps (a few
  // centimetres apart; any offset gives a valid bound, this one a tight one), then the move measured
  // over every heading's snapped steps.
  double best = std::numeric_limits<double>::infinity();
  const double step = 0.02 / resolution_;
  for (int i = -3; i <= 3; ++i) {
    for (int j = 0; j <= 7; ++j) {
      const double move = largestMove(successors, 0, i * step, j * step);
      if (move < best - 1e-9) {
        best = move;
        ox_ = i * step;
        oy_ = j * step;
      }
    }
  }
  double hop = 0.0;
  for (int h = 0; h < headings; ++h) hop = std::max(hop, largestMove(successors, h, ox_, oy_));
  hop_ = static_cast<float>(hop * (1.0 + 1e-6));  // float rounding never makes a step beat it
  inverse_hop_ = 1.0f / hop_;
  offset_.assign(static_cast<std::size_t>(headings) * 4, 0.0f);
  const double bin = 2.0 * M_PI / headings;
  for (int h = 0; h < headings; ++h) {
    for (Leg leg : {Leg::kLeft, Leg::kRight}) {
      bodyOffset(h * bin, leg, &offset_[(static_cast<std::size_t>(h) * 2 + static_cast<std::size_t>(leg)) * 2]);
    }
  }
}

void BodyBound::setStart(const FootstepGraph& graph, const std::array<FootPose2D, 2>& start) {
  // Cell-index coordinates: cell (ix, iy)'s centre is at (ix, iy).
  const Eigen::Vector2d c0 = graph.map()->cellCenter(0, 0);
  const FootstepModel& model = graph.model();
  double first = 0.0;  // the first step's largest move, from the real start poses [cells]
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const FootPose2D& stance = start[static_cast<std::size_t>(leg)];
    float off[2];
    bodyOffset(stance.yaw, leg, off);
    float* b = &start_[static_cast<std::size_t>(leg) * 2];
    b[0] = static_cast<float>((stance.x - c0.x()) / resolution_) + off[0];
    b[1] = static_cast<float>((stance.y - c0.y()) / resolution_) + off[1];
    // The first steps as FootstepGraph::forEachStartSuccessor makes them.
    const Leg swing = otherLeg(leg);
    const double side = swing == Leg::kLeft ? 1.0 : -1.0;
    const double c = std::cos(stance.yaw), s = std::sin(stance.yaw);
    for (const StepOffset& step : model.successors) {
      const FootPose2D nominal{stance.x + c * step.dx - s * side * step.lateral,
                               stance.y + s * step.dx + c * side * step.lateral, stance.yaw + side * step.turn};
      LatticeState next;
      if (!graph.snap(nominal, swing, &next)) continue;
      const FootPose2D pose = graph.pose(next);
      if (!withinStepLimits(model, stance, pose, swing)) continue;
      const float* to = &offset_[(static_cast<std::size_t>(next.heading) * 2 + static_cast<std::size_t>(swing)) * 2];
      first = std::max(first, static_cast<double>(std::hypot(next.ix + to[0] - b[0], next.iy + to[1] - b[1])));
    }
  }
  // n landings reach at most first + (n - 1) hop away: n >= (d - (first - hop)) / hop.
  slack_ = std::max(0.0f, static_cast<float>(first * (1.0 + 1e-6)) - hop_);
}

}  // namespace safe_locomotion::planner
