// Eq. 5 against the paper's Table III and IV, and the estimator on synthetic press-and-release series.
#include "safe_locomotion/safety/stiffness_estimator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace sf = safe_locomotion::safety;
using sf::StiffnessStatus;

namespace {

// ---------------------------------------------------------------- the paper's tables

struct TableRow {
  const char* foothold;
  double delta_force;     // dF_z [N], as printed (3 significant digits)
  double delta_position;  // dP_z [mm], as printed
  double stiffness;       // k [N/m], as printed
};

// Half of one unit in the last of 3 significant digits: the rounding interval of a printed value.
double roundingHalfWidth(double printed) {
  return 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(printed))) - 2.0);
}

// k from printed dF and dP through Eq. 5 (P_b = P_e = dP above P_m = 0, F_m = F_th + dF).
double eq5FromDeltas(double delta_force, double delta_position_mm) {
  constexpr double kThreshold = 10.0;
  return sf::stiffnessEq5(kThreshold + delta_force, kThreshold, delta_position_mm * 1e-3,
                          delta_position_mm * 1e-3, 0.0);
}

struct Interval {
  double lo, hi;
  bool intersects(const Interval& o) const { return lo <= o.hi && o.lo <= hi; }
};

// Range of dF/dP over the rounding intervals of the printed dF and dP [N/m].
Interval stiffnessInterval(const TableRow& r) {
  const double hf = roundingHalfWidth(r.delta_force), hp = roundingHalfWidth(r.delta_position);
  return {eq5FromDeltas(r.delta_force - hf, r.delta_position + hp),
          eq5FromDeltas(r.delta_force + hf, r.delta_position - hp)};
}

Interval printedInterval(double printed) {
  return {printed - roundingHalfWidth(printed), printed + roundingHalfWidth(printed)};
}

void expectMatchesPrintedK(const TableRow& r) {
  const double k = eq5FromDeltas(r.delta_force, r.delta_position);
  const Interval possible = stiffnessInterval(r);
  EXPECT_LE(possible.lo, k) << r.foothold;
  EXPECT_GE(possible.hi, k) << r.foothold;
  EXPECT_TRUE(possible.intersects(printedInterval(r.stiffness)))
      << r.foothold << ": dF/dP in [" << possible.lo << ", " << possible.hi << "], printed k " << r.stiffness;
  EXPECT_LE(std::abs(k - r.stiffness) / r.stiffness, 0.005) << r.foothold << ": k = " << k;
}

}  // namespace

TEST(StiffnessEq5, TableIIIRowsGiveThePrintedKWithinRounding) {
  // Seven of the nine rows of Table III: k = dF/dP to the paper's 3 significant digits.
  const TableRow rows[] = {
      {"metal frame, whole", 97.5, 3.58, 2.72e4}, {"metal frame, edge", 75.8, 4.54, 1.67e4},
      {"board, whole", 87.7, 6.21, 1.41e4},       {"board, edge", 77.6, 7.81, 9.95e3},
      {"sponge, whole", 87.8, 8.97, 9.79e3},      {"sponge, half", 65.9, 10.2, 6.49e3},
      {"sponge, edge", 37.8, 11.9, 3.18e3},
  };
  for (const auto& r : rows) expectMatchesPrintedK(r);
}

TEST(StiffnessEq5, TableIIIHalfContactRowsOfMetalAndBoardDisagreeWithTheirOwnDeltas) {
  // Two rows of Table III cannot be reproduced: their printed k is ~11-12 % below dF/dP whatever the
  // rounding of dF and dP (a misprint in the paper). Eq. 5 gives dF/dP, and this records how far off
  // the printed k is, so that nobody "fixes" Eq. 5 to match them.
  const TableRow rows[] = {{"metal frame, half", 94.2, 4.22, 2.00e4}, {"board, half", 88.0, 7.67, 1.02e4}};
  for (const auto& r : rows) {
    const Interval possible = stiffnessInterval(r);
    EXPECT_FALSE(possible.intersects(printedInterval(r.stiffness))) << r.foothold;
    const double k = eq5FromDeltas(r.delta_force, r.delta_position);
    EXPECT_NEAR(k, r.delta_force / (r.delta_position * 1e-3), 1e-9 * k) << r.foothold;
    EXPECT_GT((k - r.stiffness) / r.stiffness, 0.10) << r.foothold << ": k = " << k;
    EXPECT_LT((k - r.stiffness) / r.stiffness, 0.13) << r.foothold << ": k = " << k;
  }
}

