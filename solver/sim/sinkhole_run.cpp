#include "solver/sim/sinkhole_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <memory>
#include <ostream>
#include <set>
#include <sstream>

#include "solver/analysis/profiles.hpp"
#include "solver/core/checkpoint.hpp"
#include "solver/core/concurrent.hpp"
#include "solver/core/error.hpp"
#include "solver/core/timer.hpp"
#include "solver/dem/stress.hpp"
#include "solver/io/frame_labels.hpp"
#include "solver/io/grain_output.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/sim/progress.hpp"
#include "solver/sim/resources.hpp"
#include "solver/sim/sinkhole_model.hpp"

namespace suffosion::sim {

namespace fs = std::filesystem;

namespace {

std::string numbered(const char* stem, int frame, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%06d.%s", stem, frame, ext);
  return buf;
}

// How far a run's outputs had got at a checkpoint: the bytes of each series file and the frames written.
struct OutputProgress {
  std::uint64_t bytes[3] = {0, 0, 0};  // timeseries.csv, profiles_column.csv, profiles_across.csv
  std::int32_t frame = 0;
  io::PvdIndex grains_pvd, fluid_pvd, run_pvd;

  void save(CheckpointWriter& out) const {
    for (std::uint64_t b : bytes) out.put(b);
    out.put(frame);
    grains_pvd.save(out);
    fluid_pvd.save(out);
    run_pvd.save(out);
  }
  void load(CheckpointReader& in) {
    for (std::uint64_t& b : bytes) in.get(b);
    in.get(frame);
    grains_pvd.load(in);
    fluid_pvd.load(in);
    run_pvd.load(in);
  }
};

constexpr const char* series_files[3] = {"timeseries.csv", "profiles_column.csv", "profiles_across.csv"};
constexpr const char* across_header = "time_s,x_m,solid_fraction,bond_density_per_m2,surface_height_m";

// The outputs of a run: time series and profiles at the series interval, pictures and VTK frames at the
// output interval. A resumed run cuts its series files back to what they held at the checkpoint (rows
// written after it are written again, identically) and appends.
template <class T>
class Outputs {
 public:
  Outputs(const SinkholeModel<T>& model, const std::string& dir, const OutputProgress* resumed)
      : m_(model), dir_(dir) {
    const scene::SinkholeScene& sc = m_.scene();
    // Solid-fraction and intact-bond profiles for the erosion analysis: the central column from the conduit's bottom to
    // two grain radii above the cover, and across the whole cover; bins of one grain radius.
    pg_.length = sc.length;
    pg_.column_x0 = m_.orifice_left(), pg_.column_x1 = m_.orifice_right();
    pg_.floor_y = m_.floor_y();
    pg_.cover_height = sc.height;
    pg_.bin = sc.mean_radius;
    pg_.z_min = -m_.floor_y();
    pg_.z_max = sc.height + 2.0 * sc.mean_radius;
    std::ofstream* files[3] = {&series_, &column_, &across_};
    for (int k = 0; k < 3; ++k) {
      const std::string p = path(series_files[k]);
      if (resumed) {
        std::error_code ec;
        if (fs::file_size(p, ec) < resumed->bytes[k] || ec)
          throw IoError(p, "the file is shorter than at the checkpoint", "run the scene again without --resume");
        fs::resize_file(p, resumed->bytes[k]);
        if (k == 2) {  // a folder written by a version without the surface column cannot be appended to
          std::ifstream in(p);
          std::string header;
          std::getline(in, header);
          if (header != across_header)
            throw IoError(p + ":1", "the profile file has the columns of another version (" + header + ")",
                          "run the scene again without --resume, into a new folder");
        }
      }
      files[k]->open(p, resumed ? std::ios::app : std::ios::trunc);
    }
    if (!series_ || !column_ || !across_)
      throw IoError(dir_, "cannot write the run's series", "check the output folder is writable and has room");
    if (resumed) {
      frame_ = resumed->frame;
      grains_pvd_ = resumed->grains_pvd;
      fluid_pvd_ = resumed->fluid_pvd;
      run_pvd_ = resumed->run_pvd;
    } else {
      series_ << "time_s,eroded_mass_kg_m,broken_bonds,surface_level_m,damage_front_m,orifice_flux_m2_s,"
                 "grain_kinetic_energy_j_m,grains,wall_s,ageing_bonds,bond_failure_rate_per_s\n";
      column_ << "time_s,height_m,solid_fraction,bond_density_per_m2,broken_bond_density_per_m2\n";
      across_ << across_header << "\n";
    }
    series_ << std::setprecision(8);
    column_ << std::setprecision(8);
    across_ << std::setprecision(8);
  }

