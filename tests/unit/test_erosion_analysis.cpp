// The erosion analysis on synthetic inputs whose answer is known: a surface with a known break time, a
// profile with a known width, three regime histories, the solid-fraction sampler on a known packing, and an
// ensemble's summary over runs whose regimes are given.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "data/analysis/ensemble.hpp"
#include "data/analysis/regime_map.hpp"
#include "data/analysis/sinkhole_analysis.hpp"
#include "reports/ensemble_report.hpp"
#include "solver/analysis/erosion.hpp"
#include "solver/analysis/profiles.hpp"

using namespace suffosion;
using namespace suffosion::analysis;

namespace {
constexpr double d = 3e-3;  // grain diameter, m
constexpr double H = 0.135;

// A surface at H with noise of 20 micrometres, falling at `rate` m/s from `t_break` on.
std::vector<double> surface(const std::vector<double>& t, double t_break, double rate, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 2e-5);
  std::vector<double> s;
  for (double ti : t) s.push_back(H - (ti > t_break ? rate * (ti - t_break) : 0.0) + noise(rng));
  return s;
}
std::vector<double> times(double t_end, double dt) {
  std::vector<double> t;
  for (int k = 0; k * dt <= t_end + 1e-12; ++k) t.push_back(k * dt);
  return t;
}
}  // namespace

TEST_CASE("t0 is found where a noisy surface starts to fall, within one sample of the threshold crossing",
          "[unit][analysis]") {
  const auto t = times(2.0, 0.005);
  const double t_break = 0.8, rate = 0.05;  // 1.5 mm (half a diameter) below after 0.03 s
  const Onset o = detect_onset(t, surface(t, t_break, rate), d);
  REQUIRE(o.found);
  CHECK(o.reference == Approx(H).margin(3e-5));
  const double crossing = t_break + 0.5 * d / rate;
  CHECK(o.t0 >= crossing - 1e-9);
  CHECK(o.t0 <= crossing + 0.005 + 1e-9);
  CHECK(o.final_drop == Approx(rate * (2.0 - t_break)).margin(1e-4));
}

TEST_CASE("a surface that holds, or rocks for one sample, has no t0", "[unit][analysis]") {
  const auto t = times(1.0, 0.005);
  std::vector<double> s = surface(t, 10.0, 0.0);
  CHECK_FALSE(detect_onset(t, s, d).found);
  s[100] -= 2 * d;  // one grain rocking at the top for one sample: rejected by the persistence
  CHECK_FALSE(detect_onset(t, s, d).found);
  s[101] -= 2 * d, s[102] -= 2 * d;  // three samples: a collapse
  const Onset o = detect_onset(t, s, d);
  REQUIRE(o.found);
  CHECK(o.t0 == Approx(t[100]));
}

TEST_CASE("the collapse width of a profile with a known trough", "[unit][analysis]") {
  // 1.5 mm bins across 40 cm; the undisturbed fraction 0.83 with +-0.02 noise; a trough of width W where the
  // fraction falls to 0.4, with soft edges of one bin.
  const double bin = 1.5e-3, W = 0.135;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.02, 0.02);
  std::vector<double> x, ref, now;
  for (int b = 0; b < 267; ++b) {
    x.push_back(-0.2 + (b + 0.5) * bin);
    ref.push_back(0.83 + noise(rng));
    const double inside = std::clamp((0.5 * W - std::abs(x.back())) / bin + 0.5, 0.0, 1.0);
    now.push_back(ref.back() - inside * 0.43 + noise(rng));
  }
  const Width w = collapse_width(x, ref, now, 0.0);
  REQUIRE(w.found);
  CHECK(w.width == Approx(W).margin(2 * bin));
  CHECK(0.5 * (w.x_left + w.x_right) == Approx(0.0).margin(bin));
  CHECK_FALSE(w.at_edge);
  // a loss across the whole sample (bonds broken from wall to wall) is found, but only as a bound
  std::vector<double> everywhere;
  for (double r : ref) everywhere.push_back(0.5 * r);
  const Width wall_to_wall = collapse_width(x, ref, everywhere, 0.0);
  REQUIRE(wall_to_wall.found);
  CHECK(wall_to_wall.at_edge);
  CHECK(wall_to_wall.width == Approx(267 * bin));
  // an undisturbed profile has no collapse zone
  CHECK_FALSE(collapse_width(x, ref, ref, 0.0).found);
  // a higher threshold than the trough's depth finds none either
  WidthRule deep;
  deep.threshold = 0.6;
  CHECK_FALSE(collapse_width(x, ref, now, 0.0, deep).found);
}

TEST_CASE("a collapse width bounded by the sample's side walls is stored as a bound and not as lambda",
          "[unit][analysis]") {
  data::SinkholeAnalysis a;
  a.cover_height = H;
  a.regime.onset.found = true;
  a.bonds.available = true;
  a.bonds.at_t0.found = true;
  a.bonds.at_t0.width = 0.4;
  a.bonds.at_t0.at_edge = true;
  CHECK(std::isnan(a.lambda_width()));
  CHECK(a.lambda_at_wall());
  auto numbers = a.numbers();
  CHECK(numbers.count("lambda_m") == 0);
  CHECK(numbers.count("lambda_over_h") == 0);
  CHECK(numbers.at("lambda_m_lower_bound") == Approx(0.4));
  // the same width inside the sample is lambda
  a.bonds.at_t0.at_edge = false;
  CHECK(a.lambda_width() == Approx(0.4));
  CHECK_FALSE(a.lambda_at_wall());
  numbers = a.numbers();
  CHECK(numbers.at("lambda_m") == Approx(0.4));
  CHECK(numbers.at("lambda_over_h") == Approx(0.4 / H));
  CHECK(numbers.count("lambda_m_lower_bound") == 0);
}

