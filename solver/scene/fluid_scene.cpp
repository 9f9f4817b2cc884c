#include "solver/scene/fluid_scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "solver/core/error.hpp"
#include "solver/scene/toml_reader.hpp"

namespace suffosion::scene {

namespace {

constexpr const char* side_names[4] = {"west", "east", "south", "north"};

SideSpec read_side(TableReader t) {
  SideSpec s;
  const std::string type = t.text("type", "wall", {"wall", "pressure", "periodic"});
  s.type = type == "pressure" ? lbm::SideType::pressure
                              : (type == "periodic" ? lbm::SideType::periodic : lbm::SideType::wall);
  if (s.type == lbm::SideType::pressure) s.pressure_si = t.number("pressure", 0.0, -1e7, 1e7);
  if (s.type == lbm::SideType::wall) s.velocity_si = t.pair("velocity", {0.0, 0.0});
  t.finish();
  return s;
}

std::array<double, 2> read_point(TableReader& t, const std::string& key) {
  if (!t.has(key))
    throw SceneError(t.path() + "." + key, "required point is missing", "add " + key + " = [x, y] in metres");
  return t.pair(key, {0, 0});
}

void check_box(const std::string& path, const std::array<double, 2>& lo, const std::array<double, 2>& hi) {
  if (!(hi[0] > lo[0] && hi[1] > lo[1]))
    throw SceneError(path, "max must exceed min in x and y", "swap or correct the corners of " + path);
}

}  // namespace

double FluidScene::pressure_scale_si() const {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (const auto& s : sides)
    if (s.type == lbm::SideType::pressure) {
      lo = any ? std::min(lo, s.pressure_si) : s.pressure_si;
      hi = any ? std::max(hi, s.pressure_si) : s.pressure_si;
      any = true;
    }
  return hi - lo;
}

FluidScene read_fluid_scene(const std::string& toml_text, const std::string& source_name, const Settings& settings) {
  Document doc = Document::from_text(toml_text, source_name, settings);
  TableReader root = doc.root();
  FluidScene s;
  s.source = source_name;

  TableReader head = root.table("scene");
  s.name = head.folder_name("name", "fluid");
  head.text("kind", "fluid", {"fluid"});
  head.finish();

  TableReader domain = root.table("domain");
  s.length_si = domain.number("length", 1e-4, 100.0);
  s.height_si = domain.number("height", 1e-4, 100.0);
  domain.finish();

  TableReader lat = root.table("lattice");
  s.units.grain_diameter_si = lat.number("grain_diameter", 3e-3, 1e-7, 10.0);
  s.units.nodes_per_diameter = lat.number("nodes_per_diameter", 10.0, 1.0, 1000.0);
  s.units.lattice_speed_si = lat.number("lattice_speed", 10.0, 1e-6, 1e6);
  s.units.magic = lat.number("magic", 3.0 / 16.0, 1e-4, 10.0);
  s.precision = lat.text("precision", "double", {"double", "float"});
  s.raise_speed = lat.boolean("raise_speed", false);
  s.smagorinsky = lat.number("smagorinsky", 0.0, 0.0, 1.0);
  s.limits.max_lattice_velocity = lat.number("max_lattice_velocity", 0.1, 1e-4, 0.5);
  s.limits.max_compressibility = lat.number("max_compressibility", 0.05, 1e-4, 1.0);
  lat.finish();

  TableReader fluid = root.table("fluid");
  s.units.viscosity_si = fluid.number("viscosity", 4e-5, 1e-9, 1.0);
  s.units.fluid_density_si = fluid.number("density", 1000.0, 1e-3, 1e5);
  s.units.velocity_scale_si = fluid.number("velocity_scale", 0.1, 0.0, 1e4);
  s.acceleration_si = fluid.pair("acceleration", {0.0, 0.0});
  fluid.finish();

  TableReader bnd = root.table("boundary");
  for (int k = 0; k < 4; ++k) s.sides[std::size_t(k)] = read_side(bnd.table(side_names[k]));
  for (std::size_t a = 0; a < 2; ++a) {  // west-east, south-north: a periodic side wraps onto its opposite
    const bool first = s.sides[2 * a].type == lbm::SideType::periodic, second = s.sides[2 * a + 1].type == lbm::SideType::periodic;
    if (first != second)
      throw SceneError(source_name + ": boundary." + side_names[first ? 2 * a : 2 * a + 1] + ".type",
                       std::string("a periodic side wraps onto the opposite one, which is not periodic (boundary.") +
                           side_names[first ? 2 * a + 1 : 2 * a] + ")",
                       std::string("make both boundary.") + side_names[2 * a] + " and boundary." + side_names[2 * a + 1] +
                           " periodic, or neither");
  }
  bnd.finish();
  s.units.pressure_scale_si = s.pressure_scale_si();

  for (TableReader& o : root.array_of_tables("obstacle")) {
    const std::string type = o.text("type", "box", {"box", "disk", "disk_layer"});
    if (type == "box") {
      BoxObstacle b{read_point(o, "min"), read_point(o, "max")};
      check_box(o.path(), b.min, b.max);
      s.boxes.push_back(b);
    } else if (type == "disk") {
      s.disks.push_back({read_point(o, "centre"), o.number("radius", 1e-8, 100.0)});
    } else {
      DiskLayer l;
      l.min = read_point(o, "min");
      l.max = read_point(o, "max");
      check_box(o.path(), l.min, l.max);
      l.area_fraction = o.number("area_fraction", 0.5, 0.0, 0.55);
      l.hydraulic_ratio = o.number("hydraulic_ratio", 0.8, 0.05, 1.0);
      l.radius_spread = o.number("radius_spread", 0.2, 0.0, 0.5);
      l.seed = std::uint64_t(o.integer("seed", 1, 0, INT64_MAX));
      s.layers.push_back(l);
    }
    o.finish();
  }

  TableReader run = root.table("run");
  s.duration_si = run.number("duration", 1e-9, 1e6);
  run.finish();

  TableReader out = root.table("output");
  s.output_interval_si = out.number("interval", 0.0, 0.0, 1e6);
  s.write_vtk = out.boolean("vtk", true);
  s.write_png = out.boolean("png", true);
  s.probes = out.pairs("probes");
  out.finish();
  root.finish();

  for (std::size_t k = 0; k < s.probes.size(); ++k) {
    const auto& p = s.probes[k];
    if (p[0] < 0 || p[0] > s.length_si || p[1] < 0 || p[1] > s.height_si)
      throw SceneError(source_name + ": output.probes[" + std::to_string(k) + "]", "probe lies outside the domain",
                       "give x in [0, domain.length] and y in [0, domain.height]");
  }
  return s;
}

FluidScene read_fluid_scene_file(const std::string& path) {
  return read_fluid_scene(read_text_file(path, "scene file"), path);
}

units::UnitSystem resolve_units(FluidScene& scene, std::string& note) {
  scene.units.pressure_scale_si = scene.pressure_scale_si();  // from the sides as they are now
  units::UnitKeys keys;
  keys.velocity_scale = "fluid.velocity_scale";
  keys.pressure_scale = "boundary.*.pressure";
  units::UnitSystem u(scene.units, keys);
  note.clear();
  if (scene.raise_speed) {
    u = u.with_raised_speed(scene.limits, note);
    scene.units = u.inputs();
  }
  u.check(scene.limits);
  return u;
}

namespace {

// Reproducible uniform numbers in [0, 1): 53 bits of mt19937_64 (its sequence is fixed by the standard,
// unlike std::uniform_real_distribution's).
struct Uniform {
  std::mt19937_64 engine;
  explicit Uniform(std::uint64_t seed) : engine(seed) {}
  double operator()() { return double(engine() >> 11) * 0x1.0p-53; }
};

void place_layer(const DiskLayer& l, double r_mean, std::vector<DiskObstacle>& out) {
  // Random sequential addition of full-size disks (no overlap), stopped at the target area fraction or
  // after many consecutive misses; each is then drawn at hydraulic_ratio of its radius.
  Uniform rnd(l.seed);
  const double w = l.max[0] - l.min[0], h = l.max[1] - l.min[1];
  const double r_max = r_mean * (1 + l.radius_spread);
  const double cell = 2 * r_max;
  const int gx = std::max(1, int(w / cell) + 1), gy = std::max(1, int(h / cell) + 1);
  std::vector<std::vector<std::array<double, 3>>> grid(std::size_t(gx) * std::size_t(gy));
  double area = 0.0;
  const double target = l.area_fraction * w * h;
  int misses = 0;
  while (area < target && misses < 20000) {
    const double r = r_mean * (1 + l.radius_spread * (2 * rnd() - 1));
    if (w < 2 * r || h < 2 * r) break;
    const double x = l.min[0] + r + (w - 2 * r) * rnd(), y = l.min[1] + r + (h - 2 * r) * rnd();
    const int ix = std::min(gx - 1, int((x - l.min[0]) / cell)), iy = std::min(gy - 1, int((y - l.min[1]) / cell));
    bool overlap = false;
    for (int jy = std::max(0, iy - 1); jy <= std::min(gy - 1, iy + 1) && !overlap; ++jy)
      for (int jx = std::max(0, ix - 1); jx <= std::min(gx - 1, ix + 1) && !overlap; ++jx)
        for (const auto& d : grid[std::size_t(jy) * std::size_t(gx) + std::size_t(jx)])
          if ((d[0] - x) * (d[0] - x) + (d[1] - y) * (d[1] - y) < (d[2] + r) * (d[2] + r)) {
            overlap = true;
            break;
          }
    if (overlap) {
      ++misses;
      continue;
    }
    misses = 0;
    grid[std::size_t(iy) * std::size_t(gx) + std::size_t(ix)].push_back({x, y, r});
    area += M_PI * r * r;
    out.push_back({{x, y}, r * l.hydraulic_ratio});
  }
}

}  // namespace

SceneGrid rasterise(const FluidScene& scene, const units::UnitSystem& u) {
  SceneGrid g;
  g.dx_si = u.dx_si();
  g.nx = int(std::lround(scene.length_si / g.dx_si));
  g.ny = int(std::lround(scene.height_si / g.dx_si));
  if (g.nx < 2 || g.ny < 2)
    throw SceneError(scene.source + ": domain", "the domain is less than 2 lattice nodes across at dx = " +
                                                    std::to_string(g.dx_si) + " m",
                     "enlarge the domain or raise lattice.nodes_per_diameter");
  if (double(g.nx) * double(g.ny) > 2.0e8)
    throw SceneError(scene.source + ": lattice.nodes_per_diameter",
                     "the lattice would have " + std::to_string(double(g.nx) * double(g.ny)) + " nodes (limit 2e8)",
                     "lower lattice.nodes_per_diameter or the domain size");
  g.solid.assign(std::size_t(g.nx) * std::size_t(g.ny), 0);
  g.placed_disks = scene.disks;
  for (const auto& l : scene.layers) place_layer(l, 0.5 * scene.units.grain_diameter_si, g.placed_disks);
  const double dx = g.dx_si;
  auto mark = [&](int x, int y) { g.solid[std::size_t(y) * std::size_t(g.nx) + std::size_t(x)] = 1; };
  for (const auto& b : scene.boxes)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const double px = (x + 0.5) * dx, py = (y + 0.5) * dx;
        if (px >= b.min[0] && px <= b.max[0] && py >= b.min[1] && py <= b.max[1]) mark(x, y);
      }
  for (const auto& d : g.placed_disks) {
    const int x0 = std::max(0, int((d.centre[0] - d.radius_si) / dx) - 1);
    const int x1 = std::min(g.nx - 1, int((d.centre[0] + d.radius_si) / dx) + 1);
    const int y0 = std::max(0, int((d.centre[1] - d.radius_si) / dx) - 1);
    const int y1 = std::min(g.ny - 1, int((d.centre[1] + d.radius_si) / dx) + 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double ddx = (x + 0.5) * dx - d.centre[0], ddy = (y + 0.5) * dx - d.centre[1];
        if (ddx * ddx + ddy * ddy <= d.radius_si * d.radius_si) mark(x, y);
      }
  }
  return g;
}

