// The engineering rules against hand values (docs/model/hazard.md), the input
// distributions' quantiles and the Latin hypercube's strata.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "hazard/distribution.hpp"
#include "hazard/rules.hpp"
#include "hazard/sampling.hpp"

using namespace suffosion::hazard;

TEST_CASE("Sowers' rule and the paper's width against hand values", "[hazard]") {
  CHECK(sowers_diameter(9.0) == Approx(6.0).epsilon(1e-15));
  CHECK(paper_collapse_width(7.5) == 7.5);
}

TEST_CASE("Terzaghi's span: 2 c / gamma, and the seepage adds i gamma_w to gamma", "[hazard]") {
  CHECK(terzaghi_span(10e3, 9e3, 0.0) == Approx(2.2222222222).epsilon(1e-9));
  // i = 1 with gamma_w = 9.81 kN/m^3: 2 x 10 / 18.81.
  CHECK(terzaghi_span(10e3, 9e3, 1.0, 9810.0) == Approx(20.0 / 18.81).epsilon(1e-12));
  CHECK(terzaghi_span(10e3, 9e3, -0.5) == terzaghi_span(10e3, 9e3, 0.0));  // an upward gradient is not a load here
}

TEST_CASE("Drumm et al.'s critical number reproduces the worksheet's check values", "[hazard]") {
  const DrummCoefficients k = drumm_undrained(1.0);
  CHECK(k.critical_number(1.0) == Approx(3.8105).epsilon(1e-12));
  CHECK(k.critical_number(5.0) == Approx(10.1109).epsilon(1e-12));
  CHECK(k.critical_number(10.0) == Approx(15.4754).epsilon(1e-12));
  // Linear interpolation between the tabulated alpha and phi'.
  const DrummCoefficients half = drumm_undrained(0.75), p15 = drumm_drained(15.0);
  CHECK(half.c1 == Approx(0.5 * (1.6923 + 1.9944)).epsilon(1e-12));
  CHECK(half.d == Approx(0.5 * (0.6220 + 1.8914)).epsilon(1e-12));
  CHECK(p15.a == Approx(0.5 * (0.0004 - 0.0008)).epsilon(1e-12));
  CHECK(p15.c1 == Approx(0.5 * (2.0744 + 2.6131)).epsilon(1e-12));
  CHECK(drumm_drained(45.0).c1 == drumm_drained(30.0).c1);  // clamped to the table
}

TEST_CASE("Drumm et al.'s critical diameter: the worked examples of docs/model/hazard.md", "[hazard]") {
  const DrummCoefficients k = drumm_undrained(1.0);
  // H = 8 m, gamma = 19 kN/m^3: c_u = 10 kPa -> about 0.86 m, 20 kPa -> about 2.7 m, 5 kPa -> about 0.25 m
  // (the last beyond the charts' h/D <= 10).
  const DrummResult c10 = drumm_critical_diameter(k, 8.0, 19e3, 10e3);
  const DrummResult c20 = drumm_critical_diameter(k, 8.0, 19e3, 20e3);
  const DrummResult c5 = drumm_critical_diameter(k, 8.0, 19e3, 5e3);
  CHECK(c10.diameter == Approx(0.86).margin(0.01));
  CHECK_FALSE(c10.beyond_chart);
  CHECK(c20.diameter == Approx(2.7).margin(0.05));
  CHECK(c5.diameter == Approx(0.25).margin(0.01));
  CHECK(c5.beyond_chart);
  // At the critical size the factor of safety is 1: N_cr(h/D) = gamma h / c with h = D h/D.
  const double x = c10.h_over_d, h = c10.diameter * x;
  CHECK(k.critical_number(x) / (19e3 * h / 10e3) == Approx(1.0).epsilon(1e-9));
  // Buoyant gamma' = 9 kN/m^3: 5 kPa -> about 0.95 m, 10 kPa -> about 3.0 m.
  CHECK(drumm_critical_diameter(k, 8.0, 9e3, 5e3).diameter == Approx(0.95).margin(0.03));
  CHECK(drumm_critical_diameter(k, 8.0, 9e3, 10e3).diameter == Approx(3.0).margin(0.1));
  // A strong thin cover holds any void: no critical diameter.
  const DrummResult strong = drumm_critical_diameter(k, 1.0, 19e3, 200e3);
  CHECK(strong.stable);
  CHECK(strong.diameter == 0.0);
}