namespace {
// Erosion that stops: the eroded mass, the cavity (a third of the cover) and the front settle within 0.3 s
// under a surface that holds.
void settling_cavity(ErosionHistory& h) {
  h.surface = surface(h.time, 10.0, 0.0);
  for (double ti : h.time) {
    h.eroded.push_back(0.02 * (1.0 - std::exp(-ti / 0.1)));
    h.cavity.push_back(0.045 * (1.0 - std::exp(-ti / 0.1)));
    h.front.push_back(0.05 * (1.0 - std::exp(-ti / 0.1)));
  }
}
// A dropout: the front climbs from the orifice to the surface in `climb` s (the cavity to half the cover),
// and the surface falls at 0.2 m/s from t_break.
void climbing_dropout(ErosionHistory& h, double climb, double t_break) {
  h.surface = surface(h.time, t_break, 0.2);
  for (double ti : h.time) {
    h.eroded.push_back(0.05 * ti);
    h.cavity.push_back(std::min(0.5 * H, H * ti / climb));
    h.front.push_back(std::min(H - d, H * ti / climb));
  }
}
}  // namespace

TEST_CASE("three synthetic histories are classified as the three regimes", "[unit][analysis]") {
  const auto t = times(2.0, 0.005);
  ErosionHistory h;
  h.time = t;

  SECTION("stable cavity: erosion stops, the cavity stops at a third of the cover, the surface holds") {
    settling_cavity(h);
    const RegimeCall c = classify_regime(h, d);
    CHECK(c.regime == Regime::stable_cavity);
    CHECK(c.confidence > 0.5);
    CHECK_FALSE(c.onset.found);
    CHECK(c.max_cavity == Approx(0.045).margin(1e-4));
    CHECK(c.decided_by == "no collapse");
  }
  SECTION("dropout: the front climbs from the orifice to the surface by 0.6 s, the roof falls at 0.75 s") {
    climbing_dropout(h, 0.6, 0.75);
    const RegimeCall c = classify_regime(h, d);
    CHECK(c.regime == Regime::dropout);
    CHECK(c.t_first_break == Approx(0.005));
    CHECK(c.t_front == Approx(0.6 * (H - 2 * d) / H).margin(0.006));
    CHECK(c.onset.t0 == Approx(0.75 + 0.5 * d / 0.2).margin(0.006));
    CHECK(c.confidence > 0.5);  // climb / caving = 0.57 / 0.19 = 3.0: ln 3 / ln 4 = 0.79
    CHECK(c.decided_by == "progressive climb");
  }
  SECTION("subsidence: the surface sinks from 0.1 s, the front stays low") {
    h.surface = surface(t, 0.1, 0.02);
    for (double ti : t) {
      h.eroded.push_back(0.05 * ti);
      h.cavity.push_back(std::min(0.01, 0.1 * ti));
      h.front.push_back(std::min(0.03, 0.1 * ti));
    }
    const RegimeCall c = classify_regime(h, d);
    CHECK(c.regime == Regime::subsidence);
    CHECK(std::isnan(c.t_front));
    CHECK(c.onset.t0 == Approx(0.1 + 0.5 * d / 0.02).margin(0.006));
  }
  SECTION("subsidence: the cover breaks through in one sample at 0.02 s, the surface sinks from 0.2 s") {
    h.surface = surface(t, 0.2, 0.02);
    for (double ti : t) {
      h.eroded.push_back(0.05 * ti);
      h.cavity.push_back(0.0);
      h.front.push_back(ti >= 0.02 ? H - d : 0.0);
    }
    const RegimeCall c = classify_regime(h, d);
    CHECK(c.regime == Regime::subsidence);
    CHECK(c.t_front == Approx(0.02));
    CHECK(c.evidence.find("broke through at once") != std::string::npos);
    CHECK(c.confidence == Approx(1.0));
    CHECK(c.decided_by == "broken through");
  }
  SECTION("a climb as long as the caving-in: undecided") {
    h.surface = surface(t, 0.4, 0.2);  // t0 = 0.4075
    for (double ti : t) {
      h.eroded.push_back(0.05 * ti);
      h.cavity.push_back(0.0);
      h.front.push_back(ti < 0.1 ? 0.0 : std::min(H - d, 0.02 + (H - 0.02) * (ti - 0.1) / 0.15));  // 0.1 to 0.24 s
    }
    const RegimeCall c = classify_regime(h, d);
    CHECK(c.regime == Regime::undecided);  // climb 0.14 s, caving 0.17 s
    CHECK(c.evidence.find("ratio") != std::string::npos);
  }
  SECTION("nothing eroded: stable, and the evidence says the cover held intact") {
    h.surface = surface(t, 10.0, 0.0);
    for (std::size_t k = 0; k < t.size(); ++k) h.eroded.push_back(0.0), h.cavity.push_back(0.0), h.front.push_back(0.01);
    const RegimeCall c = classify_regime(h, d);
    CHECK(c.regime == Regime::stable_cavity);
    CHECK(c.evidence.find("held intact") != std::string::npos);
  }
  SECTION("erosion stopped, but a bond near the orifice ages and would fail within a run length: undecided") {
    settling_cavity(h);
    h.ageing_bonds.assign(t.size(), 12.0);
    h.failure_rate.assign(t.size(), 1.0 / 1.5);  // the weakest has 1.5 s left; the run lasted 2 s
    RegimeCall c = classify_regime(h, d);
    CHECK(c.regime == Regime::undecided);
    CHECK(c.bond_life == Approx(1.5));
    CHECK(c.evidence.find("still age") != std::string::npos);
    // With 8 s left (4 run lengths) the same history is a stable cavity, its confidence 1 - 2/8.
    std::fill(h.failure_rate.begin(), h.failure_rate.end(), 1.0 / 8.0);
    c = classify_regime(h, d);
    CHECK(c.regime == Regime::stable_cavity);
    CHECK(c.confidence == Approx(0.75).margin(1e-6));
    // No bond ages: stable, and the evidence says so.
    std::fill(h.failure_rate.begin(), h.failure_rate.end(), 0.0);
    c = classify_regime(h, d);
    CHECK(c.regime == Regime::stable_cavity);
    CHECK(c.evidence.find("no bond near the orifice ages") != std::string::npos);
  }
  SECTION("still eroding at the end with the surface intact: undecided, not a stable cavity") {
    h.surface = surface(t, 10.0, 0.0);
    for (double ti : t) {
      h.eroded.push_back(0.05 * ti);
      h.cavity.push_back(0.03 * ti);
      h.front.push_back(0.04 * ti);
    }
    const RegimeCall c = classify_regime(h, d);
    CHECK(c.regime == Regime::undecided);
    CHECK(c.evidence.find("run longer") != std::string::npos);
  }
  SECTION("front and collapse in the same sample: undecided") {
    h.surface = surface(t, 0.7, 1.0);
    for (double ti : t) {
      h.eroded.push_back(0.05 * ti);
      h.cavity.push_back(ti >= 0.7 ? H : 0.02);
      h.front.push_back(ti >= 0.7 ? H : 0.02);
    }
    const RegimeCall c = classify_regime(h, d);
    CHECK(c.regime == Regime::undecided);
    CHECK(c.confidence == 0.0);
  }
}

