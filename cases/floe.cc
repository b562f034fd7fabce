// floe: runs a scene of level ice drifting against the cone (rigid, elastic or modal) and writes
// what users read.
//
//   floe run   SCENE.prm [--set section/key=value ...] [-o DIR]
//   floe run   --restart DIR [--set "Run/end time=T"]
//   floe check SCENE.prm [--set section/key=value ...]
//
// A run writes a checkpoint (DIR/checkpoint.bin, atomically) every Run/checkpoint interval of
// simulated time and when it is interrupted (SIGINT, SIGTERM); --restart continues it from there
// to the same result as an uninterrupted run, every time-series row and frame once.
//
// `check` builds the scene and prints what the run will be, without running it. `run` writes
// into DIR (default out/<scene name>): scene.prm (the parameters used, every value), forces.csv
// (the force and moment on the structure against time), particles.pvd and surface.pvd (VTK
// series for ParaView: the ice with its bonds, the loaded surface with force per triangle),
// and summary.json; where the structure is elastic or modal also response.csv (motion at the
// waterline and the top, energies), structure.pvd (the deformed FE model with its stress) and
// modes.vtu (the natural mode shapes). An input error stops before anything is written; an
// unstable run stops with a message and keeps what it had written.
#include "cases/scene.h"
#include "dem/input_error.h"
#include "dem/output/time_series_writer.h"
#include "dem/output/vtk_writer.h"
#include "dem/wall/triangle_mesh_wall.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <omp.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

using namespace floe;
using dem::Vec3;

namespace
{
  struct CommandLine
  {
    std::string              command, scene_file, output;
    std::vector<std::string> overrides;
    bool                     restart = false; ///< continue the run in `output`
  };

  CommandLine
  parse_command_line(int argc, char **argv)
  {
    const std::string usage = "usage: floe run|check SCENE.prm [--set section/key=value ...] [-o DIR]"
                              " | floe run --restart DIR [--set \"Run/end time=T\"]";
    if (argc < 3)
      throw dem::InputError(usage);
    CommandLine c{argv[1], argv[2], "", {}};
    if (c.command != "run" && c.command != "check")
      throw dem::InputError("unknown command '" + c.command + "'; " + usage);
    int first_option = 3;
    if (c.scene_file == "--restart")
      {
        if (argc < 4 || c.command != "run")
          throw dem::InputError(usage);
        c.restart    = true;
        c.output     = argv[3];
        c.scene_file = (std::filesystem::path(c.output) / "scene.prm").string();
        first_option = 4;
      }
    for (int k = first_option; k < argc; ++k)
      {
        const std::string option = argv[k];
        if (k + 1 >= argc)
          throw dem::InputError("option '" + option + "' needs a value; " + usage);
        if (option == "--set")
          c.overrides.push_back(argv[++k]);
        else if (option == "-o" && !c.restart)
          c.output = argv[++k];
        else
          throw dem::InputError("unknown option '" + option + "'; " + usage);
      }
    for (const std::string &o : c.overrides)
      if (c.restart && o.rfind("Run/", 0) != 0)
        throw dem::InputError("override '" + o + "': a restart continues the run's own scene; only Run/... "
                              "(the end time, output intervals) may change");
    if (c.output.empty())
      c.output = "out/" + std::filesystem::path(c.scene_file).stem().string();
    return c;
  }

  /// Running max, min, mean and standard deviation of one force component.
  struct Statistics
  {
    double max = -HUGE_VAL, min = HUGE_VAL, sum = 0.0, sum_squares = 0.0;
    long   n = 0;
    void add(const double x)
    {
      max = std::max(max, x), min = std::min(min, x), sum += x, sum_squares += x * x, ++n;
    }
    double mean() const { return n ? sum / n : 0.0; }
    double std() const { return n ? std::sqrt(std::max(0.0, sum_squares / n - mean() * mean())) : 0.0; }
  };

  /// The measured speed of the bonded sheet on one core (README), for the expected run time.
  constexpr double measured_particle_steps_per_second = 6.0e6;

