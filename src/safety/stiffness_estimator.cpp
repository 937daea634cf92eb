#include "safe_locomotion/safety/stiffness_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace safe_locomotion::safety {
namespace {

std::string format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4g", value);
  return buffer;
}

StiffnessEstimate fail(StiffnessEstimate estimate, StiffnessStatus status, std::string message) {
  estimate.status = status;
  estimate.message = std::move(message);
  estimate.stiffness = 0.0;
  return estimate;
}

/// Least-squares line y(x) = mean_y + slope (x - mean_x).
struct Line {
  double mean_x{0.0};
  double mean_y{0.0};
  double slope{0.0};
  bool valid{false};  ///< false when x does not spread
  double at(double x) const { return mean_y + slope * (x - mean_x); }
};

template <typename X, typename Y>
Line fitLine(const std::vector<PressSample>& s, const std::vector<std::size_t>& indices, X x, Y y) {
  Line line;
  if (indices.size() < 2) return line;
  const double n = static_cast<double>(indices.size());
  for (const std::size_t i : indices) {
    line.mean_x += x(s[i]) / n;
    line.mean_y += y(s[i]) / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (const std::size_t i : indices) {
    const double dx = x(s[i]) - line.mean_x;
    sxx += dx * dx;
    sxy += dx * (y(s[i]) - line.mean_y);
  }
  line.valid = sxx > 0.0;
  line.slope = line.valid ? sxy / sxx : 0.0;
  return line;
}

std::vector<std::size_t> range(std::size_t first, std::size_t last) {
  std::vector<std::size_t> indices;
  for (std::size_t i = first; i <= last; ++i) indices.push_back(i);
  return indices;
}

double timeOf(const PressSample& s) { return s.time; }
double forceOf(const PressSample& s) { return s.force; }
double positionOf(const PressSample& s) { return s.position; }

struct Crossing {
  double time{0.0};
  double position{0.0};
};

/// Where F_z crosses `threshold` between samples `below` and `above` (F_z <= threshold at `below`,
/// > threshold at `above`; adjacent). `inner` bounds the branch on the contact side (the check window
/// edge): the fit uses the samples between the last one below threshold - band before the crossing
/// and the first one above threshold + band after it, and of those only the ones inside the band.
Crossing findCrossing(const std::vector<PressSample>& s, std::size_t below, std::size_t above, std::size_t inner,
                      double threshold, double band) {
  const PressSample& a = s[below];
  const PressSample& b = s[above];
  const double fraction = (threshold - a.force) / (b.force - a.force);  // b.force > a.force: they straddle
  const Crossing raw{a.time + fraction * (b.time - a.time), a.position + fraction * (b.position - a.position)};
  if (band <= 0.0) return raw;

  // Walk outwards (away from contact) while not clearly out of contact, inwards while not clearly in.
  const bool rising = below < above;  // loading branch: time runs from below to above
  std::vector<std::size_t> branch;
  const auto inBand = [&](std::size_t i) { return std::abs(s[i].force - threshold) <= band; };
  for (std::size_t i = below;; rising ? --i : ++i) {
    if (s[i].force < threshold - band) break;
    if (inBand(i)) branch.push_back(i);
    if (rising ? i == 0 : i + 1 == s.size()) break;
  }
  for (std::size_t i = above;; rising ? ++i : --i) {
    if (s[i].force > threshold + band) break;
    if (inBand(i)) branch.push_back(i);
    if (i == inner) break;
  }
  if (branch.size() < 3) return raw;
  const Line position = fitLine(s, branch, forceOf, positionOf);
  const Line time = fitLine(s, branch, forceOf, timeOf);
  if (!position.valid || !time.valid) return raw;
  const Crossing fitted{time.at(threshold), position.at(threshold)};
  return std::isfinite(fitted.time) && std::isfinite(fitted.position) ? fitted : raw;
}

std::string checkSeries(const std::vector<PressSample>& s, const CheckWindow& window) {
  if (s.size() < 3) return "the series has " + std::to_string(s.size()) + " samples; at least 3 are needed";
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i].time) || !std::isfinite(s[i].force) || !std::isfinite(s[i].position)) {
      return "sample " + std::to_string(i) + " has a non-finite time, force or position";
    }
    if (i > 0 && !(s[i].time > s[i - 1].time)) {
      return "sample times must increase strictly: sample " + std::to_string(i) + " at t = " + format(s[i].time) +
             " s follows t = " + format(s[i - 1].time) + " s";
    }
  }
  if (!std::isfinite(window.begin) || !std::isfinite(window.end) || !(window.end > window.begin)) {
    return "the check window [" + format(window.begin) + ", " + format(window.end) + "] s is empty, reversed or not finite";
  }
  if (window.begin < s.front().time || window.end > s.back().time) {
    return "the check window [" + format(window.begin) + ", " + format(window.end) + "] s is not inside the series [" +
           format(s.front().time) + ", " + format(s.back().time) + "] s";
  }
  return {};
}

}  // namespace