TEST_CASE("the call with the rule's numbers moved: a clear call holds and one near a number's edge moves with it",
          "[unit][analysis]") {
  const auto t = times(2.0, 0.005);
  ErosionHistory h;
  h.time = t;
  SECTION("a cavity whose erosion stopped long before the end holds under all twelve variants") {
    settling_cavity(h);
    const std::vector<RuleVariant> v = regime_sensitivity(h, d);
    REQUIRE(v.size() == 12);
    for (const RuleVariant& r : v) {
      INFO(r.key << " = " << r.value);
      CHECK(r.call.regime == Regime::stable_cavity);
    }
  }
  SECTION("a dropout whose climb is 2.5 times its caving-in is undecided at progressive_ratio 3 only") {
    // The front climbs from the orifice to within 2 d of the surface by 0.43 s; the surface caves in at 0.60 s.
    climbing_dropout(h, 0.45, 0.5925);
    REQUIRE(classify_regime(h, d).regime == Regime::dropout);
    for (const RuleVariant& r : regime_sensitivity(h, d)) {
      INFO(r.key << " = " << r.value << ": " << r.call.evidence);
      const bool edge = r.key == "progressive_ratio" && r.value > 2.0;
      CHECK(r.call.regime == (edge ? Regime::undecided : Regime::dropout));
    }
  }
}

namespace {
// The central column's bins (1.5 mm) from 2 cm below the floor: their heights z and an undisturbed profile,
// `value` in the cover (0 <= z < H), 0 elsewhere.
constexpr double column_bin = 1.5e-3;
void column_bins(int bins, double value, std::vector<double>& z, std::vector<double>& ref) {
  for (int b = 0; b < bins; ++b) {
    z.push_back(-0.02 + (b + 0.5) * column_bin);
    ref.push_back(z.back() >= 0.0 && z.back() < H ? value : 0.0);
  }
}
}  // namespace

TEST_CASE("the cavity's top is the highest void bin reached from the floor", "[unit][analysis]") {
  // To the top of a 13.5 cm cover, undisturbed at 0.82.
  const double bin = column_bin;
  std::vector<double> z, ref;
  column_bins(103, 0.82, z, ref);
  auto column = [&](double void_top, double void_value, double rest) {
    std::vector<double> c = ref;
    for (std::size_t b = 0; b < z.size(); ++b)
      if (z[b] >= 0.0 && z[b] < H) c[b] = z[b] < void_top ? void_value : rest;
    return c;
  };
  // an open vault to 6 cm with a grain falling through it at 3 cm (one bin at 0.5): the top is 6 cm
  std::vector<double> vault = column(0.06, 0.05, 0.82);
  for (std::size_t b = 0; b < z.size(); ++b)
    if (std::abs(z[b] - 0.03) < 0.5 * bin) vault[b] = 0.5;
  CHECK(cavity_top(z, ref, vault, H) == Approx(0.06).margin(bin));
  // a cover draining as through an hourglass: dilated to 0.5, no void
  CHECK(cavity_top(z, ref, column(0.06, 0.5, 0.82), H) == 0.0);
  // intact
  CHECK(cavity_top(z, ref, ref, H) == 0.0);
  // two dense bins in a row close the void: the top is the lower part
  std::vector<double> plugged = column(0.06, 0.05, 0.82);
  for (std::size_t b = 0; b < z.size(); ++b)
    if (z[b] > 0.02 && z[b] < 0.02 + 2 * bin) plugged[b] = 0.8;
  CHECK(cavity_top(z, ref, plugged, H) == Approx(0.02).margin(bin));
}