  void
  print_plan(const cases::Scene &scene, const cases::Simulation &simulation)
  {
    const dem::System &system = *simulation.system;
    const dem::TimeStepLimits &l = system.time_step_limits();
    const double steps = std::ceil(scene.run.end_time / system.time_step());
    std::printf("particles %zu, bonds %zu, structure triangles %zu\n", system.particles().size(),
                system.bonds().size(), simulation.wall().triangles().size());
    std::printf("time step %.4g s (limits: Rayleigh %.4g s, Hertz %.4g s, bond 2/omega %.4g s; "
                "bound %.4g s from the %s limit)\n",
                system.time_step(), l.rayleigh, l.hertz, l.bond, l.bound, l.binding.c_str());
    if (const structure::Structure *s = simulation.structure.get())
      {
        std::printf("structure: %s, %zu FE cells", structure::to_string(s->mode()).c_str(), s->n_fe_cells());
        if (s->mode() != structure::StructureMode::rigid)
          {
            std::printf(", %zu degrees of freedom, exchange every %u DEM steps\nnatural frequencies [Hz]:",
                        s->cost().dofs, simulation.loop->steps_per_exchange());
            for (const double f : s->natural_frequencies())
              std::printf(" %.4g", f);
          }
        std::printf("\n");
      }
    std::printf("steps %.0f for %.4g s simulated, %.3g particle-steps; memory %.1f MB; about %.0f s "
                "at %.3g particle-steps/s per core\n", steps, scene.run.end_time,
                steps * system.particles().size(), system.memory_bytes() / 1e6,
                steps * system.particles().size() / measured_particle_steps_per_second,
                measured_particle_steps_per_second);
  }

  /// The surface vertex nearest to @p point.
  std::size_t
  nearest_vertex(const std::vector<Vec3> &vertices, const Vec3 &point)
  {
    std::size_t best = 0;
    for (std::size_t v = 1; v < vertices.size(); ++v)
      if ((vertices[v] - point).squaredNorm() < (vertices[best] - point).squaredNorm())
        best = v;
    return best;
  }

  /// Wall-clock split of a run [s].
  struct Timings
  {
    double dem = 0.0, mapping = 0.0, structure = 0.0, output = 0.0, total = 0.0;
  };