const char* toString(StiffnessStatus status) {
  switch (status) {
    case StiffnessStatus::kOk: return "ok";
    case StiffnessStatus::kNoContact: return "no_contact";
    case StiffnessStatus::kNotConverged: return "not_converged";
    case StiffnessStatus::kNonPositiveDisplacement: return "nonpositive_displacement";
    case StiffnessStatus::kInvalidInput: return "invalid_input";
  }
  return "invalid_input";
}

std::string validate(const StiffnessEstimatorParameters& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.contact_threshold)) return "contact threshold F_th must be finite and > 0 [N]";
  if (!positive(p.max_force_std)) return "max_force_std must be finite and > 0 [N]";
  if (!positive(p.max_force_drift)) return "max_force_drift must be finite and > 0 [N]";
  if (!positive(p.max_position_drift)) return "max_position_drift must be finite and > 0 [m]";
  if (!std::isfinite(p.crossing_force_band) || p.crossing_force_band < 0.0 ||
      p.crossing_force_band >= p.contact_threshold) {
    return "crossing_force_band must be finite, >= 0 and below the contact threshold F_th [N]";
  }
  if (!std::isfinite(p.min_delta_position) || p.min_delta_position < 0.0) {
    return "min_delta_position must be finite and >= 0 [m]";
  }
  return {};
}

double stiffnessEq5(double force_converged, double contact_threshold, double position_begin, double position_end,
                    double position_converged) {
  if (!std::isfinite(force_converged) || !std::isfinite(contact_threshold) || !std::isfinite(position_begin) ||
      !std::isfinite(position_end) || !std::isfinite(position_converged)) {
    throw std::invalid_argument("Eq. 5: every argument must be finite");
  }
  // Eq. 5: k = dF_z / dP_z = (F_z^m - F_z^th) / ((P_z^b + P_z^e) / 2 - P_z^m)
  const double delta_force = force_converged - contact_threshold;
  const double delta_position = 0.5 * (position_begin + position_end) - position_converged;
  if (!(delta_position > 0.0)) {
    throw std::invalid_argument("Eq. 5: the stepping amount dP_z = " + format(delta_position) + " m must be > 0");
  }
  const double k = delta_force / delta_position;
  if (!std::isfinite(k)) throw std::invalid_argument("Eq. 5: k overflows (dP_z = " + format(delta_position) + " m)");
  return k;
}

