// Lattice invariants and the equivalence of the optimised AA-pattern lattice with the plain reference.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include "solver/core/checkpoint.hpp"
#include "solver/core/error.hpp"
#include "solver/lbm/lattice.hpp"
#include "solver/lbm/reference_kernel.hpp"

using namespace suffosion::lbm;

namespace {

LatticeConfig config(int nx, int ny, double tau, double magic = 3.0 / 16.0) {
  LatticeConfig c;
  c.nx = nx;
  c.ny = ny;
  c.omega_plus = 1.0 / tau;
  c.omega_minus = omega_minus_from_magic(c.omega_plus, magic);
  return c;
}

// Equilibrium at a random density and velocity, plus a random non-equilibrium part, at every node.
template <class L>
void randomise(L& lat, int nx, int ny, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const double rho = 1 + 0.01 * d(rng), ux = 0.03 * d(rng), uy = 0.03 * d(rng);
      for (int i = 0; i < 9; ++i) {
        const double cu = d2q9::cx[i] * ux + d2q9::cy[i] * uy;
        const double feq = d2q9::w[i] * rho * (1 + 3 * cu + 4.5 * cu * cu - 1.5 * (ux * ux + uy * uy));
        lat.set_population(x, y, i, feq * (1 + 0.01 * d(rng)));
      }
    }
}

// The largest population difference between two lattices (or a lattice and the reference) over a's fluid nodes.
template <class A, class B>
double max_difference(const A& a, const B& b, int nx, int ny) {
  double worst = 0;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      if (a.is_solid(x, y)) continue;
      for (int i = 0; i < 9; ++i) worst = std::max(worst, std::abs(a.population(x, y, i) - b.population(x, y, i)));
    }
  return worst;
}

// Runs the optimised and the reference lattice side by side from the same random state on a random
// solid mask (about 30 % solid) and returns the largest population difference after `steps` steps.
template <class T>
double compare_with_reference(LatticeConfig c, int steps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Lattice<T> fast(c);
  ReferenceLattice ref(c);
  std::bernoulli_distribution solid(0.3);
  for (int y = 0; y < c.ny; ++y)
    for (int x = 0; x < c.nx; ++x)
      if (solid(rng)) fast.set_solid(x, y, true), ref.set_solid(x, y, true);
  fast.initialise(1.0, 0.0, 0.0);
  ref.initialise(1.0, 0.0, 0.0);
  std::mt19937_64 a(seed + 1), b(seed + 1);
  randomise(fast, c.nx, c.ny, a);
  randomise(ref, c.nx, c.ny, b);
  fast.update_topology();
  for (int s = 0; s < steps; ++s) {
    fast.step();
    ref.step();
  }
  return max_difference(fast, ref, c.nx, c.ny);
}

}  // namespace

TEST_CASE("collide and stream conserve mass and momentum on a periodic box", "[unit][lbm]") {
  LatticeConfig c = config(37, 23, 0.7);
  for (auto& s : c.sides) s.type = SideType::periodic;
  SECTION("molecular viscosity") {}
  SECTION("with the Smagorinsky subgrid viscosity") { c.smagorinsky = 0.3; }
  Lattice<double> lat(c);
  lat.initialise(1.0, 0.0, 0.0);
  std::mt19937_64 rng(3);
  randomise(lat, c.nx, c.ny, rng);
  const double m0 = lat.total_mass();
  const auto j0 = lat.total_momentum();
  for (int s = 0; s < 101; ++s) lat.step();  // odd count: ends on the other parity
  CHECK(std::abs(lat.total_mass() - m0) < 1e-12 * m0);
  const auto j1 = lat.total_momentum();
  CHECK(std::abs(j1[0] - j0[0]) < 1e-13 * m0);
  CHECK(std::abs(j1[1] - j0[1]) < 1e-13 * m0);
}

TEST_CASE("a body force adds exactly F per node and step to the momentum of a periodic box", "[unit][lbm]") {
  LatticeConfig c = config(16, 12, 0.9);
  for (auto& s : c.sides) s.type = SideType::periodic;
  c.force_x = 1e-5;
  c.force_y = -2e-6;
  Lattice<double> lat(c);
  lat.initialise(1.0, 0.0, 0.0);
  const auto j0 = lat.total_momentum();
  for (int s = 0; s < 50; ++s) lat.step();
  const auto j1 = lat.total_momentum();
  CHECK(j1[0] - j0[0] == Approx(50 * 16 * 12 * 1e-5).epsilon(1e-10));
  CHECK(j1[1] - j0[1] == Approx(50 * 16 * 12 * -2e-6).epsilon(1e-10));
}

