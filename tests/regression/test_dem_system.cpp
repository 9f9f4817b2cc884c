// The DEM system as a whole: invariants, reproducibility, deposition, and the extreme cases.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <random>
#include <tuple>

#include "solver/core/error.hpp"
#include "solver/dem/neighbours.hpp"
#include "solver/dem/system.hpp"
#include "solver/scene/packing.hpp"

using namespace suffosion;
using namespace suffosion::dem;

namespace {

constexpr double r0 = 1.5e-3;

DemConfig laws() {
  DemConfig c;
  c.contact.kn = 4e6;
  c.contact.kt = 1e6;
  c.contact.zeta_n = damping_ratio_from_restitution(0.3);
  c.contact.mu = 0.5;
  c.bond.kn = 4e6;
  c.bond.kt = 1e6;
  c.bond.strength = 10.0;
  c.bond.moment_arm = r0;
  c.time_step = 1.5e-5;
  return c;
}

// Grains on a jittered square grid of spacing `spacing` (in mean diameters), with polydisperse radii.
Grains grid(int nx, int ny, double spacing, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Grains g;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double r = r0 * (0.8 + 0.4 * u(rng));
      g.add((i + 0.5) * spacing * 2 * r0 + 0.02 * r0 * u(rng), (j + 0.5) * spacing * 2 * r0, r, 2500.0);
    }
  return g;
}

scene::PackingSpec small_sample(std::uint64_t seed) {
  scene::PackingSpec s;
  s.length = 0.06;
  s.height = 0.03;
  s.seed = seed;
  s.dem = laws();
  return s;
}

}  // namespace

TEST_CASE("Newton's third law: the internal forces of a packing sum to zero", "[regression][dem]") {
  DemConfig c = laws();
  c.gravity = {0.0, 0.0};
  c.max_initial_overlap = 0.5;       // compressed on purpose: many overlaps
  Grains g = grid(20, 20, 0.96, 5);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> v(-0.05, 0.05);
  for (std::size_t k = 0; k < g.size(); ++k) g.vx[k] = v(rng), g.vy[k] = v(rng), g.omega[k] = 20 * v(rng);
  DemSystem s(g, {}, c);
  s.bond_contacts(0.02);
  s.run(20);
  double fx = 0, fy = 0, scale = 0;
  for (std::size_t k = 0; k < s.grains().size(); ++k)
    fx += s.grains().fx[k], fy += s.grains().fy[k], scale += std::abs(s.grains().fx[k]) + std::abs(s.grains().fy[k]);
  REQUIRE(scale > 0);
  CHECK(std::abs(fx) < 1e-12 * scale);
  CHECK(std::abs(fy) < 1e-12 * scale);
}

TEST_CASE("a damped packing never gains energy", "[regression][dem]") {
  DemConfig c = laws();
  c.gravity = {0.0, 0.0};
  c.max_initial_overlap = 0.5;       // compressed on purpose: it relaxes
  Grains g = grid(15, 15, 0.97, 8);
  DemSystem s(g, scene::box_walls(15 * 0.97 * 2 * r0, 15 * 0.97 * 2 * r0), c);
  double previous = s.kinetic_energy() + s.elastic_energy();
  REQUIRE(previous > 0);
  for (int k = 0; k < 200; ++k) {
    s.run(10);
    const double e = s.kinetic_energy() + s.elastic_energy();
    CHECK(e <= previous * (1 + 1e-9));
    previous = e;
  }
}

TEST_CASE("a settled bonded packing stays at rest", "[regression][dem]") {
  DemSystem s = scene::make_packing(small_sample(3));
  const std::vector<double> x0 = s.grains().x, y0 = s.grains().y;
  s.run(std::int64_t(0.2 / s.config().time_step));
  double worst = 0;
  for (std::size_t k = 0; k < x0.size(); ++k)
    worst = std::max(worst, std::hypot(s.grains().x[k] - x0[k], s.grains().y[k] - y0[k]));
  INFO("largest displacement " << worst << " m");
  CHECK(worst < 1e-3 * r0);
  CHECK(s.intact_bonds() == s.bonds().size());
}