TEST(StiffnessEq5, TableIVRowsGiveThePrintedKWithinRounding) {
  const TableRow rows[] = {{"sponge (soft)", 18.1, 2.24, 8.08e3}, {"metal frame (hard)", 107.0, 3.82, 2.81e4}};
  for (const auto& r : rows) expectMatchesPrintedK(r);
}

TEST(StiffnessEq5, UsesTheMeanOfTheContactAndReleaseHeights) {
  // P_b = 1 mm, P_e = 3 mm (the sole released higher), P_m = -8 mm: dP = 2 - (-8) = 10 mm.
  EXPECT_DOUBLE_EQ(sf::stiffnessEq5(110.0, 10.0, 1e-3, 3e-3, -8e-3), 100.0 / 10e-3);
}

TEST(StiffnessEq5, RejectsNonPositiveDisplacementAndNonFiniteInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const struct {
    const char* name;
    double f_m, f_th, p_b, p_e, p_m;
  } cases[] = {
      {"dP = 0", 100.0, 10.0, 0.0, 0.0, 0.0},          {"dP < 0", 100.0, 10.0, -1e-3, -1e-3, 0.0},
      {"NaN force", nan, 10.0, 1e-3, 1e-3, 0.0},        {"inf threshold", 100.0, inf, 1e-3, 1e-3, 0.0},
      {"NaN position", 100.0, 10.0, nan, 1e-3, 0.0},    {"overflowing k", 1e300, 10.0, 1e-310, 1e-310, 0.0},
  };
  for (const auto& c : cases) {
    EXPECT_THROW(sf::stiffnessEq5(c.f_m, c.f_th, c.p_b, c.p_e, c.p_m), std::invalid_argument) << c.name;
  }
}

// ---------------------------------------------------------------- synthetic series

namespace {

// One ascertainment press on a linear spring at the paper's timing (Fig. 4): the sole comes down from
// `approach` above the contact height over the 5 s step-on, settles during the 5 s wait, is checked
// for 5 s and lifts back over the 5 s step-off. Sampled at `rate`, with Gaussian noise.
struct PressProfile {
  double stiffness{9.79e3};          // [N/m]
  double peak_force{97.8};           // F_z once settled [N]
  double contact_height{0.02};       // P_z at first touch [m] (the foothold top above the support sole)
  double approach{5e-3};             // how far above the contact the sole starts [m]
  double step_on{5.0}, wait{5.0}, check{5.0}, step_off{5.0};  // [s]
  double settle_fraction{0.1};       // part of the final depth reached only during the wait [-]
  double settle_time_constant{0.5};  // first-order settling during the wait [s]
  double rate{500.0};                // [Hz]
  double force_noise{1.0};           // standard deviation [N]
  double position_noise{0.05e-3};    // standard deviation [m]
  unsigned seed{42};

  sf::CheckWindow window() const { return {step_on + wait, step_on + wait + check}; }
  double duration() const { return step_on + wait + check + step_off; }
};

std::vector<sf::PressSample> pressSeries(const PressProfile& p) {
  std::mt19937 rng(p.seed);
  std::normal_distribution<double> force_noise(0.0, p.force_noise), position_noise(0.0, p.position_noise);
  const double depth = p.peak_force / p.stiffness;  // final sinking below the contact height [m]
  const double top = p.contact_height + p.approach;
  const double ramp_bottom = p.contact_height - (1.0 - p.settle_fraction) * depth;
  const double bottom = p.contact_height - depth;
  const double release = p.step_on + p.wait + p.check;
  std::vector<sf::PressSample> series;
  const auto count = static_cast<int>(std::lround(p.duration() * p.rate));
  for (int i = 0; i <= count; ++i) {
    const double t = i / p.rate;
    double position;
    if (t <= p.step_on) {
      position = top + (ramp_bottom - top) * t / p.step_on;
    } else if (t <= release) {
      position = bottom + (ramp_bottom - bottom) * std::exp(-(t - p.step_on) / p.settle_time_constant);
    } else {
      const double settled = bottom + (ramp_bottom - bottom) * std::exp(-(release - p.step_on) / p.settle_time_constant);
      position = settled + (top - settled) * (t - release) / p.step_off;
    }
    const double force = p.stiffness * std::max(0.0, p.contact_height - position);
    series.push_back({t, force + force_noise(rng), position + position_noise(rng)});
  }
  return series;
}

void expectFinite(const sf::StiffnessEstimate& e, const std::string& name) {
  for (const double v : {e.stiffness, e.delta_force, e.delta_position, e.force_converged, e.position_converged,
                         e.position_begin, e.position_end, e.time_begin, e.time_end, e.force_std, e.force_drift,
                         e.position_drift}) {
    EXPECT_TRUE(std::isfinite(v)) << name << ": " << e.message;
  }
  EXPECT_FALSE(e.message.empty()) << name;
  if (!e.ok()) {
    EXPECT_EQ(e.stiffness, 0.0) << name;
  }
}

}  // namespace