TEST_CASE("the damaged zone's top is the highest bin with a lost bond reached from the floor", "[unit][analysis]") {
  // To 2 bins above a 13.5 cm cover, 16 bonds a bin.
  const double bin = column_bin;
  std::vector<double> z, ref;
  column_bins(105, 16.0, z, ref);
  auto lose_one = [&](std::vector<double>& c, double at) {
    for (std::size_t b = 0; b < z.size(); ++b)
      if (std::abs(z[b] - at) < 0.5 * bin) c[b] -= 1.0;
  };
  CHECK(damaged_zone_top(z, ref, ref) == 0.0);  // intact
  // a bond lost in every other bin from the floor to 6 cm (one-bin gaps, bridged), and one at the surface
  std::vector<double> arch = ref;
  for (double at = 0.5 * bin; at < 0.06; at += 2 * bin) lose_one(arch, at);
  lose_one(arch, H - 0.5 * bin);
  CHECK(damaged_zone_top(z, ref, arch) == Approx(0.06).margin(2 * bin));
  // a gap of three bins (more than a grain diameter) above 3 cm ends the zone there
  std::vector<double> broken_off = ref;
  for (double at = 0.5 * bin; at < 0.03; at += bin) lose_one(broken_off, at);
  for (double at = 0.03 + 3.5 * bin; at < 0.06; at += bin) lose_one(broken_off, at);
  CHECK(damaged_zone_top(z, ref, broken_off) == Approx(0.03).margin(bin));
  // bonds lost at the surface only: no zone over the orifice
  std::vector<double> surface_only = ref;
  for (double at = H - 5.5 * bin; at < H; at += bin) lose_one(surface_only, at);
  CHECK(damaged_zone_top(z, ref, surface_only) == 0.0);
}

TEST_CASE("the damaged zone read from where bonds broke ignores intact bonds moved between bins", "[unit][analysis]") {
  // The column of the test above. The cover settles: in every other bin up to 4 cm one bond's midpoint
  // moves into the bin above, none breaks. Read from the intact bonds this is a zone to 4 cm; read from
  // the breaks it is none, until bonds break from the floor to 2 cm (every third bin: two-bin gaps, bridged).
  const double bin = column_bin;
  std::vector<double> z, ref;
  column_bins(105, 16.0, z, ref);
  std::vector<double> sagged = ref;
  for (std::size_t b = 0; b < z.size(); ++b)
    if (z[b] > 0.0 && z[b] < 0.04 && b % 2 == 0) sagged[b] -= 1.0, sagged[b + 1] += 1.0;
  CHECK(damaged_zone_top(z, ref, sagged) == Approx(0.04).margin(bin));
  std::vector<double> breaks(z.size(), 0.0);
  CHECK(damaged_zone_top_of_breaks(z, breaks) == 0.0);
  for (std::size_t b = 0; b < z.size(); ++b)
    if (z[b] > 0.0 && z[b] < 0.02 && (b % 3 == 0)) breaks[b] = 1.0;
  const double top = damaged_zone_top_of_breaks(z, breaks);
  CHECK(top == Approx(0.02).margin(3 * bin));
  CHECK(top > 0.015);
  // a break at the surface alone, or one three bins above the zone, does not extend it
  std::vector<double> with_surface = breaks;
  with_surface.back() = 1.0;
  for (std::size_t b = 0; b < z.size(); ++b)
    if (std::abs(z[b] - (top + 3.5 * bin)) < 0.5 * bin) with_surface[b] = 1.0;
  CHECK(damaged_zone_top_of_breaks(z, with_surface) == Approx(top));
}

TEST_CASE("bonds broken at the surface early do not make a progressive failure a subsidence", "[unit][analysis]") {
  // A dropout (the damaged zone climbs from the orifice to the surface by 0.6 s, the roof falls at 0.75 s)
  // whose first broken bonds are at the surface, at 0.01 s (a pressure applied at once): the highest broken
  // bond is at the surface from then on.
  const auto t = times(2.0, 0.005);
  ErosionHistory h;
  h.time = t;
  h.surface = surface(t, 0.75, 0.2);
  for (double ti : t) {
    h.eroded.push_back(0.05 * ti);
    h.cavity.push_back(0.0);
    h.front.push_back(ti >= 0.01 ? H - d : 0.0);
    h.damaged_zone.push_back(std::min(H - d, H * ti / 0.6));
  }
  const RegimeCall c = classify_regime(h, d);
  CHECK(c.regime == Regime::dropout);
  CHECK(c.t_front == Approx(0.6 * (H - 2 * d) / H).margin(0.006));
  CHECK(c.max_zone == Approx(H - d));
  CHECK(c.max_front == Approx(H - d));
  // Read from the highest broken bond, as in earlier versions, the same history is a subsidence.
  h.damaged_zone.clear();
  CHECK(classify_regime(h, d).regime == Regime::subsidence);
}

