#include "solver/sim/fluid_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "solver/core/error.hpp"
#include "solver/core/timer.hpp"
#include "solver/io/frame_labels.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/sim/progress.hpp"

namespace suffosion::sim {

namespace fs = std::filesystem;
using scene::FluidScene;

namespace {

constexpr const char* side_names[4] = {"west", "east", "south", "north"};

std::string frame_name(const char* stem, int frame, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%06d.%s", stem, frame, ext);
  return buf;
}

template <class T>
class FluidRun {
 public:
  FluidRun(FluidScene scene, const FluidRunOptions& opt, std::ostream& log)
      : scene_(std::move(scene)), opt_(opt), log_(log), units_(scene::resolve_units(scene_, result_.unit_note)) {}

  FluidRunResult run() {
    fs::create_directories(opt_.out_dir);
    io::write_file_atomic(path("scene.resolved.toml"), scene_.resolved_toml());
    io::write_file_atomic(path("units.txt"), units_.report(scene_.limits));
    if (!result_.unit_note.empty()) log_ << "note: " << result_.unit_note << "\n";
    for (const auto& w : units_.warnings(scene_.limits)) log_ << "warning: " << w << "\n";

    grid_ = scene::rasterise(scene_, units_);
    lattice_ = std::make_unique<lbm::Lattice<T>>(scene::lattice_config(scene_, units_, grid_.nx, grid_.ny));
    for (int y = 0; y < grid_.ny; ++y)
      for (int x = 0; x < grid_.nx; ++x)
        if (grid_.solid[std::size_t(y) * std::size_t(grid_.nx) + std::size_t(x)]) lattice_->set_solid(x, y, true);
    lattice_->initialise(1.0, 0.0, 0.0);
    log_ << "lattice " << grid_.nx << " x " << grid_.ny << " nodes, " << lattice_->fluid_nodes() << " fluid ("
         << sizeof(T) * 8 << "-bit storage), " << grid_.placed_disks.size() << " disks\n";

    const auto total_steps = std::int64_t(std::ceil(units_.time_to_steps(scene_.duration_si) - 1e-9));
    const std::int64_t interval =
        scene_.output_interval_si > 0 ? std::max<std::int64_t>(1, std::llround(units_.time_to_steps(scene_.output_interval_si)))
                                      : total_steps;
    probes_.open(path("probes.csv"));
    probes_ << "time_s,probe,x_m,y_m,pressure_pa,ux_m_s,uy_m_s\n";
    const double mass0 = lattice_->total_mass();
    ProgressLine progress(opt_.progress, 1, total_steps);
    Stopwatch clock;
    try {
      observe();
      for (std::int64_t s = 1; s <= total_steps; ++s) {
        lattice_->step();
        if (s % interval == 0 || s == total_steps) observe();
        if (progress.due()) {
          const std::string steps = std::to_string(s) + " / " + std::to_string(total_steps) + " steps";
          progress.update(s, double(s) * units_.dt_si(), scene_.duration_si, steps);
        }
      }
    } catch (const InstabilityError& e) {
      progress.finish();
      fail(units::describe_instability(e, units_, scene_.limits));
      result_.steps = lattice_->steps();
      result_.wall_s = clock.seconds();
      return result_;
    }
    progress.finish();
    result_.wall_s = clock.seconds();
    result_.steps = lattice_->steps();
    result_.simulated_si = double(result_.steps) * units_.dt_si();
    result_.mflups = double(lattice_->fluid_nodes()) * double(result_.steps) / result_.wall_s / 1e6;
    result_.mass_drift = (lattice_->total_mass() - mass0) / mass0;
    result_.reynolds = result_.max_speed_si * scene_.units.grain_diameter_si / scene_.units.viscosity_si;
    result_.fluxes = fluxes();
    result_.status = "finished";
    probes_.close();
    if (!probes_) throw IoError(path("probes.csv"), "write failed", "free disk space or choose another --out");
    if (scene_.write_vtk) pvd_.write(path("fluid.pvd"));
    write_summary();
    return result_;
  }

 private:
  std::string path(const std::string& name) const { return (fs::path(opt_.out_dir) / name).string(); }