StiffnessEstimate estimateStiffness(const std::vector<PressSample>& s, const CheckWindow& window,
                                    const StiffnessEstimatorParameters& parameters) {
  StiffnessEstimate e;
  if (const std::string error = validate(parameters); !error.empty()) {
    return fail(e, StiffnessStatus::kInvalidInput, error);
  }
  if (const std::string error = checkSeries(s, window); !error.empty()) {
    return fail(e, StiffnessStatus::kInvalidInput, error);
  }
  const double f_th = parameters.contact_threshold;

  // The check window's samples [w0, w1].
  const auto byTime = [](const PressSample& sample, double t) { return sample.time < t; };
  const std::size_t w0 = std::lower_bound(s.begin(), s.end(), window.begin, byTime) - s.begin();
  std::size_t w1 = std::lower_bound(s.begin(), s.end(), window.end, byTime) - s.begin();
  if (w1 == s.size() || s[w1].time > window.end) --w1;
  if (w1 < w0 || w1 - w0 + 1 < 3) {
    return fail(e, StiffnessStatus::kInvalidInput, "the check window holds fewer than 3 samples");
  }

  // The contact episode must cover the whole check window.
  std::size_t in_contact = 0;
  std::size_t first_low = w1 + 1;
  for (std::size_t i = w0; i <= w1; ++i) {
    if (s[i].force > f_th) {
      ++in_contact;
    } else if (first_low > w1) {
      first_low = i;
    }
  }
  if (in_contact == 0) {
    return fail(e, StiffnessStatus::kNoContact,
                "F_z never rose above F_th = " + format(f_th) + " N in the check window: no contact");
  }
  if (first_low <= w1) {
    return fail(e, StiffnessStatus::kNoContact,
                "F_z dropped to " + format(s[first_low].force) + " N <= F_th inside the check window (t = " +
                    format(s[first_low].time) + " s): contact was lost");
  }
  std::size_t rise = w0;  // last sample at or below F_th before the window
  while (rise > 0 && s[rise].force > f_th) --rise;
  if (s[rise].force > f_th) {
    return fail(e, StiffnessStatus::kNoContact,
                "F_z was above F_th from the first sample on: the rise through F_th (P_b) is not in the series");
  }
  std::size_t release = w1;  // first sample at or below F_th after the window
  while (release + 1 < s.size() && s[release].force > f_th) ++release;
  if (s[release].force > f_th) {
    return fail(e, StiffnessStatus::kNoContact,
                "F_z stayed above F_th to the end of the series: the release through F_th (P_e) is not in the series");
  }
  const double band = parameters.crossing_force_band;
  const Crossing begin = findCrossing(s, rise, rise + 1, w0, f_th, band);
  const Crossing end = findCrossing(s, release, release - 1, w1, f_th, band);
  e.time_begin = begin.time;
  e.position_begin = begin.position;
  e.time_end = end.time;
  e.position_end = end.position;

  // Converged values and how well they converged.
  const std::vector<std::size_t> checked = range(w0, w1);
  const Line force = fitLine(s, checked, timeOf, forceOf);
  const Line position = fitLine(s, checked, timeOf, positionOf);
  double variance = 0.0;
  for (std::size_t i = w0; i <= w1; ++i) variance += (s[i].force - force.mean_y) * (s[i].force - force.mean_y);
  const double length = s[w1].time - s[w0].time;
  e.force_converged = force.mean_y;
  e.position_converged = position.mean_y;
  e.force_std = std::sqrt(variance / static_cast<double>(w1 - w0));
  e.force_drift = std::abs(force.slope) * length;
  e.position_drift = std::abs(position.slope) * length;
  e.delta_force = e.force_converged - f_th;
  e.delta_position = 0.5 * (e.position_begin + e.position_end) - e.position_converged;

  if (e.force_drift > parameters.max_force_drift) {
    return fail(e, StiffnessStatus::kNotConverged,
                "F_z is still changing in the check window: drift " + format(e.force_drift) + " N > " +
                    format(parameters.max_force_drift) + " N");
  }
  if (e.force_std > parameters.max_force_std) {
    return fail(e, StiffnessStatus::kNotConverged,
                "F_z is not settled in the check window: standard deviation " + format(e.force_std) + " N > " +
                    format(parameters.max_force_std) + " N");
  }
  if (e.position_drift > parameters.max_position_drift) {
    return fail(e, StiffnessStatus::kNotConverged,
                "P_z is still changing in the check window: drift " + format(e.position_drift * 1e3) + " mm > " +
                    format(parameters.max_position_drift * 1e3) + " mm");
  }
  if (!(e.delta_position > parameters.min_delta_position)) {
    return fail(e, StiffnessStatus::kNonPositiveDisplacement,
                "the stepping amount dP_z = (P_b + P_e)/2 - P_m = " + format(e.delta_position * 1e3) + " mm is not above " +
                    format(parameters.min_delta_position * 1e3) +
                    " mm: the sole did not sink in measurably (or P_z has the wrong sign)");
  }
  const double k = e.delta_force / e.delta_position;
  if (!std::isfinite(k)) {
    return fail(e, StiffnessStatus::kNonPositiveDisplacement,
                "the stepping amount dP_z = " + format(e.delta_position) + " m is too small for a finite k");
  }
  e.stiffness = stiffnessEq5(e.force_converged, f_th, e.position_begin, e.position_end, e.position_converged);
  e.status = StiffnessStatus::kOk;
  e.message = "k = " + format(e.stiffness) + " N/m from dF_z = " + format(e.delta_force) + " N, dP_z = " +
              format(e.delta_position * 1e3) + " mm";
  return e;
}

}  // namespace safe_locomotion::safety