TEST_CASE("a surface that held while the damage climbed and then caved in before it arrived is a dropout",
          "[unit][analysis]") {
  // The picture of the paper's dropout read from where bonds broke: the damaged zone climbs
  // from the orifice to 0.6 H by 0.5 s, the surface holds and then sinks from 0.5 s at 0.1 m/s (t0 at
  // 0.515 s, down by 0.1 d at 0.503 s); the roof breaks up as it falls and the damage reaches the surface
  // 40 ms after t0.
  const auto t = times(1.0, 0.005);
  ErosionHistory h;
  h.time = t;
  const auto roof = [&](double zone_at_t0, double sinks_from, double rate) {
    h.surface = surface(t, sinks_from, rate);
    h.eroded.clear(), h.cavity.clear(), h.front.clear(), h.damaged_zone.clear();
    for (double ti : t) {
      h.eroded.push_back(ti > 0.5 ? 0.05 * (ti - 0.5) : 0.0);
      h.cavity.push_back(0.0);
      h.front.push_back(ti >= 0.005 ? H - d : 0.0);  // a bond at the surface early: the pressure front
      h.damaged_zone.push_back(ti < 0.005   ? 0.0
                               : ti < 0.515 ? zone_at_t0 * std::min(1.0, 0.3 + ti / 0.5)
                                            : std::min(H, zone_at_t0 + (H - zone_at_t0) * (ti - 0.515) / 0.04));
    }
  };
  roof(0.6 * H, 0.5, 0.1);
  const RegimeCall c = classify_regime(h, d);
  CHECK(c.regime == Regime::dropout);
  CHECK(c.onset.t0 == Approx(0.515).margin(0.006));
  CHECK(c.t_front > c.onset.t0);
  CHECK(c.t_sinking == Approx(0.503).margin(0.006));
  CHECK(c.evidence.find("the roof over it fell") != std::string::npos);
  CHECK(c.decided_by == "roof fell");
  // The same damage under a surface that sank from early on (1.5 mm from 0.02 s to t0): a subsidence.
  roof(0.6 * H, 0.02, 1.5e-3 / 0.495);
  const RegimeCall early = classify_regime(h, d);
  CHECK(early.regime == Regime::subsidence);
  CHECK(early.evidence.find("from early on") != std::string::npos);
  CHECK(early.decided_by == "surface sank first");
  // A roof of 0.7 H over a zone of 0.3 H that sinks after the same hold: the damage stayed low, a subsidence.
  roof(0.3 * H, 0.5, 0.1);
  CHECK(classify_regime(h, d).regime == Regime::subsidence);
}

TEST_CASE("a front and a surface that move within two samples are called when both orders agree", "[unit][analysis]") {
  // The damaged zone climbs from the orifice to 0.7 H by t0 and reaches the surface in the sample where the
  // surface caves in: the order of t_f and t0 cannot be told from the series, but a surface that held to
  // just before t0 (surface first: the roof fell) and a climb of 0.8 s against a caving-in of at most two
  // samples (front first) are both a dropout.
  const auto t = times(1.5, 0.005);
  ErosionHistory h;
  h.time = t;
  const auto history = [&](double sinks_from, double rate) {
    h.surface = surface(t, sinks_from, rate);
    const double t0 = detect_onset(t, h.surface, d).t0;
    h.eroded.clear(), h.cavity.clear(), h.front.clear(), h.damaged_zone.clear();
    for (double ti : t) {
      h.eroded.push_back(ti > t0 ? 0.05 * (ti - t0) : 0.0);
      h.cavity.push_back(0.0);
      const double zone = ti < 0.005 ? 0.0 : ti < t0 - 1e-9 ? 0.7 * H * std::min(1.0, ti / 0.8) : H;
      h.damaged_zone.push_back(zone);
      h.front.push_back(zone);
    }
    return t0;
  };
  const double t0 = history(0.8, 0.2);
  const RegimeCall c = classify_regime(h, d);
  REQUIRE(c.onset.t0 == Approx(t0));
  CHECK(std::abs(c.t_front - c.onset.t0) < 0.006);
  CHECK(c.regime == Regime::dropout);
  CHECK(c.confidence > 0.5);
  CHECK(c.evidence.find("both orders give a dropout") != std::string::npos);
  CHECK(c.decided_by == "both orders (roof fell; progressive climb)");
  // The same damage under a surface that sank from early on: surface first it is a subsidence, front first
  // a dropout, so the call waits for a finer series.
  history(0.02, 1.5e-3 / 0.79);
  const RegimeCall split = classify_regime(h, d);
  CHECK(std::abs(split.t_front - split.onset.t0) < 0.006);
  CHECK(split.regime == Regime::undecided);
  CHECK(split.evidence.find("series_interval") != std::string::npos);
  CHECK(split.evidence.find("Surface first: the surface caved in") != std::string::npos);  // its own numbers
  CHECK(split.decided_by == "order untold (surface sank first; progressive climb)");
}