TEST(EstimateStiffness, NoisyPressOfKnownStiffnessGivesKWithinTwoPercent) {
  // Table III (whole contact) and Table IV: the stiffness and the force they were measured at.
  const struct {
    const char* name;
    double stiffness, delta_force;
  } materials[] = {{"metal frame III", 2.72e4, 97.5}, {"board III", 1.41e4, 87.7}, {"sponge III", 9.79e3, 87.8},
                   {"sponge IV", 8.08e3, 18.1},       {"metal frame IV", 2.81e4, 107.0}};
  for (const auto& m : materials) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      PressProfile p;
      p.stiffness = m.stiffness;
      p.peak_force = 10.0 + m.delta_force;
      p.seed = seed;
      const auto e = sf::estimateStiffness(pressSeries(p), p.window());
      const std::string name = std::string(m.name) + " seed " + std::to_string(seed);
      expectFinite(e, name);
      ASSERT_EQ(e.status, StiffnessStatus::kOk) << name << ": " << e.message;
      EXPECT_NEAR(e.stiffness / m.stiffness, 1.0, 0.02) << name << ": " << e.message;
      // The intermediate values mean what Fig. 4 says.
      EXPECT_NEAR(e.delta_force, m.delta_force, 0.2) << name;
      EXPECT_NEAR(e.delta_position, m.delta_force / m.stiffness, 0.02 * m.delta_force / m.stiffness) << name;
      const double threshold_height = p.contact_height - 10.0 / m.stiffness;  // where F_z = F_th
      EXPECT_NEAR(e.position_begin, threshold_height, 0.1e-3) << name;
      EXPECT_NEAR(e.position_end, threshold_height, 0.1e-3) << name;
      EXPECT_LT(e.time_begin, p.window().begin) << name;
      EXPECT_GT(e.time_begin, 0.0) << name;
      EXPECT_GT(e.time_end, p.window().end) << name;
      EXPECT_LT(e.time_end, p.duration()) << name;
    }
  }
}

TEST(EstimateStiffness, NoiselessPressIsExact) {
  PressProfile p;
  p.force_noise = 0.0;
  p.position_noise = 0.0;
  p.settle_fraction = 0.0;
  const auto e = sf::estimateStiffness(pressSeries(p), p.window());
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_NEAR(e.stiffness, p.stiffness, 1e-6 * p.stiffness) << e.message;
  EXPECT_NEAR(e.force_converged, p.peak_force, 1e-9);
  EXPECT_NEAR(e.force_std, 0.0, 1e-9);
}

namespace {

struct DegenerateCase {
  const char* name;
  std::vector<sf::PressSample> series;
  sf::CheckWindow window;
  sf::StiffnessEstimatorParameters parameters;
  StiffnessStatus expected;
  const char* reason;  // a phrase the message must contain
};

std::vector<sf::PressSample> cut(std::vector<sf::PressSample> s, double from, double to) {
  s.erase(std::remove_if(s.begin(), s.end(), [&](const sf::PressSample& x) { return x.time < from || x.time > to; }),
          s.end());
  return s;
}

std::vector<DegenerateCase> degenerateCases() {
  const PressProfile nominal;
  const auto series = pressSeries(nominal);
  const sf::CheckWindow window = nominal.window();
  const sf::StiffnessEstimatorParameters defaults;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<DegenerateCase> cases;

  auto hovering = series;  // the sole never reaches the foothold: F_z is sensor noise only
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, nominal.force_noise);
  for (auto& s : hovering) s.force = noise(rng);
  cases.push_back({"never contacts", hovering, window, defaults, StiffnessStatus::kNoContact, "never rose"});