  void
  write_summary(const std::filesystem::path &folder, const cases::Simulation &simulation,
                const Statistics (&force)[3], const Timings &time, const std::string &scene_file)
  {
    const dem::System &system = *simulation.system;
    std::ofstream json(folder / "summary.json");
    const double ps = static_cast<double>(system.particles().size()) * system.n_steps();
    json.precision(10);
    json << "{\n  \"scene\": \"" << scene_file << "\",\n  \"parameters_file\": \"scene.prm\",\n"
         << "  \"version\": \"floe 0.2.0, deal.II " << DEAL_II_PACKAGE_VERSION << "\",\n"
         << "  \"sign_convention\": \"force on the structure, global frame: +x the drift "
            "direction, +z up (a downward-breaking cone is pushed up: Fz > 0)\",\n"
         << "  \"particles\": " << system.particles().size() << ",\n"
         << "  \"bonds_initial\": " << system.n_bonds_initial() << ",\n"
         << "  \"bonds_broken\": " << system.broken_bonds().size() << ",\n"
         << "  \"steps\": " << system.n_steps() << ",\n  \"dt\": " << system.time_step() << ",\n"
         << "  \"simulated_time\": " << system.time() << ",\n"
         << "  \"wall_seconds\": " << time.total << ",\n"
         << "  \"particle_steps_per_second\": " << ps / time.total << ",\n"
         << "  \"lost_particles\": " << system.n_lost_particles() << ",\n  \"forces\": {";
    const char *names[] = {"Fx", "Fy", "Fz"};
    for (int k = 0; k < 3; ++k)
      json << (k ? ",\n" : "\n") << "    \"" << names[k] << "\": {\"max\": " << force[k].max
           << ", \"min\": " << force[k].min << ", \"mean\": " << force[k].mean()
           << ", \"std\": " << force[k].std() << "}";
    const dem::Energy ice = system.energy();
    json << "\n  },\n  \"energy\": {\n    \"ice_kinetic_J\": " << ice.translational + ice.rotational
         << ",\n    \"ice_bond_strain_J\": " << ice.bond << ",\n    \"ice_contact_J\": " << ice.contact;
    if (simulation.loop && simulation.structure->mode() != structure::StructureMode::rigid)
      {
        const coupling::InterfaceEnergy e = simulation.loop->energy();
        json << ",\n    \"work_by_ice_on_structure_dem_side_J\": " << e.work_by_ice_dem_side
             << ",\n    \"work_by_ice_on_structure_structure_side_J\": " << e.work_by_ice_structure_side
             << ",\n    \"interface_work_mismatch_J\": " << e.mismatch()
             << ",\n    \"structure_kinetic_J\": " << e.structure_kinetic
             << ",\n    \"structure_strain_J\": " << e.structure_strain
             << ",\n    \"structure_dissipated_J\": " << e.structure_dissipated
             << ",\n    \"balance\": \"work on the structure = its kinetic + strain energy + what "
                "damping dissipated; the mismatch is the interface's lag of one exchange\"";
      }
    json << "\n  },\n  \"structure\": {";
    if (const structure::Structure *s = simulation.structure.get())
      {
        const structure::StructureCost cost = s->cost();
        json << "\"mode\": \"" << structure::to_string(s->mode()) << "\", \"fe_cells\": " << s->n_fe_cells()
             << ", \"dofs\": " << cost.dofs << ", \"steps_per_exchange\": " << simulation.loop->steps_per_exchange()
             << ", \"assembly_s\": " << cost.assembly << ", \"factorization_s\": " << cost.factorization
             << ", \"modes_s\": " << cost.modes << ", \"natural_frequencies_hz\": [";
        const std::vector<double> f = s->natural_frequencies();
        for (std::size_t k = 0; k < f.size(); ++k)
          json << (k ? ", " : "") << f[k];
        json << "]";
      }
    else
      json << "\"mode\": \"rigid\", \"surface\": \"stl\"";
    json << "},\n  \"time_split_s\": {\"dem\": " << time.dem << ", \"mapping\": " << time.mapping
         << ", \"structure\": " << time.structure << ", \"output\": " << time.output << "}\n}\n";
  }

  /// The elastic structure's frames (deal.II .vtu files and their .pvd collection).
  class StructureFrames
  {
  public:
    explicit StructureFrames(const std::filesystem::path &folder) : folder_(folder)
    {
      std::filesystem::create_directories(folder_ / "structure");
    }
    void write(const structure::Structure &s, const double time)
    {
      const std::string name = "structure/structure_" + std::to_string(frames_.size()) + ".vtu";
      if (!s.write_vtu((folder_ / name).string()))
        return;
      frames_.emplace_back(time, name);
      const std::filesystem::path pvd = folder_ / "structure.pvd", partial = folder_ / "structure.pvd.part";
      {
        std::ofstream out(partial);
        dealii::DataOutBase::write_pvd_record(out, frames_);
      }
      std::filesystem::rename(partial, pvd);
    }

    std::vector<std::pair<double, std::string>> &frames() { return frames_; }

  private:
    std::filesystem::path                        folder_;
    std::vector<std::pair<double, std::string>> frames_;
  };

  /// What a run keeps besides the simulation's own state, for a checkpoint: the force
  /// statistics, the next output times, the rows of the time series and the wall time so far.
  struct Monitors
  {
    Statistics  force[3];
    double      next_frame = 0.0, next_force = 0.0, next_checkpoint = 0.0;
    std::size_t force_rows = 0, response_rows = 0;
    Timings     time;
  };

  /// A frame list (time, file) through the archive.
  void
  archive_frames(dem::StateArchive &archive, std::vector<std::pair<double, std::string>> &frames)
  {
    std::vector<double> times;
    for (const auto &frame : frames)
      times.push_back(frame.first);
    archive(times);
    frames.resize(times.size());
    for (std::size_t k = 0; k < frames.size(); ++k)
      {
        frames[k].first = times[k];
        archive(frames[k].second);
      }
  }

  /// The frame lists of the run's VTK series.
  struct FrameLists
  {
    std::vector<std::pair<double, std::string>> particles, surface, structure;
  };