TEST_CASE("bounce-back conserves mass on a random solid mask in a closed box", "[unit][lbm]") {
  LatticeConfig c = config(30, 20, 0.6, 0.25);
  Lattice<double> lat(c);  // four resting walls
  std::mt19937_64 rng(5);
  std::bernoulli_distribution solid(0.3);
  for (int y = 0; y < c.ny; ++y)
    for (int x = 0; x < c.nx; ++x)
      if (solid(rng)) lat.set_solid(x, y, true);
  lat.initialise(1.0, 0.0, 0.0);
  randomise(lat, c.nx, c.ny, rng);
  lat.update_topology();
  const double m0 = lat.total_mass();
  for (int s = 0; s < 200; ++s) lat.step();
  CHECK(std::abs(lat.total_mass() - m0) < 1e-12 * m0);
}

TEST_CASE("the AA-pattern lattice equals the plain reference on a random solid mask", "[unit][lbm]") {
  SECTION("periodic box with a body force, double: to round-off") {
    LatticeConfig c = config(24, 18, 0.62);
    for (auto& s : c.sides) s.type = SideType::periodic;
    c.force_x = 2e-5;
    c.force_y = 1e-5;
    CHECK(compare_with_reference<double>(c, 40, 11) < 1e-14);
  }
  SECTION("moving walls west/east, periodic south/north, double") {
    LatticeConfig c = config(20, 21, 0.8, 0.25);
    c.sides[0].wall_uy = 0.02;
    c.sides[1].wall_uy = -0.01;
    c.sides[2].type = c.sides[3].type = SideType::periodic;
    CHECK(compare_with_reference<double>(c, 41, 12) < 1e-14);
  }
  SECTION("Zou-He pressure north/south, walls west/east (the sinkhole layout), double") {
    LatticeConfig c = config(22, 30, 0.54);
    c.sides[3].type = SideType::pressure;
    c.sides[3].density = 1.01;
    c.sides[2].type = SideType::pressure;
    c.sides[2].density = 0.995;
    c.sides[0].wall_ux = 0.0;
    CHECK(compare_with_reference<double>(c, 40, 13) < 1e-13);
  }
  SECTION("Smagorinsky subgrid viscosity, Zou-He north/south, a body force, double: to round-off") {
    // C = 0.5 on the random 1 % non-equilibrium moves tau by a few hundredths: the local rates matter.
    LatticeConfig c = config(22, 30, 0.54);
    c.smagorinsky = 0.5;
    c.sides[3].type = SideType::pressure;
    c.sides[3].density = 1.01;
    c.sides[2].type = SideType::pressure;
    c.sides[2].density = 0.995;
    c.force_x = 1e-5;
    CHECK(compare_with_reference<double>(c, 40, 15) < 1e-13);
    LatticeConfig molecular = c;
    molecular.smagorinsky = 0.0;
    CHECK(compare_with_reference<double>(molecular, 40, 15) < 1e-13);
    // and the subgrid viscosity does change the flow (the comparison above is not blind to it)
    Lattice<double> les(c), plain(molecular);
    les.initialise(1.0, 0.0, 0.0), plain.initialise(1.0, 0.0, 0.0);
    std::mt19937_64 a(16), b(16);
    randomise(les, c.nx, c.ny, a);
    randomise(plain, c.nx, c.ny, b);
    for (int k = 0; k < 10; ++k) les.step(), plain.step();
    double diff = 0;
    for (int y = 0; y < c.ny; ++y)
      for (int x = 0; x < c.nx; ++x) diff = std::max(diff, std::abs(les.population(x, y, 5) - plain.population(x, y, 5)));
    CHECK(diff > 1e-6);
  }
  SECTION("Zou-He west/east with periodic south/north, float storage: to float round-off") {
    LatticeConfig c = config(26, 14, 0.7);
    c.sides[0].type = c.sides[1].type = SideType::pressure;
    c.sides[0].density = 1.005;
    c.sides[1].density = 1.0;
    c.sides[2].type = c.sides[3].type = SideType::periodic;
    CHECK(compare_with_reference<float>(c, 30, 14) < 2e-6);
  }
}