TEST_CASE("a climb as long as the caving-in is a subsidence when the surface sank before the front came",
          "[unit][analysis]") {
  // The damaged zone climbs from the orifice to the surface in 0.06 s; the surface caves in at 0.115 s, as
  // long after as the climb took (a ratio of 1, between the rule's 1/2 and 2). Sinking from 0.02 s, the
  // surface is down by 0.1 d at 0.039 s, before the front arrives: a subsidence. Held to 0.07 s, after the
  // front arrived, it stays undecided.
  const auto t = times(0.5, 0.005);
  ErosionHistory h;
  h.time = t;
  for (double ti : t) {
    h.eroded.push_back(ti > 0.1 ? 0.05 * (ti - 0.1) : 0.0);
    h.cavity.push_back(0.0);
    h.damaged_zone.push_back(ti < 0.005 ? 0.0 : std::min(H, H * ti / 0.06));
    h.front.push_back(h.damaged_zone.back());
  }
  h.surface = surface(t, 0.02, 1.5e-3 / 0.095);
  const RegimeCall early = classify_regime(h, d);
  REQUIRE(early.onset.found);
  CHECK(early.onset.t0 == Approx(0.115).margin(0.006));
  CHECK(early.t_front == Approx(0.06).margin(0.006));
  CHECK(early.t_sinking < early.t_front);
  CHECK(early.regime == Regime::subsidence);
  CHECK(early.evidence.find("already sinking before the front reached it") != std::string::npos);
  CHECK(early.decided_by == "sank before the front");
  h.surface = surface(t, 0.07, 1.5e-3 / 0.045);
  const RegimeCall held = classify_regime(h, d);
  CHECK(held.onset.t0 == Approx(0.115).margin(0.006));
  CHECK(held.t_sinking > held.t_front);
  CHECK(held.regime == Regime::undecided);
  CHECK(held.decided_by == "climb as long as the caving-in");
}

namespace {
// A square packing of touching disks of r = 1 mm, 20 rows of 40 from y = 1 cm, those (column i, row j) that
// `keep` says; and the profile geometry over it: the floor at 1 cm, a cover of 4 cm, bins of 2 r (one disk
// column each), the column profile over x in [2, 6) cm from 1 cm below the floor to 1 cm above the cover.
constexpr double square_r = 1e-3;
template <class Keep>
dem::Grains square_packing(Keep keep) {
  dem::Grains g;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 40; ++i)
      if (keep(i, j)) g.add((2 * i + 1) * square_r, 0.01 + (2 * j + 1) * square_r, square_r, 2500.0);
  return g;
}
ProfileGeometry square_packing_geometry() {
  ProfileGeometry p;
  p.length = 0.08;
  p.column_x0 = 0.02, p.column_x1 = 0.06;
  p.floor_y = 0.01;
  p.cover_height = 0.04;
  p.z_min = -0.01, p.z_max = 0.05;
  p.bin = 2 * square_r;
  return p;
}
}  // namespace

TEST_CASE("the solid-fraction profiles of a square packing of touching disks are pi/4", "[unit][analysis]") {
  const Profiles prof =
      sample_profiles(square_packing([](int, int) { return true; }), dem::Bonds{}, {}, square_packing_geometry());
  REQUIRE(prof.column.size() == 30);
  REQUIRE(prof.across.size() == 40);
  CHECK(prof.column[0] == 0.0);   // the conduit, below the floor
  CHECK(prof.column[29] == 0.0);  // above the packing
  for (int b = 5; b < 25; ++b) CHECK(prof.column[std::size_t(b)] == Approx(M_PI / 4).margin(0.03));
  for (double v : prof.across) CHECK(v == Approx(M_PI / 4).margin(0.03));
}

TEST_CASE("the bond profiles count intact bonds at their midpoint and broken ones where they broke",
          "[unit][analysis]") {
  // The square packing of the test above (disks of r = 1 mm touching in rows of 40, 20 rows from y = 1 cm);
  // bonds between disk pairs (i, i + 1) with i even, so that on bins of 4 r each midpoint lies inside a bin:
  // 20 bonds per row. The upper half of the rows (j >= 10) of the left half of the cover (i < 20) is broken,
  // each logged at its midpoint.
  dem::Grains g;
  dem::Bonds bonds;
  std::vector<dem::BondBreak> breaks;
  const double r = 1e-3;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 40; ++i) g.add((2 * i + 1) * r, 0.01 + (2 * j + 1) * r, r, 2500.0);
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 40; i += 2) {
      bonds.add(j * 40 + i, j * 40 + i + 1, 2 * r);
      bonds.broken.back() = j >= 10 && i < 20;
      if (bonds.broken.back()) breaks.push_back({0.1, (2 * i + 2) * r, 0.01 + (2 * j + 1) * r});
    }
  ProfileGeometry p;
  p.length = 0.08;
  p.column_x0 = 0.02, p.column_x1 = 0.06;  // midpoints of i = 10, 12, ..., 28: 10 per row, 5 of them left
  p.floor_y = 0.01;
  p.cover_height = 0.04;
  p.z_min = 0.0, p.z_max = 0.04;
  p.bin = 4 * r;  // two rows per column bin; one bond per row in each x bin
  const Profiles prof = sample_profiles(g, bonds, breaks, p);
  REQUIRE(prof.column_bonds.size() == 10);
  REQUIRE(prof.column_breaks.size() == 10);
  REQUIRE(prof.across_bonds.size() == 20);
  const double column_area = p.bin * (p.column_x1 - p.column_x0), across_area = p.bin * p.cover_height;
  for (std::size_t b = 0; b < 10; ++b) CHECK(prof.column_bonds[b] * column_area == Approx(b < 5 ? 20.0 : 10.0));
  for (std::size_t b = 0; b < 10; ++b) CHECK(prof.column_breaks[b] * column_area == Approx(b < 5 ? 0.0 : 10.0));
  for (std::size_t b = 0; b < 20; ++b) CHECK(prof.across_bonds[b] * across_area == Approx(b < 10 ? 10.0 : 20.0));
  // The grains move up by one bin: the intact bonds go with them, the breaks stay where they happened.
  for (double& y : g.y) y += p.bin;
  const Profiles moved = sample_profiles(g, bonds, breaks, p);
  CHECK(moved.column_bonds[0] == 0.0);
  CHECK(moved.column_bonds[1] * column_area == Approx(20.0));
  for (std::size_t b = 0; b < 10; ++b) CHECK(moved.column_breaks[b] == prof.column_breaks[b]);
}