  std::string path(const std::string& f) const { return (fs::path(dir_) / f).string(); }

  void record(double wall_s) {
    const double t = m_.time();
    const dem::DemSystem& dem = m_.dem();
    const dem::DemSystem::BondAgeing ageing = m_.bond_ageing();
    series_ << t << "," << m_.eroded_mass() << "," << dem.bond_breaks().size() << "," << m_.surface_level() << ","
            << m_.damage_front() << "," << m_.orifice_flux() << "," << dem.kinetic_energy() << ","
            << dem.grains().size() << "," << wall_s << "," << ageing.bonds << "," << ageing.failure_rate << "\n";
    const analysis::Profiles prof = analysis::sample_profiles(dem.grains(), dem.bonds(), dem.bond_breaks(), pg_);
    for (std::size_t b = 0; b < prof.column.size(); ++b)
      column_ << t << "," << pg_.z_min + (double(b) + 0.5) * pg_.bin << "," << prof.column[b] << ","
              << prof.column_bonds[b] << "," << prof.column_breaks[b] << "\n";
    for (std::size_t b = 0; b < prof.across.size(); ++b)
      across_ << t << "," << (double(b) + 0.5) * pg_.bin - 0.5 * pg_.length << "," << prof.across[b] << ","
              << prof.across_bonds[b] << "," << prof.surface[b] << "\n";
    series_.flush();
    column_.flush();
    across_.flush();
    if (!series_ || !column_ || !across_)
      throw IoError(dir_, "writing the run's series failed (disk full?)", "free disk space and resume the run");
  }

  void picture() {
    const scene::SinkholeScene& sc = m_.scene();
    if (!sc.write_png && !sc.write_vtk) return;
    const dem::DemSystem& dem = m_.dem();
    const lbm::Lattice<T>* lat = m_.lattice();
    const dem::GrainStress stress = dem::grain_stress(dem);
    const FluidFields fluid = lat ? fluid_fields(*lat) : FluidFields{};
    // The files are independent: written on the threads, the longest (the fluid's VTK file, about 19 MB in
    // the paper's scene) first. A frame of that scene took 0.38 s serially, 0.16 s so.
    std::vector<std::function<void()>> jobs;
    const std::string gname = numbered("grains", frame_, "vtp"), fname = numbered("fluid", frame_, "vti");
    if (sc.write_vtk && lat) {
      const double dx = m_.units()->dx_si();
      jobs.push_back([&, dx] {
        io::write_vti(path(fname), io::ImageGrid{lat->nx(), lat->ny(), 0.5 * dx, 0.5 * dx, dx},
                      {{"pressure_pa", 1, fluid.pressure}, {"velocity_m_s", 3, fluid.velocity}}, &fluid.solid);
      });
    }
    io::View v;
    v.x0 = 0.0, v.x1 = sc.length, v.y0 = 0.0, v.y1 = sc.total_height();
    v.pixels_per_metre = std::min(4000.0, 1600.0 / sc.length);
    if (sc.write_png) {
      const double t = m_.time();
      jobs.push_back([&, t] { io::write_force_network_png(path(numbered("force_network", frame_, "png")), dem, v, t); });
      if (lat)
        jobs.push_back([&, t] {
          io::FrameLabels labels;
          labels.title = "FLUID SPEED (M/S), GRAINS AND WALLS GREY";
          labels.time_s = t, labels.width_m = lat->nx() * m_.units()->dx_si();
          labels.colour_bar = true, labels.bar_max = fluid.vmax > 0 ? fluid.vmax : 1.0, labels.bar_label = "M/S";
          io::write_png(path(numbered("speed", frame_, "png")),
                        io::labelled_frame(io::render_field(fluid.speed, fluid.solid, lat->nx(), lat->ny(), 0.0,
                                                            labels.bar_max),
                                           labels));
        });
      jobs.push_back(
          [&, t] { io::write_stress_png(path(numbered("stress_determinant", frame_, "png")), dem, stress, v, t); });
    }
    if (sc.write_vtk) jobs.push_back([&] { io::write_vtp(path(gname), dem, stress); });
    run_concurrently(jobs);
    if (sc.write_vtk) {  // the indices name only files that were written
      grains_pvd_.add(m_.time(), gname);
      grains_pvd_.write(path("grains.pvd"));
      run_pvd_.add(m_.time(), gname, 1);
      if (lat) {
        fluid_pvd_.add(m_.time(), fname);
        fluid_pvd_.write(path("fluid.pvd"));
        run_pvd_.add(m_.time(), fname, 0);
      }
      run_pvd_.write(path("run.pvd"));  // fluid and grains together
    }
    ++frame_;
  }