  /// Writes or reads the part of a checkpoint that follows the DEM's state.
  void
  archive_run(dem::StateArchive &archive, cases::Simulation &simulation, Monitors &monitors, FrameLists &frames)
  {
    archive.section("run", [&] {
      archive(monitors);
      archive_frames(archive, frames.particles);
      archive_frames(archive, frames.surface);
      archive_frames(archive, frames.structure);
    });
    if (simulation.loop)
      simulation.loop->archive_state(archive);
  }

  const char *checkpoint_name = "checkpoint.bin";

  /// Writes DIR/checkpoint.bin through a temporary file and a rename: a checkpoint is whole or absent.
  void
  write_checkpoint(const std::filesystem::path &folder, cases::Simulation &simulation, Monitors &monitors,
                   FrameLists frames)
  {
    const std::filesystem::path partial = folder / (std::string(checkpoint_name) + ".part");
    {
      std::ofstream out(partial, std::ios::binary | std::ios::trunc);
      simulation.system->save_state(out);
      dem::StateArchive archive = dem::StateArchive::writer(out);
      archive_run(archive, simulation, monitors, frames);
      if (!out.flush())
        throw std::runtime_error("cannot write the checkpoint '" + partial.string() + "'");
    }
    std::filesystem::rename(partial, folder / checkpoint_name);
  }

  /// Reads DIR/checkpoint.bin into a simulation built from the run's scene.prm.
  void
  read_checkpoint(const std::filesystem::path &folder, cases::Simulation &simulation, Monitors &monitors,
                  FrameLists &frames)
  {
    std::ifstream in(folder / checkpoint_name, std::ios::binary);
    if (!in)
      throw dem::InputError("no checkpoint to restart from in '" + folder.string() + "'");
    simulation.system->load_state(in);
    dem::StateArchive archive = dem::StateArchive::reader(in);
    archive_run(archive, simulation, monitors, frames);
  }

  /// The signal that asked the run to stop (SIGINT, SIGTERM), or 0.
  volatile std::sig_atomic_t stop_signal = 0;
  extern "C" void
  on_stop_signal(int signal)
  {
    stop_signal = signal;
  }