TEST_CASE("removing a grain that touches nothing changes no other grain's motion", "[regression][dem]") {
  // A pile settled under gravity with friction loads the contacts' tangential springs; a grain falling far
  // above it, number 0 so that every other grain is renumbered, is removed from one copy of the system,
  // and the other copy only rebuilds its lists and forces (moved()). Both must go on the same to the bit.
  // (Formerly a removal dropped every tangential spring of the sample.)
  DemConfig c = laws();
  Grains g;
  g.add(4 * r0, 0.2, r0, 2500.0);  // far above the pile
  const Grains pile = grid(8, 6, 1.3, 3);
  for (std::size_t k = 0; k < pile.size(); ++k) g.add(pile.x[k], pile.y[k], pile.r[k], 2500.0);
  DemSystem removed(g, scene::box_walls(8 * 1.3 * 2 * r0, 0.5), c);
  removed.run(8000);  // 0.12 s: the pile has settled
  REQUIRE(removed.grains().y[0] > 0.05);  // still falling, touching nothing
  DemSystem kept = removed;
  std::vector<std::uint8_t> keep(removed.grains().size(), 1);
  keep[0] = 0;
  REQUIRE(removed.remove_grains(keep) == 1);
  kept.moved();
  CHECK(removed.elastic_energy() == kept.elastic_energy());
  removed.run(500);
  kept.run(500);
  const std::vector<double> x_kept(kept.grains().x.begin() + 1, kept.grains().x.end());
  const std::vector<double> vy_kept(kept.grains().vy.begin() + 1, kept.grains().vy.end());
  CHECK(removed.grains().x == x_kept);
  CHECK(removed.grains().vy == vy_kept);
}

TEST_CASE("same seed, same sample, and the same result at 1 and 2 threads, to the bit", "[regression][dem]") {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  DemSystem a = scene::make_packing(small_sample(11));
  a.run(500);
  omp_set_num_threads(2);
  DemSystem b = scene::make_packing(small_sample(11));
  b.run(500);
  omp_set_num_threads(threads);
  REQUIRE(a.grains().size() == b.grains().size());
  CHECK(a.grains().x == b.grains().x);
  CHECK(a.grains().vy == b.grains().vy);
  CHECK(a.bonds().size() == b.bonds().size());
  DemSystem other = scene::make_packing(small_sample(12));
  CHECK(other.grains().x != a.grains().x);
}

TEST_CASE("the neighbour lists change no result: any skin gives the same bits", "[regression][dem]") {
  // With the default skin the pair and wall lists are rebuilt many times; with a skin of 10 cm every pair
  // and every wall is listed at once and never dropped. Trajectories and wall loads must be the same bits.
  // (a) grains falling onto the floor (the grains trigger the rebuilds); (b) weightless grains at rest and
  // a platen coming down onto them (only the platen does, until it touches them).
  const Grains start = grid(6, 6, 1.3, 5);
  const double L = 6 * 1.3 * 2 * r0, H = 6 * 1.3 * 2 * r0 + 0.01;
  auto run = [&](double skin, bool gravity, double platen_speed) {
    DemConfig c = laws();
    c.skin = skin;
    if (!gravity) c.gravity = {0.0, 0.0};
    DemSystem s(start, {{0, 0, L, 0}, {0, 0, 0, H}, {L, 0, L, H}, {0, H, L, H, 0.0, -platen_speed}}, c);
    double platen_peak = 0.0;
    for (int k = 0; k < 3000; ++k) {
      s.step();
      platen_peak = std::max(platen_peak, s.walls()[3].fy);
    }
    return std::tuple{s.grains().x, s.grains().omega, s.walls()[0].fy, platen_peak, s.neighbour_rebuilds()};
  };
  for (const auto& [gravity, platen_speed] : {std::pair{true, 0.0}, std::pair{false, 0.5}}) {
    INFO((gravity ? "falling grains" : "moving platen"));
    const auto [x_a, w_a, floor_a, platen_a, rebuilds_a] = run(0.0, gravity, platen_speed);
    const auto [x_b, w_b, floor_b, platen_b, rebuilds_b] = run(0.1, gravity, platen_speed);
    CHECK(rebuilds_a > 10);
    CHECK(rebuilds_b == 1);  // the build at construction only
    if (!gravity) CHECK(platen_a > 1.0);  // the platen did press on the grains (N/m)
    else CHECK(floor_a < -1.0);           // the grains did land (they push the floor down)
    CHECK(x_a == x_b);
    CHECK(w_a == w_b);
    CHECK(floor_a == floor_b);
    CHECK(platen_a == platen_b);
  }
}