  OutputProgress progress() {
    OutputProgress p;
    std::ofstream* files[3] = {&series_, &column_, &across_};
    for (int k = 0; k < 3; ++k) {
      files[k]->flush();
      p.bytes[k] = std::uint64_t(files[k]->tellp());
    }
    p.frame = frame_;
    p.grains_pvd = grains_pvd_;
    p.fluid_pvd = fluid_pvd_;
    p.run_pvd = run_pvd_;
    return p;
  }

  void close() {
    series_.close();
    column_.close();
    across_.close();
  }

 private:
  // The fluid in SI at every node: pressure (Pa, excess over the reference density), velocity (m/s), speed.
  struct FluidFields {
    std::vector<float> pressure, velocity, speed;  // velocity: 3 components per node, for VTK
    std::vector<std::uint8_t> solid;
    double vmax = 0.0;
  };
  FluidFields fluid_fields(const lbm::Lattice<T>& lat) const {
    const units::UnitSystem& u = *m_.units();
    const double c = u.inputs().lattice_speed_si;
    const std::size_t n = std::size_t(lat.nx()) * std::size_t(lat.ny());
    FluidFields f;
    f.pressure.resize(n), f.velocity.assign(3 * n, 0.0f), f.speed.resize(n), f.solid.resize(n);
    double vmax = 0.0;
#pragma omp parallel for schedule(static) reduction(max : vmax)
    for (int y = 0; y < lat.ny(); ++y)
      for (int x = 0; x < lat.nx(); ++x) {
        const std::size_t k = std::size_t(y) * std::size_t(lat.nx()) + std::size_t(x);
        const lbm::Moments mo = lat.moments(x, y);
        f.pressure[k] = float(u.density_to_pressure(mo.rho - 1.0));
        f.velocity[3 * k] = float(mo.ux * c), f.velocity[3 * k + 1] = float(mo.uy * c);
        f.speed[k] = float(std::hypot(mo.ux, mo.uy) * c);
        f.solid[k] = lat.is_solid(x, y);
        vmax = std::max(vmax, double(f.speed[k]));
      }
    f.vmax = vmax;
    return f;
  }