  void observe() {
    const int nx = grid_.nx, ny = grid_.ny;
    const double c = scene_.units.lattice_speed_si;
    const double t = double(lattice_->steps()) * units_.dt_si();
    std::vector<float> pressure(std::size_t(nx) * std::size_t(ny)), velocity(3 * pressure.size()),
        speed(pressure.size());
    double vmax = 0.0;
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const std::size_t k = std::size_t(y) * std::size_t(nx) + std::size_t(x);
        const lbm::Moments m = lattice_->moments(x, y);
        pressure[k] = float(units_.density_to_pressure(m.rho - 1.0));
        velocity[3 * k] = float(m.ux * c);
        velocity[3 * k + 1] = float(m.uy * c);
        speed[k] = float(std::hypot(m.ux, m.uy) * c);
        vmax = std::max(vmax, double(speed[k]));
      }
    result_.max_speed_si = std::max(result_.max_speed_si, vmax);
    for (std::size_t p = 0; p < scene_.probes.size(); ++p) {
      const int x = std::min(nx - 1, int(scene_.probes[p][0] / grid_.dx_si));
      const int y = std::min(ny - 1, int(scene_.probes[p][1] / grid_.dx_si));
      const std::size_t k = std::size_t(y) * std::size_t(nx) + std::size_t(x);
      probes_ << std::setprecision(8) << t << "," << p << "," << (x + 0.5) * grid_.dx_si << ","
              << (y + 0.5) * grid_.dx_si << "," << pressure[k] << "," << velocity[3 * k] << ","
              << velocity[3 * k + 1] << "\n";
    }
    if (scene_.write_vtk) {
      const std::string name = frame_name("fluid", frame_, "vti");
      io::ImageGrid g{nx, ny, 0.5 * grid_.dx_si, 0.5 * grid_.dx_si, grid_.dx_si};
      io::write_vti(path(name), g, {{"pressure_pa", 1, pressure}, {"velocity_m_s", 3, velocity}}, &grid_.solid);
      pvd_.add(t, name);
    }
    if (scene_.write_png) {
      const std::string name = frame_name("speed", frame_, "png");
      io::FrameLabels labels;
      labels.title = "FLUID SPEED (M/S), SOLIDS GREY";
      labels.time_s = t, labels.width_m = nx * grid_.dx_si;
      labels.colour_bar = true, labels.bar_max = vmax > 0 ? vmax : 1.0, labels.bar_label = "M/S";
      io::write_png(path(name), io::labelled_frame(io::render_field(speed, grid_.solid, nx, ny, 0.0, labels.bar_max), labels));
    }
    ++frame_;
  }

  std::vector<SideFlux> fluxes() const {
    // Volume flux through each pressure side: sum of the inward velocity over its nodes, times dx.
    std::vector<SideFlux> out;
    const double c = scene_.units.lattice_speed_si;
    for (int k = 0; k < 4; ++k) {
      if (scene_.sides[std::size_t(k)].type != lbm::SideType::pressure) continue;
      double q = 0.0;
      const bool vertical = k < 2;
      const int count = vertical ? grid_.ny : grid_.nx;
      for (int j = 0; j < count; ++j) {
        const int x = vertical ? (k == 0 ? 0 : grid_.nx - 1) : j;
        const int y = vertical ? j : (k == 2 ? 0 : grid_.ny - 1);
        const lbm::Moments m = lattice_->moments(x, y);
        const double inward = k == 0 ? m.ux : k == 1 ? -m.ux : k == 2 ? m.uy : -m.uy;
        q += inward * c * grid_.dx_si;
      }
      out.push_back({side_names[k], q});
    }
    return out;
  }

  void fail(const std::string& message) {
    result_.status = "failed";
    result_.message = message;
    probes_.close();
    const fs::path dir(opt_.out_dir), partial = dir / "failed_partial";
    fs::create_directories(partial);
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".vti" || ext == ".png" || entry.path().filename() == "probes.csv"))
        fs::rename(entry.path(), partial / entry.path().filename());
    }
    io::write_file_atomic(path("FAILED.txt"), "This run failed; nothing in this folder is a valid result.\n" +
                                                  message + "\nPartial outputs: failed_partial/\n");
    log_ << "run failed: " << message << "\n";
  }

  void write_summary() const {
    std::ostringstream md;
    md.precision(5);
    md << "# Run summary: " << scene_.name << "\n\n"
       << "| quantity | value |\n|---|---|\n"
       << "| status | " << result_.status << " |\n"
       << "| lattice | " << grid_.nx << " x " << grid_.ny << " nodes, " << lattice_->fluid_nodes() << " fluid |\n"
       << "| storage | " << sizeof(T) * 8 << "-bit |\n"
       << "| dx, dt | " << units_.dx_si() << " m, " << units_.dt_si() << " s |\n"
       << "| tau | " << units_.tau() << " |\n"
       << "| steps | " << result_.steps << " (" << result_.simulated_si << " s simulated) |\n"
       << "| wall time | " << result_.wall_s << " s |\n"
       << "| throughput | " << result_.mflups << " MFLUPS |\n"
       << "| max speed | " << result_.max_speed_si << " m/s (u_lb = "
       << result_.max_speed_si / scene_.units.lattice_speed_si << ") |\n"
       << "| grain Reynolds number | " << result_.reynolds << " |\n"
       << "| fluid mass drift | " << result_.mass_drift << " |\n";
    for (const auto& f : result_.fluxes)
      md << "| flux in through " << f.side << " | " << f.flux_si << " m^2/s per m |\n";
    md << "\nFiles: `fluid.pvd` (open in ParaView), `speed_*.png`, `probes.csv`, `scene.resolved.toml`, "
          "`units.txt`.\n";
    io::write_file_atomic(path("summary.md"), md.str());
  }

  FluidScene scene_;
  FluidRunOptions opt_;
  std::ostream& log_;
  FluidRunResult result_;
  units::UnitSystem units_;
  scene::SceneGrid grid_;
  std::unique_ptr<lbm::Lattice<T>> lattice_;
  std::ofstream probes_;
  io::PvdIndex pvd_;
  int frame_ = 0;
};

}  // namespace

FluidRunResult run_fluid_scene(FluidScene scene, const FluidRunOptions& options, std::ostream& log) {
  if (scene.precision == "float") return FluidRun<float>(std::move(scene), options, log).run();
  return FluidRun<double>(std::move(scene), options, log).run();
}

}  // namespace suffosion::sim