  int
  run(const CommandLine &c)
  {
    dealii::ParameterHandler prm;
    const cases::Scene scene = cases::Scene::read(c.scene_file, c.overrides, prm);
    if (scene.run.threads > 0)
      omp_set_num_threads(scene.run.threads);
    cases::Simulation simulation = scene.build();
    dem::System &system = *simulation.system;
    print_plan(scene, simulation);
    if (c.command == "check")
      return 0;

    // Everything checked: from here on the run writes.
    const std::filesystem::path folder(c.output);
    Monitors   monitors;
    FrameLists frames;
    if (c.restart)
      {
        read_checkpoint(folder, simulation, monitors, frames);
        prm.print_parameters((folder / "scene.prm").string(), dealii::ParameterHandler::PRM);
        std::printf("restarting at t = %.6g s, step %llu\n", system.time(),
                    static_cast<unsigned long long>(system.n_steps()));
      }
    else
      {
        std::filesystem::create_directories(folder);
        prm.print_parameters((folder / "scene.prm").string(), dealii::ParameterHandler::PRM);
        monitors.next_checkpoint = scene.run.checkpoint_interval;
      }
    const auto series = [&](const std::string &name, const std::vector<std::string> &columns, std::size_t rows) {
      const std::string path = (folder / name).string();
      return std::make_unique<dem::TimeSeriesWriter>(c.restart ? dem::TimeSeriesWriter::resume(path, columns, rows)
                                                               : dem::TimeSeriesWriter(path, columns));
    };
    const auto forces = series("forces.csv", {"t_s", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm",
                                              "broken_bonds", "particles"}, monitors.force_rows);
    dem::VtkSeriesWriter particle_frames(folder, "particles"), surface_frames(folder, "surface");
    particle_frames.resume(frames.particles);
    surface_frames.resume(frames.surface);
    const structure::Structure *flexible =
      simulation.structure && simulation.structure->mode() != structure::StructureMode::rigid
        ? simulation.structure.get() : nullptr;
    std::unique_ptr<dem::TimeSeriesWriter> response;
    std::unique_ptr<StructureFrames> structure_frames;
    std::size_t at_waterline = 0, at_top = 0;
    if (flexible)
      {
        response = series("response.csv",
                          {"t_s", "waterline_ux_m", "waterline_uy_m", "waterline_uz_m", "waterline_vx_m_s",
                           "waterline_vy_m_s", "waterline_vz_m_s", "top_ux_m", "top_uy_m", "top_uz_m",
                           "kinetic_J", "strain_J", "work_by_ice_J"},
                          monitors.response_rows);
        structure_frames = std::make_unique<StructureFrames>(folder);
        structure_frames->frames() = frames.structure;
        flexible->write_modes((folder / "modes.vtu").string());
        // The probes: the ice side of the waterline and of the top ring.
        const structure::ConeGeometry &cone = scene.structure.model.cone;
        const Vec3 axis(cone.centre.x(), cone.centre.y(), 0.0);
        at_waterline = nearest_vertex(flexible->surface_vertices(), axis - Vec3(cone.radius_at(0.0), 0.0, 0.0));
        const double top = cone.height_above_waterline;
        at_top = nearest_vertex(flexible->surface_vertices(), axis + Vec3(-cone.radius_at(top), 0.0, top));
      }
    Statistics (&force)[3] = monitors.force;
    Timings &time = monitors.time;
    std::vector<Vec3> displacement, velocity;

    const auto write_frame = [&] {
      const dem::TriangleMeshWall &wall = simulation.wall();
      particle_frames.write_particles(system.time(), system.particles(), system.bonds());
      surface_frames.write_mesh(system.time(), wall.vertices(), wall.triangles(), wall.triangle_forces());
      if (structure_frames)
        structure_frames->write(*flexible, system.time());
    };
    const auto write_forces = [&] {
      const dem::TriangleMeshWall &wall = simulation.wall();
      const Vec3 f = wall.total_force(), m = wall.total_moment();
      forces->write_row({system.time(), f.x(), f.y(), f.z(), m.x(), m.y(), m.z(),
                         static_cast<double>(system.broken_bonds().size()),
                         static_cast<double>(system.particles().size())});
      for (int k = 0; k < 3; ++k)
        force[k].add(f[k]);
      if (!simulation.structure)
        return;
      // The surface's motion, once per row: for the check that no particle went through the
      // cone, and for response.csv.
      simulation.structure->surface_motion(displacement, velocity);
      double moved = 0.0;
      for (const Vec3 &u : displacement)
        moved = std::max(moved, u.norm());
      simulation.check_no_particle_inside(scene.structure.model.cone, moved);
      if (!response)
        return;
      const Vec3 &u = displacement[at_waterline], &v = velocity[at_waterline], &top = displacement[at_top];
      const coupling::InterfaceEnergy e = simulation.loop->energy();
      response->write_row({system.time(), u.x(), u.y(), u.z(), v.x(), v.y(), v.z(), top.x(), top.y(),
                           top.z(), e.structure_kinetic, e.structure_strain, e.work_by_ice_dem_side});
    };
    const auto checkpoint = [&] {
      forces->flush();
      if (response)
        response->flush();
      monitors.force_rows    = forces->n_rows();
      monitors.response_rows = response ? response->n_rows() : 0;
      write_checkpoint(folder, simulation, monitors,
                       {particle_frames.frames(), surface_frames.frames(),
                        structure_frames ? structure_frames->frames() : std::vector<std::pair<double, std::string>>{}});
    };
    const auto timed = [&](auto &&output) {
      const auto start = std::chrono::steady_clock::now();
      output();
      time.output += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };

    const double wall_before = time.total; // of the runs before a restart
    const auto start = std::chrono::steady_clock::now();
    auto last_progress = start;
    const auto elapsed = [&] {
      return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    if (!c.restart)
      {
        timed(write_frame);
        timed(write_forces);
        monitors.next_frame = scene.run.frame_interval, monitors.next_force = scene.run.force_interval;
      }
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    const std::uint64_t first_step = system.n_steps();
    int status = 0;
    try
      {
        while (system.time() < scene.run.end_time - 0.5 * system.time_step())
          {
            simulation.step();
            if (system.time() >= monitors.next_force - 1e-12)
              {
                timed(write_forces);
                monitors.next_force += scene.run.force_interval;
              }
            if (system.time() >= monitors.next_frame - 1e-12)
              {
                timed(write_frame);
                monitors.next_frame += scene.run.frame_interval;
              }
            if (scene.run.checkpoint_interval > 0.0 && system.time() >= monitors.next_checkpoint - 1e-12)
              {
                monitors.next_checkpoint += scene.run.checkpoint_interval;
                time.total = elapsed();
                timed(checkpoint);
              }
            if (stop_signal)
              {
                time.total = elapsed();
                timed(checkpoint);
                std::fprintf(stderr, "floe: interrupted at t = %.6g s (step %llu); checkpoint written: "
                                     "continue with floe run --restart %s\n", system.time(),
                             static_cast<unsigned long long>(system.n_steps()), folder.c_str());
                status = 128 + stop_signal;
                break;
              }
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - last_progress).count() > scene.run.progress_seconds)
              {
                last_progress = now;
                const double seconds = std::chrono::duration<double>(now - start).count();
                const double fraction = system.time() / scene.run.end_time;
                const double rate = system.particles().size() * static_cast<double>(system.n_steps() - first_step) / seconds;
                std::printf("t = %.4f s (%.1f %%), step %llu, %.3g particle-steps/s, broken bonds "
                            "%zu, lost %zu, about %.0f s left\n",
                            system.time(), 100 * fraction, static_cast<unsigned long long>(system.n_steps()), rate,
                            system.broken_bonds().size(), system.n_lost_particles(),
                            (scene.run.end_time - system.time()) / system.time_step() * system.particles().size() / rate);
                std::fflush(stdout);
              }
          }
      }
    catch (const dem::InstabilityError &e)
      {
        std::cerr << "floe: the run stopped: " << e.what() << "\nwhat was written so far is kept in "
                  << folder << '\n';
        status = 3;
      }
    forces->flush();
    if (response)
      response->flush();
    time.total = elapsed();
    if (simulation.loop)
      {
        const coupling::CouplingTimes &t = simulation.loop->times();
        time.dem = t.dem, time.mapping = t.mapping, time.structure = t.structure;
      }
    else
      time.dem = time.total - time.output;
    write_summary(folder, simulation, force, time, c.scene_file);
    std::printf("%s: %llu steps, %.4g s simulated in %.1f s wall (%.3g particle-steps/s); "
                "%zu bonds broken, %zu particles lost; output in %s\n", status ? "stopped" : "done",
                static_cast<unsigned long long>(system.n_steps()), system.time(), time.total,
                system.particles().size() * static_cast<double>(system.n_steps()) / time.total,
                system.broken_bonds().size(), system.n_lost_particles(), folder.c_str());
    std::printf("force on the structure [N]: Fx max %.3f mean %.3f std %.3f; Fz max %.3f mean %.3f\n",
                force[0].max, force[0].mean(), force[0].std(), force[2].max, force[2].mean());
    std::printf("time [s]: DEM %.2f, mapping %.2f, structure %.2f, output %.2f, total %.2f\n", time.dem,
                time.mapping, time.structure, time.output, time.total);
    if (flexible)
      {
        const coupling::InterfaceEnergy e = simulation.loop->energy();
        std::printf("energy [J]: work by the ice on the structure %.4g (DEM side) / %.4g (structure "
                    "side), structure kinetic %.4g + strain %.4g, dissipated %.4g\n",
                    e.work_by_ice_dem_side, e.work_by_ice_structure_side, e.structure_kinetic,
                    e.structure_strain, e.structure_dissipated);
      }
    return status;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1); // Trilinos, for the structure
  try
    {
      return run(parse_command_line(argc, argv));
    }
  catch (const dem::InputError &e)
    {
      std::cerr << "floe: input error: " << e.what() << '\n';
      return 2;
    }
  catch (const std::exception &e)
    {
      std::cerr << "floe: error: " << e.what() << '\n';
      return 1;
    }
}