lbm::LatticeConfig lattice_config(const FluidScene& scene, const units::UnitSystem& u, int nx, int ny) {
  lbm::LatticeConfig c;
  c.nx = nx;
  c.ny = ny;
  c.omega_plus = u.omega_plus();
  c.omega_minus = u.omega_minus();
  c.smagorinsky = scene.smagorinsky;
  c.force_x = u.acceleration_to_lattice(scene.acceleration_si[0]);
  c.force_y = u.acceleration_to_lattice(scene.acceleration_si[1]);
  for (std::size_t k = 0; k < 4; ++k) {
    const SideSpec& s = scene.sides[k];
    c.sides[k].type = s.type;
    c.sides[k].density = 1.0 + u.pressure_to_density(s.pressure_si);
    c.sides[k].wall_ux = u.velocity_to_lattice(s.velocity_si[0]);
    c.sides[k].wall_uy = u.velocity_to_lattice(s.velocity_si[1]);
  }
  return c;
}

std::string FluidScene::resolved_toml() const {
  toml::table t;
  t.insert("scene", toml::table{{"name", name}, {"kind", "fluid"}});
  t.insert("domain", toml::table{{"length", length_si}, {"height", height_si}});
  t.insert("lattice", toml::table{{"grain_diameter", units.grain_diameter_si},
                                  {"nodes_per_diameter", units.nodes_per_diameter},
                                  {"lattice_speed", units.lattice_speed_si},
                                  {"magic", units.magic},
                                  {"precision", precision},
                                  {"raise_speed", raise_speed}, {"smagorinsky", smagorinsky},
                                  {"max_lattice_velocity", limits.max_lattice_velocity},
                                  {"max_compressibility", limits.max_compressibility}});
  t.insert("fluid", toml::table{{"viscosity", units.viscosity_si},
                                {"density", units.fluid_density_si},
                                {"velocity_scale", units.velocity_scale_si},
                                {"acceleration", toml::array{acceleration_si[0], acceleration_si[1]}}});
  toml::table bnd;
  for (std::size_t k = 0; k < 4; ++k) {
    const SideSpec& sd = sides[k];
    toml::table side;
    if (sd.type == lbm::SideType::pressure) {
      side.insert("type", "pressure");
      side.insert("pressure", sd.pressure_si);
    } else if (sd.type == lbm::SideType::periodic) {
      side.insert("type", "periodic");
    } else {
      side.insert("type", "wall");
      side.insert("velocity", toml::array{sd.velocity_si[0], sd.velocity_si[1]});
    }
    bnd.insert(side_names[k], side);
  }
  t.insert("boundary", bnd);
  toml::array obstacles;
  for (const auto& b : boxes)
    obstacles.push_back(toml::table{{"type", "box"}, {"min", toml::array{b.min[0], b.min[1]}},
                                    {"max", toml::array{b.max[0], b.max[1]}}});
  for (const auto& d : disks)
    obstacles.push_back(toml::table{{"type", "disk"}, {"centre", toml::array{d.centre[0], d.centre[1]}},
                                    {"radius", d.radius_si}});
  for (const auto& l : layers)
    obstacles.push_back(toml::table{{"type", "disk_layer"},
                                    {"min", toml::array{l.min[0], l.min[1]}},
                                    {"max", toml::array{l.max[0], l.max[1]}},
                                    {"area_fraction", l.area_fraction},
                                    {"hydraulic_ratio", l.hydraulic_ratio},
                                    {"radius_spread", l.radius_spread},
                                    {"seed", std::int64_t(l.seed)}});
  if (!obstacles.empty()) t.insert("obstacle", obstacles);
  t.insert("run", toml::table{{"duration", duration_si}});
  toml::array probe_list;
  for (const auto& p : probes) probe_list.push_back(toml::array{p[0], p[1]});
  t.insert("output", toml::table{{"interval", output_interval_si}, {"vtk", write_vtk}, {"png", write_png},
                                 {"probes", probe_list}});
  std::ostringstream s;
  s << "# Resolved scene: every value used by the run, defaults filled in (suffosion)\n" << t << "\n";
  return s.str();
}

}  // namespace suffosion::scene