  cases.push_back({"starts in contact", cut(series, 3.0, 20.0), window, defaults, StiffnessStatus::kNoContact, "from the first sample"});
  cases.push_back({"ends before the release", cut(series, 0.0, 16.0), window, defaults, StiffnessStatus::kNoContact, "to the end of the series"});
  auto bounced = series;  // the sole lifts off for 0.1 s in the middle of the check window
  for (auto& s : bounced) {
    if (s.time > 12.0 && s.time < 12.1) s.force = 0.0;
  }
  cases.push_back({"contact lost in the window", bounced, window, defaults, StiffnessStatus::kNoContact, "contact was lost"});

  PressProfile slow = nominal;  // the force is still ramping up through the check window
  slow.settle_fraction = 0.5;
  slow.settle_time_constant = 10.0;
  cases.push_back({"force still ramping", pressSeries(slow), window, defaults, StiffnessStatus::kNotConverged, "F_z is still changing"});
  cases.push_back({"window during step-on", series, {3.0, 4.5}, defaults, StiffnessStatus::kNotConverged, "F_z is still changing"});
  PressProfile shaky = nominal;  // the balancer oscillates: force noise far above the tolerance
  shaky.force_noise = 10.0;
  cases.push_back({"force too noisy", pressSeries(shaky), window, defaults, StiffnessStatus::kNotConverged, "standard deviation"});
  auto creeping = series;  // P_z creeps by 1 mm during the check, the force does not follow
  for (auto& s : creeping) {
    if (s.time >= window.begin && s.time <= window.end) s.position -= 1e-3 * (s.time - window.begin) / 5.0;
  }
  cases.push_back({"position creeping", creeping, window, defaults, StiffnessStatus::kNotConverged, "P_z is still changing"});

  auto flipped = series;  // P_z with the wrong sign: the sole seems to rise while pressing
  for (auto& s : flipped) s.position = -s.position;
  cases.push_back({"dP < 0 (P_z sign flipped)", flipped, window, defaults, StiffnessStatus::kNonPositiveDisplacement, "is not above"});
  auto rigid = series;  // the sole does not move at all while the force rises
  for (auto& s : rigid) s.position = 0.02;
  cases.push_back({"dP = 0 (P_z constant)", rigid, window, defaults, StiffnessStatus::kNonPositiveDisplacement, "is not above"});
  PressProfile stiff = nominal;  // dP of 0.05 mm: below the default sensing resolution of 0.1 mm
  stiff.stiffness = 87.8 / 0.05e-3;
  stiff.position_noise = 0.0;
  cases.push_back({"dP below resolution", pressSeries(stiff), window, defaults,
                   StiffnessStatus::kNonPositiveDisplacement, "is not above"});

  auto nan_force = series;
  nan_force[5000].force = nan;
  cases.push_back({"NaN force sample", nan_force, window, defaults, StiffnessStatus::kInvalidInput, "sample 5000 has a non-finite"});
  auto inf_position = series;
  inf_position[100].position = std::numeric_limits<double>::infinity();
  cases.push_back({"infinite position sample", inf_position, window, defaults, StiffnessStatus::kInvalidInput, "sample 100 has a non-finite"});
  auto nan_time = series;
  nan_time[7].time = nan;
  cases.push_back({"NaN time", nan_time, window, defaults, StiffnessStatus::kInvalidInput, "sample 7 has a non-finite"});
  auto unsorted = series;
  std::swap(unsorted[4000], unsorted[4001]);
  cases.push_back({"unsorted times", unsorted, window, defaults, StiffnessStatus::kInvalidInput, "increase strictly"});
  auto repeated = series;
  repeated[4001].time = repeated[4000].time;
  cases.push_back({"repeated time", repeated, window, defaults, StiffnessStatus::kInvalidInput, "increase strictly"});
  cases.push_back({"empty series", {}, window, defaults, StiffnessStatus::kInvalidInput, "at least 3"});
  cases.push_back({"two samples", {series[0], series[1]}, {0.0, 0.002}, defaults, StiffnessStatus::kInvalidInput, "at least 3"});
  cases.push_back({"window past the end", series, {18.0, 25.0}, defaults, StiffnessStatus::kInvalidInput, "not inside the series"});
  cases.push_back({"window before the start", series, {-1.0, 4.0}, defaults, StiffnessStatus::kInvalidInput, "not inside the series"});
  cases.push_back({"reversed window", series, {15.0, 10.0}, defaults, StiffnessStatus::kInvalidInput, "reversed"});
  cases.push_back({"NaN window", series, {nan, 15.0}, defaults, StiffnessStatus::kInvalidInput, "not finite"});
  cases.push_back({"window between two samples", series, {12.0001, 12.0019}, defaults, StiffnessStatus::kInvalidInput, "fewer than 3 samples"});