TEST_CASE("the pair list holds exactly the pairs within reach, the same at 1 and 2 threads", "[regression][dem]") {
  // 1600 grains: above the size from which the build runs on the threads, each on its block of grains.
  // Twice: a grid numbered row by row, and the same grains numbered at random (as a collapsing cover ends
  // up: neighbours in space far apart in the list), 20 of them thrown far away (the grid of cells grows).
  const Grains ordered = grid(40, 40, 1.02, 9);
  Grains shuffled;
  std::vector<std::size_t> order(ordered.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::mt19937_64 rng(4);
  std::shuffle(order.begin(), order.end(), rng);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t o = order[k];
    const double away = k < 20 ? 1.0 + 0.01 * double(k) : 0.0;
    shuffled.add(ordered.x[o] + away, ordered.y[o] - 0.5 * away, ordered.r[o], 2500.0);
  }
  const double skin = 0.2 * r0;
  for (const Grains* g : {&ordered, static_cast<const Grains*>(&shuffled)}) {
    std::vector<std::pair<std::int32_t, std::int32_t>> expected;  // every pair, tested one by one
    for (std::size_t i = 0; i < g->size(); ++i)
      for (std::size_t j = i + 1; j < g->size(); ++j) {
        const double dx = g->x[j] - g->x[i], dy = g->y[j] - g->y[i], reach = g->r[i] + g->r[j] + skin;
        if (dx * dx + dy * dy < reach * reach) expected.emplace_back(std::int32_t(i), std::int32_t(j));
      }
    const int threads = omp_get_max_threads();
    for (int t : {1, 2}) {
      omp_set_num_threads(t);
      const PairList pairs = build_pairs(*g, skin);
      INFO((g == &ordered ? "ordered, " : "shuffled, ")
           << t << " threads: " << pairs.size() << " pairs, " << expected.size() << " expected");
      REQUIRE(pairs.size() == expected.size());
      bool same = true;
      for (std::size_t p = 0; p < pairs.size(); ++p)
        same = same && pairs.i[p] == expected[p].first && pairs.j[p] == expected[p].second;
      CHECK(same);
    }
    omp_set_num_threads(threads);
    CHECK(expected.size() > g->size());  // a dense grid: most grains reach their right and upper neighbours
  }
}

TEST_CASE("deposition gives a dense 2D polydisperse packing", "[regression][dem]") {
  scene::PackingReport r;
  DemSystem s = scene::make_packing(small_sample(3), &r);
  INFO("solid fraction " << r.solid_fraction << ", " << r.grains << " grains, " << r.bonds << " bonds");
  // 2D random packings of polydisperse disks settle near 0.80-0.84 (dense random packing of disks).
  CHECK(r.solid_fraction > 0.78);
  CHECK(r.solid_fraction < 0.86);
  CHECK(double(r.bonds) / double(r.grains) > 1.5);  // coordination above 3
  for (std::size_t k = 0; k < s.grains().size(); ++k) CHECK(s.grains().y[k] <= 0.03);
}

TEST_CASE("extreme cases: one grain, 50 000 grains, overlaps at start, zero and huge bond strength",
          "[regression][dem][extreme]") {
  SECTION("a single grain falls on the floor and rests there") {
    Grains g;
    g.add(0.01, 0.01, r0, 2500.0);
    DemSystem s(g, scene::box_walls(0.02, 0.02), laws());
    s.run(40000);
    CHECK(s.grains().y[0] == Approx(r0).epsilon(1e-3));
  }
  SECTION("50 000 grains step") {
    Grains g = grid(250, 200, 1.25, 1);
    DemSystem s(g, scene::box_walls(250 * 1.25 * 2 * r0, 200 * 1.25 * 2 * r0), laws());
    s.run(20);
    CHECK(s.grains().size() == 50000);
    CHECK(std::isfinite(s.kinetic_energy()));
  }
  SECTION("grains overlapping by half a radius are refused with the count and the fix") {
    Grains g;
    g.add(0.0, 0.0, r0, 2500.0);
    g.add(1.5 * r0, 0.0, r0, 2500.0);
    CHECK_THROWS_WITH(DemSystem(g, {}, laws()), Catch::Contains("1 pairs of grains overlap") &&
                                                    Catch::Contains("50 %") && Catch::Contains("deposition"));
  }
  SECTION("zero bond strength: every bond breaks at once; a huge one: none breaks") {
    scene::PackingSpec weak = small_sample(3);
    weak.dem.bond.strength = 0.0;
    DemSystem s = scene::make_packing(weak);
    s.run(10);
    CHECK(s.intact_bonds() == 0);
    scene::PackingSpec strong = small_sample(3);
    strong.dem.bond.strength = 1e12;
    DemSystem t = scene::make_packing(strong);
    t.grains().vy[0] = -1.0;  // a kick
    t.run(2000);
    CHECK(t.intact_bonds() == t.bonds().size());
  }
}
