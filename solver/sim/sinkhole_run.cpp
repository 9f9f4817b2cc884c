#include "sim/sinkhole_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "dem/stress.hpp"
#include "io/grain_output.hpp"
#include "io/png_writer.hpp"
#include "io/vtk_writer.hpp"
#include "scene/packing.hpp"

namespace suffosion::sim {

namespace fs = std::filesystem;

namespace {

std::string numbered(const char* stem, int frame, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%06d.%s", stem, frame, ext);
  return buf;
}

}  // namespace

SinkholeRunResult run_sinkhole_scene(scene::SinkholeScene sc, const SinkholeRunOptions& opt, std::ostream& log) {
  SinkholeRunResult result;
  // Units, with the limits of issue 2, from the scene as it is now (its fields may have been edited since
  // it was read).
  sc.units.pressure_scale_si = std::abs(sc.inlet_pressure - sc.outlet_pressure);
  sc.units.grain_diameter_si = 2.0 * sc.mean_radius;
  units::UnitKeys keys;
  keys.speed = "lattice.lattice_speed";
  keys.velocity_scale = "fluid.velocity_scale";
  keys.pressure_scale = "fluid.inlet_pressure";
  units::UnitSystem u(sc.units, keys);
  if (sc.raise_speed) {
    std::string note;
    u = u.with_raised_speed(sc.limits, note);
    sc.units = u.inputs();
    if (!note.empty()) log << "note: " << note << "\n";
  }
  u.check(sc.limits);
  for (const auto& w : u.warnings(sc.limits)) log << "warning: " << w << "\n";
  const double dx = u.dx_si(), dt = u.dt_si();
  result.bond_strength = sc.bond_strength();

  // The grains' laws; the DEM step is the LBM step over the sub-steps, and must pass the DEM's check.
  dem::DemConfig dc;
  dc.contact.kn = sc.normal_stiffness;
  dc.contact.kt = sc.stiffness_ratio * sc.normal_stiffness;
  dc.contact.zeta_n = dem::damping_ratio_from_restitution(sc.restitution);
  dc.contact.mu = sc.friction;
  dc.bond.kn = sc.normal_stiffness;
  dc.bond.kt = dc.contact.kt;
  dc.bond.strength = result.bond_strength;
  dc.bond.moment_arm = sc.moment_arm > 0 ? sc.moment_arm : sc.mean_radius;
  dc.bond.damage_rate = sc.damage_rate;
  dc.bond.damage_threshold = sc.damage_threshold;
  dc.bond.damage_exponent = sc.damage_exponent;
  dc.solid_density = sc.solid_density;
  dc.time_step = dt / sc.dem_substeps;
  {
    const double r_min = sc.mean_radius * (1 - sc.radius_spread);
    const double m_min = sc.solid_density * M_PI * r_min * r_min;
    const double dt_max = dc.safety * 2.0 * std::sqrt(m_min / sc.normal_stiffness);
    if (dc.time_step > dt_max)
      throw SceneError(sc.source + ": dem.substeps",
                       "the DEM step dt/substeps = " + std::to_string(dc.time_step) + " s exceeds the largest stable " +
                           std::to_string(dt_max) + " s for the lightest grain",
                       "raise dem.substeps to at least " + std::to_string(int(std::ceil(dt / dt_max))) +
                           " or lower dem.normal_stiffness");
  }
  fs::create_directories(opt.out_dir);
  auto path = [&](const std::string& f) { return (fs::path(opt.out_dir) / f).string(); };
  io::write_file_atomic(path("scene.resolved.toml"), sc.resolved_toml());
  io::write_file_atomic(path("units.txt"), u.report(sc.limits));

  // The sample: deposited dry, trimmed to H, bonded, then placed on the floor and immersed.
  scene::PackingSpec ps;
  ps.length = sc.length;
  ps.height = sc.height;
  ps.mean_radius = sc.mean_radius;
  ps.radius_spread = sc.radius_spread;
  ps.seed = sc.seed;
  ps.dem = dc;
  ps.bond = false;
  scene::PackingReport pr;
  dem::Grains grains = scene::make_packing(ps, &pr).grains();
  const double floor_y = sc.conduit_height + sc.wall_thickness, top = sc.total_height();
  for (double& y : grains.y) y += floor_y;
  const double left = 0.5 * (sc.length - sc.orifice), right = 0.5 * (sc.length + sc.orifice);
  std::vector<dem::Wall> walls = {{0.0, floor_y, left, floor_y},          {right, floor_y, sc.length, floor_y},
                                  {left, sc.conduit_height, left, floor_y}, {right, sc.conduit_height, right, floor_y},
                                  {0.0, 0.0, 0.0, top},                   {sc.length, 0.0, sc.length, top}};
  dc.fluid_density = sc.units.fluid_density_si;
  dem::DemSystem dem(std::move(grains), walls, dc);
  result.bonds_initial = dem.bond_contacts(ps.bond_gap);
  result.grains_initial = dem.grains().size();
  log << "sample: " << pr.grains << " grains (solid fraction " << pr.solid_fraction << "), " << result.bonds_initial
      << " bonds, C = " << result.bond_strength << " N/m (Coh = " << sc.cohesion_number << ")\n";

  // The fluid: inlet at the top, outlet at the conduit's bottom, side walls; the floor with its orifice.
  lbm::LatticeConfig lc;
  lc.nx = int(std::lround(sc.length / dx));
  lc.ny = int(std::lround(top / dx));
  lc.omega_plus = u.omega_plus();
  lc.omega_minus = u.omega_minus();
  lc.sides[3].type = lbm::SideType::pressure;
  // The inlet pressure rises linearly from the outlet's over ramp_time: a step would send a pressure
  // front of the full load through the cover at the speed of sound.
  auto inlet_density = [&](double t) {
    const double ramp = sc.ramp_time > 0 ? std::min(1.0, t / sc.ramp_time) : 1.0;
    return 1.0 + u.pressure_to_density(sc.outlet_pressure + ramp * (sc.inlet_pressure - sc.outlet_pressure));
  };
  lc.sides[3].density = inlet_density(0.0);
  lc.sides[2].type = lbm::SideType::pressure;
  lc.sides[2].density = 1.0 + u.pressure_to_density(sc.outlet_pressure);
  lbm::Lattice<double> lattice(lc);
  int orifice_row = -1;
  for (int y = 0; y < lc.ny; ++y) {
    const double py = (y + 0.5) * dx;
    if (py < sc.conduit_height || py > floor_y) continue;
    if (orifice_row < 0) orifice_row = y;
    for (int x = 0; x < lc.nx; ++x) {
      const double px = (x + 0.5) * dx;
      if (px < left || px > right) lattice.set_solid(x, y, true);
    }
  }
  lattice.initialise(1.0, 0.0, 0.0);
  coupling::CouplingConfig cc;
  cc.dx_si = dx;
  cc.dt_si = dt;
  cc.fluid_density_si = sc.units.fluid_density_si;
  cc.origin_x_si = cc.origin_y_si = 0.5 * dx;
  cc.hydraulic_ratio = sc.hydraulic_ratio;
  cc.dem_substeps = sc.dem_substeps;
  cc.force_relaxation = sc.force_relaxation;
  coupling::Coupler<double> coupler(lattice, dem, cc);
  log << "lattice " << lc.nx << " x " << lc.ny << " nodes, dt = " << dt << " s, " << sc.dem_substeps
      << " DEM steps per LBM step\n";

  // Observables.
  auto surface = [&] {  // top of the grains over the orifice zone, above the floor
    double s = 0.0;
    const dem::Grains& g = dem.grains();
    for (std::size_t k = 0; k < g.size(); ++k)
      if (g.x[k] > left && g.x[k] < right && g.y[k] > floor_y) s = std::max(s, g.y[k] + g.r[k] - floor_y);
    return s;
  };
  auto front = [&] {  // highest broken bond over the orifice zone, above the floor
    double h = 0.0;
    const dem::Grains& g = dem.grains();
    const dem::Bonds& b = dem.bonds();
    for (std::size_t q = 0; q < b.size(); ++q) {
      if (!b.broken[q]) continue;
      const auto i = std::size_t(b.i[q]), j = std::size_t(b.j[q]);
      const double mx = 0.5 * (g.x[i] + g.x[j]), my = 0.5 * (g.y[i] + g.y[j]);
      if (mx > left && mx < right) h = std::max(h, my - floor_y);
    }
    return h;
  };
  auto orifice_flux = [&] {  // m^2/s per m, downwards positive
    double q = 0.0;
    for (int x = 0; x < lc.nx; ++x)
      if (!lattice.is_solid(x, orifice_row)) q -= lattice.moments(x, orifice_row).uy;
    return q * u.inputs().lattice_speed_si * dx;
  };
  std::ofstream series(path("timeseries.csv"));
  series << "time_s,eroded_mass_kg_m,broken_bonds,surface_level_m,damage_front_m,orifice_flux_m2_s,"
            "grain_kinetic_energy_j_m,grains,wall_s\n";
  io::PvdIndex grains_pvd, fluid_pvd;
  int frame = 0;
  Stopwatch clock, since_print;
  result.surface_initial = surface();
  auto observe = [&] {
    const double t = double(lattice.steps()) * dt;
    series << std::setprecision(8) << t << "," << result.eroded_mass << ","
           << dem.bonds().size() - dem.intact_bonds() << "," << surface() << "," << front() << "," << orifice_flux()
           << "," << dem.kinetic_energy() << "," << dem.grains().size() << "," << clock.seconds() << "\n";
    series.flush();
    if (sc.write_png || sc.write_vtk) {
      const dem::GrainStress stress = dem::grain_stress(dem);
      if (sc.write_png) {
        io::View v;
        v.x0 = 0.0, v.x1 = sc.length, v.y0 = 0.0, v.y1 = top;
        v.pixels_per_metre = std::min(4000.0, 1600.0 / sc.length);
        io::write_force_network_png(path(numbered("force_network", frame, "png")), dem, v);
        std::vector<float> speed(std::size_t(lc.nx) * std::size_t(lc.ny));
        std::vector<std::uint8_t> solid(speed.size());
        double vmax = 0.0;
        for (int y = 0; y < lc.ny; ++y)
          for (int x = 0; x < lc.nx; ++x) {
            const std::size_t k = std::size_t(y) * std::size_t(lc.nx) + std::size_t(x);
            const lbm::Moments m = lattice.moments(x, y);
            speed[k] = float(std::hypot(m.ux, m.uy) * u.inputs().lattice_speed_si);
            solid[k] = lattice.is_solid(x, y);
            vmax = std::max(vmax, double(speed[k]));
          }
        io::write_png(path(numbered("speed", frame, "png")),
                      io::render_field(speed, solid, lc.nx, lc.ny, 0.0, vmax > 0 ? vmax : 1.0));
      }
      if (sc.write_vtk) {
        const std::string gname = numbered("grains", frame, "vtp");
        io::write_vtp(path(gname), dem, stress);
        grains_pvd.add(t, gname);
        grains_pvd.write(path("grains.pvd"));
      }
    }
    ++frame;
  };

  const auto total_steps = std::int64_t(std::ceil(sc.duration / dt - 1e-9));
  const auto interval =
      sc.output_interval > 0 ? std::max<std::int64_t>(1, std::llround(sc.output_interval / dt)) : total_steps;
  const bool show = opt.progress && isatty(STDERR_FILENO);
  try {
    observe();
    for (std::int64_t s = 1; s <= total_steps; ++s) {
      lattice.set_side_density(lbm::Side::north, inlet_density(double(s) * dt));
      coupler.step();
      // Grains at the conduit's bottom leave the model: eroded.
      const dem::Grains& g = dem.grains();
      std::vector<std::uint8_t> keep(g.size(), 1);
      bool any = false;
      for (std::size_t k = 0; k < g.size(); ++k)
        if (g.y[k] < 2.0 * g.r[k]) keep[k] = 0, any = true, result.eroded_mass += g.mass[k];
      if (any) coupler.remove_grains(keep);
      const bool stopping = opt.stop && opt.stop->load();
      if (s % interval == 0 || s == total_steps || stopping) observe();
      if (stopping) {
        result.status = "interrupted";
        result.message = "interrupted at t = " + std::to_string(double(s) * dt) + " s (step " + std::to_string(s) + ")";
        break;
      }
      if (show && since_print.seconds() > 1.0) {
        since_print.restart();
        const double rate = double(s) / clock.seconds();
        std::fprintf(stderr, "\r  t = %.4f / %.4f s   %.0f steps/s   eroded %.3g kg/m   ETA %.0f s   ",
                     double(s) * dt, sc.duration, rate, result.eroded_mass, double(total_steps - s) / rate);
      }
    }
  } catch (const InstabilityError& e) {
    if (show) std::fprintf(stderr, "\n");
    result.status = "failed";
    result.message = e.what();
    series.close();
    const fs::path partial = fs::path(opt.out_dir) / "failed_partial";
    fs::create_directories(partial);
    for (const auto& entry : fs::directory_iterator(opt.out_dir)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".vtp" || ext == ".vti" || ext == ".png" || ext == ".pvd" || ext == ".csv"))
        fs::rename(entry.path(), partial / entry.path().filename());
    }
    io::write_file_atomic(path("FAILED.txt"), "This run failed; nothing in this folder is a valid result.\n" +
                                                  result.message + "\nPartial outputs: failed_partial/\n");
    log << "run failed: " << result.message << "\n";
    result.steps = lattice.steps();
    result.wall_s = clock.seconds();
    return result;
  }
  if (show) std::fprintf(stderr, "\n");
  if (result.status.empty()) result.status = "finished";
  result.steps = lattice.steps();
  result.simulated = double(result.steps) * dt;
  result.wall_s = clock.seconds();
  result.grains_final = dem.grains().size();
  result.bonds_broken = dem.bonds().size() - dem.intact_bonds();
  result.surface_final = surface();
  result.front_height = front();
  result.timing = coupler.timing();
  std::ostringstream md;
  md.precision(5);
  md << "# Sinkhole run: " << sc.name << "\n\n| quantity | value |\n|---|---|\n"
     << "| status | " << result.status << (result.message.empty() ? "" : " (" + result.message + ")") << " |\n"
     << "| sample | " << sc.length << " m x " << sc.height << " m, " << result.grains_initial << " grains, "
     << result.bonds_initial << " bonds |\n"
     << "| bond strength | C = " << result.bond_strength << " N/m (Coh = " << sc.cohesion_number << ") |\n"
     << "| orifice, inlet pressure | " << sc.orifice << " m, " << sc.inlet_pressure << " Pa |\n"
     << "| lattice | " << lc.nx << " x " << lc.ny << ", dx = " << dx << " m, dt = " << dt << " s, tau = " << u.tau()
     << " |\n"
     << "| simulated | " << result.simulated << " s (" << result.steps << " steps) in " << result.wall_s
     << " s wall |\n"
     << "| eroded mass | " << result.eroded_mass << " kg/m (" << result.grains_initial - result.grains_final
     << " grains) |\n"
     << "| broken bonds | " << result.bonds_broken << " of " << result.bonds_initial << " |\n"
     << "| surface over the orifice | " << result.surface_initial << " -> " << result.surface_final << " m |\n"
     << "| highest broken bond over the orifice | " << result.front_height << " m |\n"
     << "| time split | mapping " << result.timing.mapping << " s, topology " << result.timing.topology
     << " s, fluid " << result.timing.fluid << " s, grains " << result.timing.grains << " s |\n"
     << "\nFiles: `timeseries.csv`, `force_network_*.png`, `speed_*.png`, `grains.pvd` (ParaView), "
        "`scene.resolved.toml`, `units.txt`.\n";
  io::write_file_atomic(path("summary.md"), md.str());
  return result;
}

}  // namespace suffosion::sim