  const SinkholeModel<T>& m_;
  std::string dir_;
  analysis::ProfileGeometry pg_;
  std::ofstream series_, column_, across_;
  io::PvdIndex grains_pvd_, fluid_pvd_, run_pvd_;
  int frame_ = 0;
};

// A continuation of a finished run (a resume from its final state to a longer run.duration) changes the
// finished run's files: it cuts the series back to the checkpoint and appends to them, writes frames from
// the checkpoint's number on, rewrites the indices, the scene and, at its interval, the checkpoint. Until the
// continuation finishes, what it changes is kept in before_continuation/: copies of the series, indices,
// scene and unit report, the finished run's frames from that number on (moved: at most the end's
// off-interval frame) and its final state (a hard link: a checkpoint is written beside and renamed into
// place, so the link keeps the old one). A continuation that fails, in any leg, gives the folder back as the
// finished run left it, its own partial outputs in failed_partial/; one that finishes drops the copies.
namespace kept_run {

constexpr const char* folder = "before_continuation";
constexpr const char* first_frame_file = "first_frame";  // the first frame number the continuation writes
constexpr const char* copied_files[] = {"timeseries.csv",      "profiles_column.csv",
                                        "profiles_across.csv", "grains.pvd",
                                        "fluid.pvd",           "run.pvd",
                                        "scene.resolved.toml", "units.txt"};

// The frame number of a frame file (stem_NNNNNN.png, .vtp or .vti), or -1.
int frame_number(const fs::path& file) {
  const std::string ext = file.extension().string(), stem = file.stem().string();
  if (ext != ".png" && ext != ".vtp" && ext != ".vti") return -1;
  const std::size_t bar = stem.rfind('_');
  if (bar == std::string::npos || stem.size() - bar != 7) return -1;
  const std::string digits = stem.substr(bar + 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoi(digits);
}

// Moves the frame files of `from` numbered first_frame or later into `to`.
void move_frames(const fs::path& from, const fs::path& to, int first_frame) {
  std::vector<fs::path> frames;
  for (const auto& entry : fs::directory_iterator(from))
    if (entry.is_regular_file() && frame_number(entry.path()) >= first_frame) frames.push_back(entry.path());
  for (const fs::path& f : frames) fs::rename(f, to / f.filename());
}

bool under_way(const fs::path& dir) { return fs::exists(dir / folder); }

// The finished run in `dir` is about to be continued from its final state, its frames numbered from
// first_frame on: sets aside what the continuation changes.
void set_aside(const fs::path& dir, int first_frame) {
  const fs::path keep = dir / folder;
  fs::remove_all(keep);
  fs::create_directories(keep);
  try {  // what needs room first (a full disk stops it here, nothing of the run moved)
    for (const char* f : copied_files)
      if (fs::exists(dir / f)) fs::copy_file(dir / f, keep / f);
    std::error_code ec;
    fs::create_hard_link(dir / "checkpoint.bin", keep / "checkpoint.bin", ec);
    if (ec) fs::copy_file(dir / "checkpoint.bin", keep / "checkpoint.bin");  // a file system without links
    io::write_file_atomic((keep / first_frame_file).string(), std::to_string(first_frame) + "\n");
  } catch (...) {
    fs::remove_all(keep);
    throw;
  }
  move_frames(dir, keep, first_frame);
}

// The continuation failed: its outputs into `partial`, the finished run's files back in place.
void restore(const fs::path& dir, const fs::path& partial) {
  const fs::path keep = dir / folder;
  std::ifstream in(keep / first_frame_file);
  int first_frame = -1;
  if (!(in >> first_frame) || first_frame < 0)
    throw IoError((keep / first_frame_file).string(), "unreadable: the continuation's first frame is not known",
                  "the finished run's files are in " + keep.string() + "; move them back by hand");
  fs::create_directories(partial);
  for (const char* f : copied_files)
    if (fs::exists(dir / f)) fs::rename(dir / f, partial / f);
  move_frames(dir, partial, first_frame);
  fs::remove(dir / "checkpoint.bin");  // a state of the continuation, if it reached its checkpoint interval
  std::vector<fs::path> kept;
  for (const auto& entry : fs::directory_iterator(keep))
    if (entry.path().filename() != first_frame_file) kept.push_back(entry.path());
  for (const fs::path& f : kept) fs::rename(f, dir / f.filename());
  fs::remove_all(keep);
}

}  // namespace kept_run

// A checkpoint: the resolved scene (a resumed run must use the same), the wall time so far, the initial
// surface level, the outputs' progress, then the model.
template <class T>
void write_checkpoint(const std::string& file, const SinkholeModel<T>& model, double wall_s,
                      const OutputTiming& output_timing, double surface_initial, Outputs<T>& out) {
  CheckpointWriter w;
  w.put(model.scene().resolved_toml());
  w.put(wall_s);
  w.put(output_timing);
  w.put(surface_initial);
  out.progress().save(w);
  model.save(w);
  w.save(file);
}

// The run's own records at the head of a checkpoint, before the model's state.
struct CheckpointHead {
  double wall_s = 0.0;  // wall time of the run up to its checkpoint
  OutputTiming output_timing;
  double surface_initial = 0.0;
  OutputProgress progress;
  double duration = 0.0;  // run.duration of the run that wrote it
};

// Opens the checkpoint `file` of a run of `scene` and reads its head; the reader is left at the model's
// state. SceneError when the checkpoint was written for another scene: its resolved text must be this
// scene's, but for run.duration (a finished run that kept its final state continues to a longer one).
std::unique_ptr<CheckpointReader> open_checkpoint(const scene::SinkholeScene& scene, const std::string& file,
                                                  CheckpointHead& head) {
  auto in = std::make_unique<CheckpointReader>(file);
  std::string text;
  in->get(text);
  scene::SinkholeScene probe = scene;
  head.duration = scene::read_sinkhole_scene(text, file).duration;
  probe.duration = head.duration;
  std::ostringstream quiet;
  check_sinkhole_scene(probe, quiet);
  if (text != probe.resolved_toml())
    throw SceneError(scene.source, "the scene differs from the one the checkpoint " + file + " was written with",
                     "use the same scene file (see scene.resolved.toml beside the checkpoint; only run.duration "
                     "may differ), or run without --resume");
  in->get(head.wall_s);
  in->get(head.output_timing);
  in->get(head.surface_initial);
  head.progress.load(*in);
  return in;
}

void expect_end_of_checkpoint(const CheckpointReader& in, const std::string& file) {
  if (!in.done())
    throw IoError(file, "the checkpoint holds more than this scene's state", "run the scene again without --resume");
}

template <class T>
SinkholeRunResult run_model(const scene::SinkholeScene& scene, const SinkholeRunOptions& opt, std::ostream& log) {
  SinkholeRunResult result;
  fs::create_directories(opt.out_dir);
  auto path = [&](const std::string& f) { return (fs::path(opt.out_dir) / f).string(); };
  const std::string checkpoint = path("checkpoint.bin");
  std::unique_ptr<CheckpointReader> resume;
  CheckpointHead head;  // wall time, output timing and progress of the run up to its checkpoint
  if (opt.resume) {
    resume = open_checkpoint(scene, checkpoint, head);
    result.output_timing = head.output_timing;
    result.surface_initial = head.surface_initial;
  }
  const double wall_before = head.wall_s;
  if (!opt.resume) {  // the files of the whole run must fit on the disk, before the packing is made
    scene::SinkholeScene probe = scene;
    std::ostringstream quiet;
    const auto u = check_sinkhole_scene(probe, quiet);
    check_disk(estimate_resources(probe, u.get(), 1), opt.out_dir);
  }
  SinkholeModel<T> model(scene, log, resume.get());
  if (resume) expect_end_of_checkpoint(*resume, checkpoint);
  const scene::SinkholeScene& sc = model.scene();
  const double dt = model.dt();
  const auto total_steps = std::int64_t(std::ceil(sc.duration / dt - 1e-9));
  if (model.steps() >= total_steps)
    throw SceneError(sc.source + ": run.duration",
                     "the run in " + opt.out_dir + " is at t = " + std::to_string(model.time()) +
                         " s already: nothing to continue to run.duration = " + std::to_string(sc.duration) + " s",
                     "ask for a longer run.duration (--set run.duration=...)");
  // From here on the folder's outputs are this run's: a failure reported before is not about them.
  const fs::path dir(opt.out_dir), partial = dir / "failed_partial";
  fs::remove(dir / "FAILED.txt");
  fs::remove_all(partial);
  if (!resume) fs::remove_all(dir / kept_run::folder);  // left by a continuation killed as it ended
  // The checkpoint is the final state of a run that reached its run.duration: this is its continuation.
  if (resume && model.steps() >= std::int64_t(std::ceil(head.duration / dt - 1e-9)))
    kept_run::set_aside(dir, head.progress.frame);
  const bool continuation = resume && kept_run::under_way(dir);  // its first leg, or a resumed later one
  io::write_file_atomic(path("scene.resolved.toml"), sc.resolved_toml());
  if (model.units()) io::write_file_atomic(path("units.txt"), model.units()->report(sc.limits));
  result.bond_strength = sc.bond_strength();
  result.bonds_initial = model.bonds_initial();
  result.grains_initial = model.grains_initial();
  result.lattice_nodes = model.lattice() ? std::size_t(model.lattice()->nx()) * std::size_t(model.lattice()->ny()) : 0;

  Outputs<T> out(model, opt.out_dir, resume ? &head.progress : nullptr);
  const auto interval =
      sc.output_interval > 0 ? std::max<std::int64_t>(1, std::llround(sc.output_interval / dt)) : total_steps;
  const auto series_interval =
      sc.series_interval > 0 ? std::max<std::int64_t>(1, std::llround(sc.series_interval / dt)) : interval;
  const auto checkpoint_interval =
      sc.checkpoint_interval > 0 ? std::max<std::int64_t>(1, std::llround(sc.checkpoint_interval / dt)) : -1;
  Stopwatch clock;
  auto wall = [&] { return wall_before + clock.seconds(); };
  OutputTiming& spent = result.output_timing;
  auto timed = [](double& into, auto&& write) {
    Stopwatch t;
    write();
    into += t.seconds();
  };
  if (!resume) result.surface_initial = model.surface_level();
  const std::int64_t first = model.steps() + 1;
  ProgressLine progress(opt.progress, first, total_steps);
  const double head_time = model.time();  // where this leg starts: 0, or the checkpoint's time
  if (resume) log << "resumed at t = " << model.time() << " s (step " << model.steps() << ")\n";
  try {
    if (!resume) {
      out.record(0.0);
      out.picture();
    }
    for (std::int64_t s = first; s <= total_steps; ++s) {
      model.step();
      const bool stopping = (opt.stop && opt.stop->load()) || s == opt.stop_at_step;
      const bool last = s == total_steps;
      const bool series_due = s % series_interval == 0;
      const bool frame_due = s % interval == 0;
      if (series_due) timed(spent.series, [&] { out.record(wall()); });
      if (frame_due) timed(spent.frames, [&] { out.picture(); });
      // The checkpoint holds the outputs up to here; what a stop or the end adds below (the state it stopped
      // in) is cut off again by a resumed run, which writes the same rows and frames at their regular times:
      // a run continued from its final state to a longer duration is the longer run, row for row.
      if (stopping || (last && sc.keep_final_state) ||
          (checkpoint_interval > 0 && s % checkpoint_interval == 0 && !last))
        timed(spent.checkpoints,
              [&] { write_checkpoint(checkpoint, model, wall(), spent, result.surface_initial, out); });
      if (stopping || last) {
        if (!series_due) timed(spent.series, [&] { out.record(wall()); });
        if (!frame_due) timed(spent.frames, [&] { out.picture(); });
      }
      if (stopping) {
        result.status = "interrupted";
        result.message = "interrupted at t = " + std::to_string(model.time()) + " s (step " + std::to_string(s) +
                         "); continue with --resume";
        break;
      }
      if (progress.due()) {
        char eroded[48];
        std::snprintf(eroded, sizeof eroded, "eroded %.3g kg/m", model.eroded_mass());
        progress.update(s, model.time(), sc.duration, eroded);
      }
    }
  } catch (const InstabilityError& e) {
    progress.finish();
    result.status = "failed";
    result.message = model.units() ? units::describe_instability(e, *model.units(), sc.limits) : e.what();
    out.close();
    std::string failed;
    if (continuation) {
      kept_run::restore(dir, partial);
      failed =
          "The continuation of the finished run in this folder failed; the folder holds that run again, as "
          "it finished (its series, frames, scene and final state).\n";
      failed += result.message;
      failed += "\nThe continuation's partial outputs: failed_partial/ (its last leg began at t = ";
      failed += std::to_string(head_time);
      failed += " s)\n";
    } else {
      fs::create_directories(partial);
      std::vector<fs::path> outputs;  // listed first: the folder is not renamed in while it is read
      for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string ext = entry.path().extension().string();
        if (entry.is_regular_file() &&
            (ext == ".vtp" || ext == ".vti" || ext == ".png" || ext == ".pvd" || ext == ".csv"))
          outputs.push_back(entry.path());
      }
      for (const fs::path& f : outputs) fs::rename(f, partial / f.filename());
      failed = "This run failed; nothing in this folder is a valid result.\n" + result.message;
      failed += "\nPartial outputs: failed_partial/\n";
      if (resume) {  // an interrupted run resumed: it was sound up to its checkpoint
        failed += "It went on from checkpoint.bin at t = ";
        failed += std::to_string(head_time);
        failed += " s (kept); the outputs in failed_partial/ up to there were sound.\n";
      }
    }
    io::write_file_atomic(path("FAILED.txt"), failed);
    log << "run failed: " << result.message << "\n";
    result.steps = model.steps();
    result.simulated = model.time();
    result.wall_s = wall();
    return result;
  } catch (...) {  // an error that is not the run's own (a full disk): a continuation still gives the run back
    out.close();
    if (continuation) kept_run::restore(dir, partial);
    throw;
  }
  out.close();
  if (result.status.empty() && !sc.keep_final_state) fs::remove(checkpoint);  // finished: nothing to continue
  if (result.status.empty() && continuation) fs::remove_all(dir / kept_run::folder);
  progress.finish();
  if (result.status.empty()) result.status = "finished";
  const dem::DemSystem& dem = model.dem();
  result.steps = model.steps();
  result.simulated = model.time();
  result.wall_s = wall();
  result.eroded_mass = model.eroded_mass();
  result.grains_final = dem.grains().size();
  result.bonds_broken = dem.bond_breaks().size();
  result.surface_final = model.surface_level();
  result.front_height = model.damage_front();
  if (model.coupler()) result.timing = model.coupler()->timing();
  std::ostringstream md;
  md.precision(5);
  md << "# Sinkhole run: " << sc.name << "\n\n| quantity | value |\n|---|---|\n"
     << "| status | " << result.status << (result.message.empty() ? "" : " (" + result.message + ")") << " |\n"
     << "| sample | " << sc.length << " m x " << sc.height << " m, " << result.grains_initial << " grains, "
     << result.bonds_initial << " bonds |\n"
     << "| bond strength | C = " << result.bond_strength << " N/m (Coh = " << sc.cohesion() << ") |\n"
     << "| orifice, inlet pressure | " << sc.orifice << " m, " << (sc.fluid ? std::to_string(sc.inlet_pressure) + " Pa" : "dry")
     << " |\n";
  if (const lbm::Lattice<T>* lat = model.lattice())
    md << "| lattice | " << lat->nx() << " x " << lat->ny() << " (" << sc.precision << "), dx = " << model.units()->dx_si()
       << " m, dt = " << dt << " s, tau = " << model.units()->tau() << " |\n";
  md << "| simulated | " << result.simulated << " s (" << result.steps << " steps) in " << result.wall_s << " s wall |\n"
     << "| eroded mass | " << result.eroded_mass << " kg/m (" << result.grains_initial - result.grains_final
     << " grains) |\n"
     << "| broken bonds | " << result.bonds_broken << " of " << result.bonds_initial << " |\n"
     << "| surface over the orifice | " << result.surface_initial << " -> " << result.surface_final << " m |\n"
     << "| highest broken bond over the orifice | " << result.front_height << " m |\n"
     << "| DEM neighbour-list rebuilds | " << dem.neighbour_rebuilds() << " in " << dem.steps() << " DEM steps |\n";
  if (model.coupler())
    md << "| time split | mapping " << result.timing.mapping << " s, topology " << result.timing.topology
       << " s, fluid " << result.timing.fluid << " s, grains " << result.timing.grains
       << " s, taking out eroded grains " << result.timing.removal << " s (" << result.timing.removals << " times) |\n"
       << "| grains repainted per step | " << result.timing.repainted / double(std::max<std::int64_t>(1, result.steps))
       << " of " << result.grains_initial << " (the others stayed within their margin) |\n";
  md << "| time writing outputs | series and profiles " << result.output_timing.series << " s, frames "
     << result.output_timing.frames << " s, checkpoints " << result.output_timing.checkpoints << " s |\n";
  md << "\nFiles: `timeseries.csv`, `profiles_column.csv`, `profiles_across.csv`, `force_network_*.png`, "
        "`stress_determinant_*.png`"
     << (sc.fluid ? ", `speed_*.png`, `fluid.pvd`" : "") << ", `grains.pvd`, `run.pvd` (ParaView: both together), `scene.resolved.toml`"
     << (sc.fluid ? ", `units.txt`" : "") << ".\n";
  io::write_file_atomic(path("summary.md"), md.str());
  return result;
}

}  // namespace

template <class T>
std::unique_ptr<SinkholeModel<T>> model_from_checkpoint(const scene::SinkholeScene& scene, const std::string& file,
                                                        std::ostream& log) {
  CheckpointHead head;
  const auto in = open_checkpoint(scene, file, head);
  auto model = std::make_unique<SinkholeModel<T>>(scene, log, in.get());
  expect_end_of_checkpoint(*in, file);
  return model;
}
template std::unique_ptr<SinkholeModel<float>> model_from_checkpoint(const scene::SinkholeScene&, const std::string&,
                                                                     std::ostream&);
template std::unique_ptr<SinkholeModel<double>> model_from_checkpoint(const scene::SinkholeScene&, const std::string&,
                                                                      std::ostream&);

std::size_t remove_run_outputs(const std::string& dir) {
  static const std::set<std::string> files = {
      "timeseries.csv",   "profiles_column.csv", "profiles_across.csv", "grains.pvd",    "fluid.pvd",
      "run.pvd",          "scene.resolved.toml", "units.txt",           "summary.md",    "checkpoint.bin",
      "FAILED.txt",       "analysis.md",         "analysis.csv",        "surface.png",   "profile_at_t0.png",
      "space_time_column.png", "space_time_bonds.png", "space_time_breaks.png"};
  std::vector<fs::path> gone;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() ? (name == "failed_partial" || name == kept_run::folder)
                             : (files.count(name) || kept_run::frame_number(entry.path()) >= 0))
      gone.push_back(entry.path());
  }
  for (const fs::path& p : gone) fs::remove_all(p);
  return gone.size();
}

SinkholeRunResult run_sinkhole_scene(scene::SinkholeScene sc, const SinkholeRunOptions& opt, std::ostream& log) {
  return sc.precision == "float" ? run_model<float>(sc, opt, log) : run_model<double>(sc, opt, log);
}

}  // namespace suffosion::sim
