#include "solver/scene/packing.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "solver/core/error.hpp"
#include "solver/core/timer.hpp"

namespace suffosion::scene {

dem::DemConfig cover_soil_laws(double time_step, double bond_strength, double mean_radius) {
  dem::DemConfig c;
  c.contact.kn = 4e6;
  c.contact.kt = 1e6;
  c.contact.zeta_n = dem::damping_ratio_from_restitution(0.3);
  c.contact.mu = 0.5;
  c.bond.kn = 4e6;
  c.bond.kt = 1e6;
  c.bond.strength = bond_strength;
  c.bond.moment_arm = mean_radius;
  c.time_step = time_step;
  return c;
}

std::vector<dem::Wall> box_walls(double length, double height) {
  std::vector<dem::Wall> w(3);
  w[0] = {0.0, 0.0, length, 0.0};
  w[1] = {0.0, 0.0, 0.0, height};
  w[2] = {length, 0.0, length, height};
  return w;
}

dem::DemSystem make_packing(const PackingSpec& spec, PackingReport* report) {
  Stopwatch clock;
  if (!(spec.length > 0 && spec.height > 0 && spec.mean_radius > 0))
    throw SceneError("sample", "length, height and grain radius must be positive", "check the sample table");
  const double r_max = spec.mean_radius * (1 + spec.radius_spread);
  if (spec.length < 2 * r_max || spec.height < 2 * r_max)
    throw SceneError("sample", "the box is narrower or lower than one grain", "enlarge the sample or use smaller grains");
  // Number of grains for the height H at a settled solid fraction near 0.82, plus 10 % to trim.
  const double mean_area = M_PI * spec.mean_radius * spec.mean_radius * (1 + spec.radius_spread * spec.radius_spread / 3);
  const auto count = std::size_t(std::ceil(1.1 * 0.82 * spec.length * spec.height / mean_area));
  if (count > 2000000)
    throw SceneError("sample", std::to_string(count) + " grains would be needed", "use larger grains or a smaller sample");

  // Start on a loose square grid of spacing 2.2 r_max, with jitter and random radii (seeded).
  std::mt19937_64 engine(spec.seed);
  auto uniform = [&] { return double(engine() >> 11) * 0x1.0p-53; };
  const double spacing = 2.2 * r_max;
  const auto per_row = std::max<std::size_t>(1, std::size_t((spec.length - 2 * r_max) / spacing) + 1);
  dem::Grains g;
  for (std::size_t k = 0; k < count; ++k) {
    const double r = spec.mean_radius * (1 + spec.radius_spread * (2 * uniform() - 1));
    const double jitter = 0.05 * r_max * (2 * uniform() - 1);
    const double x = r_max + double(k % per_row) * spacing + jitter;
    const double y = r_max + double(k / per_row) * spacing;
    g.add(std::min(x, spec.length - r_max), y, r, spec.dem.solid_density);
  }
  const double top = r_max + double(count / per_row + 1) * spacing;
  dem::DemConfig cfg = spec.dem;
  cfg.fluid_density = 0.0;
  cfg.contact.mu = spec.deposition_friction;
  dem::DemSystem sys(std::move(g), box_walls(spec.length, top + spacing), cfg);

  const double g_abs = std::hypot(cfg.gravity[0], cfg.gravity[1]);
  const double m_mean = spec.dem.solid_density * mean_area;
  const double rest = spec.rest_energy * double(count) * m_mean * g_abs * spec.mean_radius;
  const auto check = std::max<std::int64_t>(1, std::int64_t(0.005 / cfg.time_step));  // every 5 ms
  const auto max_steps = std::int64_t(spec.max_time / cfg.time_step);
  double ke = 0.0;
  while (true) {
    sys.run(check);
    ke = sys.kinetic_energy();
    if (sys.time() > 0.05 && ke < rest) break;
    if (sys.steps() >= max_steps)
      throw SceneError("sample.max_time",
                       "the deposited grains did not come to rest in " + std::to_string(spec.max_time) +
                           " s (kinetic energy " + std::to_string(ke) + " J/m, criterion " + std::to_string(rest) + ")",
                       "raise sample.max_time or the contact damping (lower restitution)");
  }
  const double settle_time = sys.time();
  const std::int64_t settle_steps = sys.steps();
  // Trim to H: keep the grains whose centre lies below H.
  std::vector<std::uint8_t> keep(sys.grains().size());
  for (std::size_t k = 0; k < keep.size(); ++k) keep[k] = sys.grains().y[k] <= spec.height;
  sys.remove_grains(keep);
  for (auto& v : sys.grains().vx) v = 0.0;
  for (auto& v : sys.grains().vy) v = 0.0;
  for (auto& v : sys.grains().omega) v = 0.0;
  // The working system: the user's laws (friction included), the box walls cut to H.
  dem::Grains settled = sys.grains();
  dem::DemSystem out(std::move(settled), box_walls(spec.length, spec.height), spec.dem);
  std::size_t bonds = spec.bond ? out.bond_contacts(spec.bond_gap) : 0;
  if (report) {
    double area = 0.0;
    for (double r : out.grains().r) area += M_PI * r * r;
    report->grains = out.grains().size();
    report->bonds = bonds;
    report->solid_fraction = area / (spec.length * spec.height);
    report->settle_time = settle_time;
    report->steps = settle_steps;
    report->wall_s = clock.seconds();
  }
  return out;
}

}  // namespace suffosion::scene