TEST_CASE("an ensemble's summary counts the runs per regime and takes a majority only over half", "[unit][analysis]") {
  using analysis::Regime;
  auto member = [](std::uint64_t seed, Regime r, double t0, double lambda) {
    data::EnsembleMember m;
    m.seed = seed, m.regime = r, m.t0 = t0, m.lambda = lambda, m.eroded_mass = double(seed);
    m.decided_by = r == Regime::dropout ? (seed == 1 ? "roof fell" : "progressive climb") : "no collapse";
    return m;
  };
  std::vector<data::EnsembleMember> runs = {member(1, Regime::dropout, 0.5, 0.18), member(2, Regime::dropout, 0.7, 0.14),
                                            member(3, Regime::stable_cavity, NAN, NAN),
                                            member(4, Regime::dropout, 0.6, NAN)};
  const data::EnsembleSummary s = data::summarise_ensemble(runs);
  CHECK(s.runs == 4);
  CHECK(s.count[int(Regime::dropout)] == 3);
  CHECK(s.count[int(Regime::stable_cavity)] == 1);
  CHECK(s.majority == Regime::dropout);
  CHECK(s.majority_share == Approx(0.75));
  CHECK(s.lines == std::map<std::string, std::size_t>{{"no collapse", 1}, {"progressive climb", 2}, {"roof fell", 1}});
  // t0 over the three that have one: mean 0.6, sample sd 0.1, range 0.5 to 0.7; lambda over two.
  CHECK(s.t0.count == 3);
  CHECK(s.t0.mean == Approx(0.6));
  CHECK(s.t0.sd == Approx(0.1));
  CHECK(s.t0.min == Approx(0.5));
  CHECK(s.t0.max == Approx(0.7));
  CHECK(s.lambda.count == 2);
  CHECK(s.lambda.mean == Approx(0.16));
  CHECK(s.eroded_mass.mean == Approx(2.5));

  // Two against two: no majority.
  runs[3].regime = Regime::stable_cavity;
  const data::EnsembleSummary split = data::summarise_ensemble(runs);
  CHECK(split.majority == Regime::undecided);
  CHECK(split.majority_share == 0.0);
  // A majority of undecided runs is no regime either, but is counted as what it is.
  for (auto& m : runs) m.regime = Regime::undecided;
  const data::EnsembleSummary unsure = data::summarise_ensemble(runs);
  CHECK(unsure.count[int(Regime::undecided)] == 4);
  CHECK(unsure.majority == Regime::undecided);
  CHECK(unsure.majority_share == 0.0);
  // One value: no spread; none: NaN.
  CHECK(data::spread_of({2.0}).sd == 0.0);
  CHECK(data::spread_of({NAN}).count == 0);
  CHECK(std::isnan(data::spread_of({}).mean));
}