  const auto withParameter = [&](const char* name, auto change) {
    sf::StiffnessEstimatorParameters p = defaults;
    change(p);
    cases.push_back({name, series, window, p, StiffnessStatus::kInvalidInput, "must be finite"});
  };
  withParameter("F_th = 0", [](auto& p) { p.contact_threshold = 0.0; });
  withParameter("F_th < 0", [](auto& p) { p.contact_threshold = -10.0; });
  withParameter("F_th NaN", [&](auto& p) { p.contact_threshold = nan; });
  withParameter("force std tolerance 0", [](auto& p) { p.max_force_std = 0.0; });
  withParameter("force drift tolerance NaN", [&](auto& p) { p.max_force_drift = nan; });
  withParameter("position drift tolerance < 0", [](auto& p) { p.max_position_drift = -1e-3; });
  withParameter("crossing band < 0", [](auto& p) { p.crossing_force_band = -0.1; });
  withParameter("crossing band >= F_th", [](auto& p) { p.crossing_force_band = p.contact_threshold; });
  withParameter("min dP NaN", [&](auto& p) { p.min_delta_position = nan; });
  return cases;
}

}  // namespace

TEST(EstimateStiffness, DegenerateSeriesGiveTheRightStatusAndNoNaN) {
  for (const auto& c : degenerateCases()) {
    const auto e = sf::estimateStiffness(c.series, c.window, c.parameters);
    EXPECT_EQ(e.status, c.expected) << c.name << ": got " << sf::toString(e.status) << " (" << e.message << ")";
    EXPECT_NE(e.message.find(c.reason), std::string::npos) << c.name << ": '" << c.reason << "' not in: " << e.message;
    expectFinite(e, c.name);
  }
}

TEST(EstimateStiffness, BandFitAtTheCrossingsBeatsRawInterpolation) {
  // Table IV's sponge (dF 18.1 N, dP 2.24 mm) is the hardest case: 1 N of force noise moves the raw
  // crossing of F_th by ~0.1 s along a slow ramp. The band fit (default) must be several times better.
  const auto rmsError = [](double band) {
    double sum = 0.0;
    constexpr int kSeeds = 20;
    for (unsigned seed = 1; seed <= kSeeds; ++seed) {
      PressProfile p;
      p.stiffness = 8.08e3;
      p.peak_force = 10.0 + 18.1;
      p.seed = seed;
      sf::StiffnessEstimatorParameters parameters;
      parameters.crossing_force_band = band;
      const auto e = sf::estimateStiffness(pressSeries(p), p.window(), parameters);
      EXPECT_TRUE(e.ok()) << "band " << band << " seed " << seed << ": " << e.message;
      sum += std::pow(e.stiffness / p.stiffness - 1.0, 2);
    }
    return std::sqrt(sum / kSeeds);
  };
  const double fitted = rmsError(sf::StiffnessEstimatorParameters{}.crossing_force_band);
  const double raw = rmsError(0.0);
  EXPECT_LT(fitted, 0.01) << "relative rms error with the band fit";
  EXPECT_GT(raw, 3.0 * fitted) << "raw " << raw << " vs fitted " << fitted;
}

TEST(EstimateStiffness, ThresholdCanBeRaised) {
  // A higher F_th moves P_b and P_e down the same spring: k stays, dF shrinks by the difference.
  PressProfile p;
  sf::StiffnessEstimatorParameters low, high;
  high.contact_threshold = 30.0;
  const auto series = pressSeries(p);
  const auto a = sf::estimateStiffness(series, p.window(), low);
  const auto b = sf::estimateStiffness(series, p.window(), high);
  ASSERT_TRUE(a.ok() && b.ok()) << a.message << " / " << b.message;
  EXPECT_NEAR(a.delta_force - b.delta_force, 20.0, 1e-9);
  EXPECT_LT(b.position_begin, a.position_begin);
  EXPECT_NEAR(b.stiffness / a.stiffness, 1.0, 0.02);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