TEST_CASE("nodes that turn fluid are refilled at their neighbours' density and at rest", "[unit][lbm]") {
  LatticeConfig c = config(12, 12, 0.8);
  for (auto& s : c.sides) s.type = SideType::periodic;
  Lattice<double> lat(c);
  lat.set_solid(5, 5, true);
  lat.initialise(1.02, 0.0, 0.0);
  lat.step();
  lat.set_solid(5, 5, false);
  lat.update_topology();
  const Moments m = lat.moments(5, 5);
  CHECK(m.rho == Approx(1.02).epsilon(1e-12));
  CHECK(std::abs(m.ux) < 1e-15);
  CHECK(lat.fluid_nodes() == 144);
  for (int s = 0; s < 10; ++s) lat.step();
  CHECK(lat.total_mass() == Approx(144 * 1.02).epsilon(1e-12));
}

TEST_CASE("an unstable run stops at the step it goes wrong and says where", "[unit][lbm]") {
  LatticeConfig c = config(16, 16, 0.51);
  for (auto& s : c.sides) s.type = SideType::periodic;
  c.force_x = 2e-3;  // accelerates the fluid by 0.002 per step: |u| passes the limit 0.4 at step 200
  Lattice<float> lat(c);
  lat.initialise(1.0, 0.0, 0.0);
  try {
    for (int s = 0; s < 1000; ++s) lat.step();
    FAIL("the run did not stop");
  } catch (const suffosion::InstabilityError& e) {
    CHECK(e.step() >= 190);
    CHECK(e.step() <= 200);
    CHECK_THAT(e.what(), Catch::Contains("lattice node") && Catch::Contains("exceeded the hard limit"));
    CHECK_THAT(e.fix(), Catch::Contains("lattice speed"));
  }
}

TEST_CASE("adjacent pressure sides, bad rates and a lattice too wide for the links are refused", "[unit][lbm]") {
  LatticeConfig c = config(8, 8, 0.8);
  c.sides[0].type = SideType::pressure;
  c.sides[3].type = SideType::pressure;
  CHECK_THROWS_AS(Lattice<double>(c), suffosion::SceneError);
  LatticeConfig bad = config(8, 8, 0.8);
  bad.omega_plus = 2.0;  // tau = 1/2
  CHECK_THROWS_AS(Lattice<double>(bad), suffosion::UnitsError);
  CHECK_THROWS_AS(Lattice<double>(config(65536, 1, 0.8)), suffosion::SceneError);  // refused before allocating
  CHECK_NOTHROW(Lattice<float>(config(65535, 1, 0.8)));
}

TEST_CASE("rebuilding only the changed neighbourhoods of rows gives the links of a full rebuild", "[unit][lbm]") {
  // Lattice a starts from a random mask and then has nodes turned solid, scattered along every row (up to
  // seven changes a row, and a pair two columns apart); lattice b
  // is built with the final mask from the start. With a's populations copied into b (a round trip through
  // the shifted storage: 1e-16), both must evolve alike: a's partially rebuilt rows hold the links and
  // pressure nodes of b's full build (rebuilding only the first interval of each row fails the link count).
  LatticeConfig c = config(80, 26, 0.6);
  c.sides[3].type = SideType::pressure;
  c.sides[3].density = 1.01;
  c.sides[2].type = SideType::pressure;
  c.sides[2].density = 1.0;
  std::mt19937_64 rng(21);
  std::bernoulli_distribution solid(0.2);
  std::vector<char> mask(std::size_t(c.nx * c.ny)), extra(std::size_t(c.nx * c.ny), 0);
  for (auto& m : mask) m = solid(rng);
  for (int y = 0; y < c.ny; ++y) {
    const int changes = 1 + y % 7;
    for (int k = 0; k < changes; ++k) extra[std::size_t(y * c.nx + (3 + 11 * k + y) % c.nx)] = 1;
    extra[std::size_t(y * c.nx + 40)] = extra[std::size_t(y * c.nx + 42)] = 1;
  }
  Lattice<double> a(c), b(c);
  for (int y = 0; y < c.ny; ++y)
    for (int x = 0; x < c.nx; ++x) {
      const std::size_t k = std::size_t(y * c.nx + x);
      if (mask[k]) a.set_solid(x, y, true);
      if (mask[k] || extra[k]) b.set_solid(x, y, true);
    }
  a.initialise(1.0, 0.0, 0.0);
  b.initialise(1.0, 0.0, 0.0);
  std::mt19937_64 noise(22);
  randomise(a, c.nx, c.ny, noise);
  for (int s = 0; s < 3; ++s) a.step(), b.step();
  for (int y = 0; y < c.ny; ++y)
    for (int x = 0; x < c.nx; ++x)
      if (extra[std::size_t(y * c.nx + x)] && !a.is_solid(x, y)) a.set_solid(x, y, true);
  a.update_topology();
  REQUIRE(a.boundary_links() == b.boundary_links());
  for (int y = 0; y < c.ny; ++y)
    for (int x = 0; x < c.nx; ++x)
      if (!b.is_solid(x, y))
        for (int i = 0; i < 9; ++i) b.set_population(x, y, i, a.population(x, y, i));
  for (int s = 0; s < 6; ++s) a.step(), b.step();
  const double worst = max_difference(a, b, c.nx, c.ny);  // a and b have the same mask now
  INFO("worst difference " << worst);
  CHECK(worst < 1e-14);
}

