// floe-structure-bench: the cost of the flexible structure's step, alone, on the default cone
// (StructureParameters' defaults: the study's cone and shaft, steel, 16 cells round, Q2), so that
// a change to the integrator, the solver or the surface map is measured before and after in one
// run, away from the DEM's noise.
//
//   floe-structure-bench [--mode elastic|modal] [--steps N] [--dt SECONDS]
//
// Each step is what the coupling asks of the structure once per exchange: advance() under a load
// on every wetted vertex, then surface_motion(). The loads are a fixed pseudo-random field
// (about 1 N per vertex), scaled by a slow sine so that the motion does not settle. Prints one line:
//   mode=M dofs=N vertices=V steps=S advance_ms=A motion_ms=B setup_s=C
#include "structure/structure_model.h"

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

using namespace floe::structure;

namespace
{
  struct Options
  {
    StructureMode mode  = StructureMode::elastic;
    long          steps = 2000;
    double        dt    = 9.0e-6; // [s]: the study scene's DEM step
  };

  Options
  parse(int argc, char **argv)
  {
    Options options;
    for (int i = 1; i < argc; ++i)
      {
        const std::string flag = argv[i];
        if (i + 1 >= argc)
          throw std::invalid_argument("option '" + flag + "' needs a value");
        const std::string value = argv[++i];
        if (flag == "--mode")
          options.mode = parse_structure_mode(value);
        else if (flag == "--steps")
          options.steps = std::stol(value);
        else if (flag == "--dt")
          options.dt = std::stod(value);
        else
          throw std::invalid_argument("unknown option '" + flag + "'; see the head of bench/structure_bench.cc");
      }
    if (options.mode == StructureMode::rigid || options.steps < 1 || !(options.dt > 0.0))
      throw std::invalid_argument("--mode must be elastic or modal, --steps >= 1, --dt > 0");
    return options;
  }

  double
  seconds_since(const std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1); // Trilinos, for the structure
  try
    {
      const Options options = parse(argc, argv);
      StructureParameters parameters;
      parameters.mode = options.mode;
      const auto setup_start = std::chrono::steady_clock::now();
      std::unique_ptr<Structure> structure = Structure::make(parameters);
      structure->set_time_step(options.dt);
      const double setup = seconds_since(setup_start);

      const std::size_t n = structure->surface_vertices().size();
      std::mt19937 random(7);
      std::normal_distribution<double> unit(0.0, 1.0);
      std::vector<Eigen::Vector3d> pattern(n), loads(n), displacement, velocity;
      for (Eigen::Vector3d &f : pattern)
        f = Eigen::Vector3d(unit(random), unit(random), unit(random));

      double advance = 0.0, motion = 0.0;
      for (long step = 0; step < options.steps; ++step)
        {
          const double scale = std::sin(2.0 * M_PI * 2.0 * step * options.dt); // 2 Hz
          for (std::size_t k = 0; k < n; ++k)
            loads[k] = scale * pattern[k];
          auto start = std::chrono::steady_clock::now();
          structure->advance(loads);
          advance += seconds_since(start);
          start = std::chrono::steady_clock::now();
          structure->surface_motion(displacement, velocity);
          motion += seconds_since(start);
        }
      std::printf("mode=%s dofs=%zu vertices=%zu steps=%ld advance_ms=%.4g motion_ms=%.4g setup_s=%.3g "
                  "check_u=%.6e\n",
                  to_string(options.mode).c_str(), structure->cost().dofs, n, options.steps,
                  1e3 * advance / options.steps, 1e3 * motion / options.steps, setup,
                  displacement.empty() ? 0.0 : displacement[n / 2].norm());
      return 0;
    }
  catch (const std::exception &error)
    {
      std::fprintf(stderr, "floe-structure-bench: %s\n", error.what());
      return 1;
    }
}