TEST_CASE("Distributions: quantiles of each kind against their closed forms", "[hazard]") {
  const Distribution tri{DistributionKind::triangular, 5.0, 15.0, 8.0};
  CHECK(tri.quantile(0.3) == Approx(8.0));  // F(mode) = (c - a) / (b - a) = 0.3
  CHECK(tri.quantile(0.1) == Approx(5.0 + std::sqrt(0.1 * 10.0 * 3.0)));
  CHECK(tri.quantile(0.9) == Approx(15.0 - std::sqrt(0.1 * 10.0 * 7.0)));
  const Distribution logn{DistributionKind::lognormal, 0.2, 2.0, 0.0};
  CHECK(logn.median() == Approx(0.2));
  CHECK(logn.quantile(0.8413447460685429) == Approx(0.4).epsilon(1e-9));  // one sd up: times gsd
  const Distribution logu{DistributionKind::log_uniform, -1.3, 0.3, 0.0};
  CHECK(logu.quantile(0.0) == Approx(std::pow(10.0, -1.3)));
  CHECK(logu.quantile(1.0) == Approx(std::pow(10.0, 0.3)));
  const Distribution normal{DistributionKind::normal, 19.5, 0.5, 0.0};
  CHECK(normal.quantile(0.975) == Approx(19.5 + 1.959964 * 0.5).epsilon(1e-6));
  CHECK(Distribution::fixed(3.0).quantile(0.123) == 3.0);
}

TEST_CASE("Distributions: improper ones and ones that leave their physical range are refused", "[hazard]") {
  CHECK(describe_problem({DistributionKind::triangular, 5.0, 15.0, 20.0}, 0, 1e3, true, false).find("mode") != std::string::npos);
  CHECK(describe_problem({DistributionKind::uniform, 3.0, 2.0, 0.0}, 0, 1e3, true, false).find("below max") != std::string::npos);
  CHECK(describe_problem({DistributionKind::normal, 1.0, 0.0, 0.0}, 0, 1e3, true, false).find("sd") != std::string::npos);
  CHECK(describe_problem({DistributionKind::lognormal, 1.0, 0.9, 0.0}, 0, 1e3, true, false).find("gsd") != std::string::npos);
  // A porosity of mean 0.35 and sd 0.2 reaches below 0 at its 0.1 % quantile.
  CHECK(describe_problem({DistributionKind::normal, 0.35, 0.2, 0.0}, 0, 1, true, true).find("leaves the physical range") !=
        std::string::npos);
  CHECK(describe_problem({DistributionKind::normal, 0.35, 0.03, 0.0}, 0, 1, true, true).empty());
  CHECK_FALSE(describe_problem(Distribution::fixed(0.0), 0, 1e3, true, false).empty());  // open at 0
  CHECK(describe_problem(Distribution::fixed(0.0), 0, 1e3, false, false).empty());
}

TEST_CASE("Latin hypercube: each stratum once per input and replicate, and the same bits for the same seed", "[hazard]") {
  const LatinHypercube a(64, 3, 7, 4), b(64, 3, 7, 4), c(64, 3, 8, 4);
  const std::size_t m = a.replicate_size();
  REQUIRE(m == 16);
  bool same = true, differs = false;
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t j = 0; j < 3; ++j) {
      std::set<std::size_t> strata;
      for (std::size_t k = 0; k < m; ++k) {
        const double u = a.u(r * m + k, j);
        CHECK(u > 0.0);
        CHECK(u < 1.0);
        strata.insert(std::size_t(u * double(m)));
      }
      CHECK(strata.size() == m);
    }
  for (std::size_t s = 0; s < 64; ++s)
    for (std::size_t j = 0; j < 3; ++j) same = same && a.u(s, j) == b.u(s, j), differs = differs || a.u(s, j) != c.u(s, j);
  CHECK(same);
  CHECK(differs);
  CHECK_THROWS(LatinHypercube(63, 3, 1, 4));
}

TEST_CASE("Monte Carlo estimate: the replicates' spread gives the standard error", "[hazard]") {
  // Replicate means 1, 2, 3, 4 (2 samples each): mean 2.5, sd 1.29, error sd / 2.
  const std::vector<double> v = {1, 1, 2, 2, 3, 3, 4, 4};
  const MonteCarloEstimate e = estimate(v, 4);
  CHECK(e.mean == Approx(2.5));
  CHECK(e.standard_error == Approx(std::sqrt(5.0 / 3.0) / 2.0));
}