TEST_CASE("a regime map writes a row per point with its runs per regime and its majority", "[unit][analysis]") {
  using analysis::Regime;
  auto point = [](double pressure, double coh, std::vector<Regime> regimes) {
    data::MapPoint p;
    p.values = {pressure, coh};
    p.cover_height = 0.1;
    for (std::size_t k = 0; k < regimes.size(); ++k) {
      data::EnsembleMember m;
      m.seed = k + 1, m.regime = regimes[k];
      if (regimes[k] == Regime::dropout) m.t0 = 0.4, m.lambda = 0.12;
      m.decided_by = regimes[k] == Regime::dropout ? (k == 0 ? "roof fell" : "progressive climb") : "no collapse";
      p.members.push_back(m);
    }
    p.summary = data::summarise_ensemble(p.members);
    return p;
  };
  const std::vector<data::MapPoint> points = {
      point(500, 95, {Regime::stable_cavity, Regime::stable_cavity, Regime::stable_cavity}),
      point(1000, 95, {Regime::dropout, Regime::stable_cavity, Regime::undecided}),
      point(2000, 95, {Regime::dropout, Regime::dropout, Regime::stable_cavity}),
      point(4000, 95, {Regime::undecided, Regime::undecided, Regime::subsidence})};
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "suffosion_test_regime_map";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  reports::write_regime_map(dir.string(), "paper_dropout", {"fluid.inlet_pressure", "sample.cohesion_number"}, points);
  std::ifstream in(dir / "map.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  REQUIRE(lines.size() == 5);
  CHECK(lines[0].rfind("fluid.inlet_pressure,sample.cohesion_number,runs,failed,stable_cavity,dropout,", 0) == 0);
  CHECK(lines[1].rfind("500,95,3,0,3,0,0,0,stable cavity,1,", 0) == 0);
  CHECK(lines[2].rfind("1000,95,3,0,1,1,0,1,split,0,", 0) == 0);  // no regime over half
  CHECK(lines[3].rfind("2000,95,3,0,1,2,0,0,dropout,0.6666", 0) == 0);
  CHECK(lines[3].find(",0.4,1.2,") != std::string::npos);             // mean t0, and lambda / H = 0.12 / 0.1
  CHECK(lines[4].rfind("4000,95,3,0,0,0,1,2,undecided,0,", 0) == 0);  // most runs undecided: not "split"
  CHECK(std::filesystem::file_size(dir / "map.png") > 1000);
  REQUIRE(std::filesystem::exists(dir / "map.md"));
  std::ifstream md_in(dir / "map.md");
  const std::string md((std::istreambuf_iterator<char>(md_in)), std::istreambuf_iterator<char>());
  CHECK(md.find("| the rule's lines |") != std::string::npos);
  CHECK(md.find("| no collapse 1, progressive climb 1, roof fell 1 |") != std::string::npos);  // the 2000 Pa point
  CHECK(data::map_point_folder({"fluid.inlet_pressure", "geometry.orifice"}, {"1000", "0.045"}) ==
        "fluid.inlet_pressure=1000__geometry.orifice=0.045");
}

TEST_CASE("the surface profile follows a trough cut into a square packing", "[unit][analysis]") {
  // 20 rows of 40 touching disks (r = 1 mm) from y = 1 cm; the disks of columns 15-24 above row 11 removed.
  // A bin of 2 r holds one disk column; the mean, over the bin, of a disk's top is its centre plus the mean
  // height of a half circle, pi r / 4, within one sampling cell (bin / 8).
  const double r = square_r;
  const ProfileGeometry p = square_packing_geometry();
  const Profiles prof = sample_profiles(square_packing([](int i, int j) { return j < 12 || i < 15 || i >= 25; }),
                                        dem::Bonds{}, {}, p);
  REQUIRE(prof.surface.size() == 40);
  const double cap = M_PI / 4 * r - r;  // the mean top of a disk against its highest point
  for (std::size_t b = 0; b < 40; ++b) {
    const double top = (b >= 15 && b < 25) ? 24 * r : 40 * r;
    CHECK(prof.surface[b] == Approx(top + cap).margin(p.bin / 8));
  }
  // A column with no grain at all reads the bottom of the sampled range.
  const Profiles empty = sample_profiles(dem::Grains{}, dem::Bonds{}, {}, p);
  for (double z : empty.surface) CHECK(z == Approx(p.z_min));
}

TEST_CASE("the surface trough over the orifice: its width, depth and area, its depth threshold and a wall",
          "[unit][analysis]") {
  // Bins of 1 cm from -10 to +10 cm; the surface at 0.1 m, a trough of 2 cm depth over x in [-3, 3) cm
  // with a 0.3 cm dip (below the 0.5 cm threshold) at +1 cm, and a second, deeper one at +7 cm that is not
  // over a 2 cm orifice.
  std::vector<double> x, ref, now;
  for (int k = 0; k < 20; ++k) {
    x.push_back(-0.095 + 0.01 * k);
    ref.push_back(0.1);
    now.push_back(0.1);
  }
  for (int k = 7; k < 13; ++k) now[std::size_t(k)] = 0.08;
  now[11] = 0.097;
  now[17] = 0.05;
  const Trough t = surface_trough(x, ref, now, 0.0, 0.01, 0.005);
  REQUIRE(t.found);
  CHECK(t.x_left == Approx(-0.03));
  CHECK(t.x_right == Approx(0.03));
  CHECK(t.width == Approx(0.06));
  CHECK(t.max_depth == Approx(0.02));
  CHECK(t.area == Approx(5 * 0.02 * 0.01 + 0.003 * 0.01));
  CHECK_FALSE(t.at_edge);
  // A threshold above the trough's depth finds none over the orifice (the deeper one elsewhere is not it).
  CHECK_FALSE(surface_trough(x, ref, now, 0.0, 0.01, 0.025).found);
  // The deeper one is found when the orifice is over it; a drop in the last bin is at a wall.
  now[19] = 0.05;
  now[18] = 0.05;
  const Trough side = surface_trough(x, ref, now, 0.07, 0.005, 0.005);
  REQUIRE(side.found);
  CHECK(side.x_left == Approx(0.07));  // bins 17-19: [7, 10) cm
  CHECK(side.at_edge);
  CHECK(side.max_depth == Approx(0.05));
  // A surface that held has no trough.
  CHECK_FALSE(surface_trough(x, ref, ref, 0.0, 0.01, 0.005).found);
}