TEST_CASE("a partial topology update sets the moving links it adds as a full one does", "[unit][lbm]") {
  // A moving disk's mask shifts by a node, its owner's number changes on part of it, and nodes turn fluid
  // (refilled) and solid. Lattice a updates its topology partially: only the links new or changed since its
  // last sweep are set. Lattice b is a's state before the update, read back from a checkpoint, which
  // rebuilds and sets every link. The body records stay as the last sweep saw them, so both must give
  // the same populations (up to the rounding of the two code paths; with the new moving links left unset
  // they differed by 0.009).
  LatticeConfig c;
  c.nx = c.ny = 40;
  c.omega_plus = c.omega_minus = 1.2;
  for (auto& side : c.sides) side.type = SideType::periodic;
  const Body disk{18.3, 19.6, 0.01, -0.004, 0.002, 0.0}, other{30.0, 8.0, 0.0, 0.003, 0.0, 0.0};
  auto inside = [](double cx, double cy, int x, int y) { return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= 20.0; };
  Lattice<double> a(c);
  for (int y = 0; y < c.ny; ++y)
    for (int x = 0; x < c.nx; ++x)
      if (inside(disk.x, disk.y, x, y)) a.set_solid(x, y, true), a.set_owner(x, y, 0);
  a.bodies() = {disk, other};
  a.initialise(1.0, 0.0, 0.0);
  for (int s = 0; s < 5; ++s) a.step();
  for (int y = 0; y < c.ny; ++y)
    for (int x = 0; x < c.nx; ++x) {
      const bool was = inside(disk.x, disk.y, x, y), now = inside(disk.x + 1.0, disk.y, x, y);
      if (was && !now) a.set_solid(x, y, false);
      if (now && !was) a.set_solid(x, y, true);
      if (now) a.set_owner(x, y, y < 20 ? 0 : 1);  // the upper half passes to the other body
    }
  const std::string file = (std::filesystem::temp_directory_path() / "suffosion_test_partial_topology.bin").string();
  suffosion::CheckpointWriter w;
  a.save(w);
  w.save(file);
  a.update_topology();
  Lattice<double> b(c);
  suffosion::CheckpointReader r(file);
  b.load(r);
  std::filesystem::remove(file);
  REQUIRE(a.boundary_links() == b.boundary_links());
  CHECK(max_difference(a, b, c.nx, c.ny) < 1e-15);
  for (int s = 0; s < 4; ++s) a.step(), b.step();
  CHECK(max_difference(a, b, c.nx, c.ny) < 1e-14);
}

TEST_CASE("a side density set between steps acts in the next sweep, whatever the mask did", "[unit][lbm]") {
  // Lattice a holds 1.01 at the top from its start; lattice b starts at 1.0 and is set to 1.01 before its
  // first step, with no change of mask (nothing else sets the pressure nodes again). Both must step alike
  // to the bit. (in earlier versions the new density reached b's Zou-He nodes only after its first sweep.)
  LatticeConfig c = config(40, 20, 0.6);
  c.sides[3].type = SideType::pressure;
  c.sides[2].type = SideType::pressure;
  c.sides[2].density = 1.0;
  LatticeConfig held = c, ramped = c;
  held.sides[3].density = 1.01;
  ramped.sides[3].density = 1.0;
  Lattice<double> a(held), b(ramped);
  for (Lattice<double>* l : {&a, &b}) {
    for (int x = 5; x < 35; x += 6) l->set_solid(x, 10, true);
    l->initialise(1.0, 0.0, 0.0);
  }
  b.set_side_density(Side::north, 1.01);
  for (int s = 0; s < 5; ++s) a.step(), b.step();
  CHECK(max_difference(a, b, c.nx, c.ny) == 0.0);
  CHECK(std::abs(a.moments(20, 19).rho - 1.0) > 1e-3);  // the pressure has reached the nodes below the side
}
