// floe: runs a scene of level ice drifting against the cone (rigid, elastic or modal) and writes
// what users read (README: "Running a scene").
//
//   floe run   SCENE.prm [--set section/key=value ...] [-o DIR] [--overwrite]
//   floe run   --restart DIR [--set "Run/end time=T"]
//   floe check SCENE.prm [--set section/key=value ...]
//   floe calibrate SCENE.prm --target-flexural-strength SIGMA [--tolerance T] [--set ...] [-o DIR]
//   floe report DIR [DIR ...] [-o DIR]
//   floe sweep SCENE.prm --vary "section/key=v1,v2,..." [--vary ...] [--grid] [--reference K]
//              [--set section/key=value ...] [-o DIR]
//   floe parameters [SCENE.prm] [--set ...]
//   floe --help | floe --version
// A scene's top-level entry `scene` says its kind: cone (the default) or four-point bending
// (cases/bending/bending_command.h).
//
// Exit status: 0 done; 1 an error of the program or the machine (a file that cannot be
// written); 2 an input error (nothing written); 3 the run became unstable (what it wrote is
// kept); 4 a calibration that did not converge; 128 + the signal when interrupted (a checkpoint
// written). A sweep exits with its first member's status that is not 0 (cases/sweep.h).
#include "cases/bending/bending_command.h"
#include "cases/command_line.h"
#include "cases/output_folder.h"
#include "cases/parameters/parameter_listing.h"
#include "cases/parameters/scene_kind.h"
#include "cases/report.h"
#include "cases/run.h"
#include "cases/sweep.h"
#include "dem/input_error.h"
#include "structure/parameter_error.h"

#include <deal.II/base/mpi.h>

#include <omp.h>

#include <iostream>

using namespace floe;

namespace
{
  int
  check_or_run(const cases::CommandLine &c)
  {
    if (cases::read_scene_kind(c.scene_file, c.overrides) == cases::SceneKind::four_point_bending)
      return cases::bending::run_bending_command(c);
    if (c.command == "calibrate")
      throw dem::InputError("floe calibrate takes a four-point bending scene ('set scene = four-point bending'); '" +
                            c.scene_file + "' is a cone scene");
    dealii::ParameterHandler prm;
    const cases::Scene scene = cases::Scene::read(c.scene_file, c.overrides, prm);
    if (scene.run.threads > 0)
      omp_set_num_threads(scene.run.threads);
    const bool clear = c.command == "run" && !c.restart && cases::output_folder_to_clear(c.output, c.overwrite);
    cases::Run run(scene, prm, {c.scene_file, c.output, c.restart});
    run.print_plan(c.converge_modes);
    if (clear)
      cases::clear_output_folder(c.output);
    return c.command == "check" ? 0 : run.run();
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1); // Trilinos, for the structure
  try
    {
      if (argc >= 2 && std::string(argv[1]) == "report")
        return cases::write_reports(argc - 2, argv + 2);
      const cases::CommandLine c = cases::parse_command_line(argc, argv);
      if (c.command == "help" || c.command == "version")
        {
          std::cout << (c.command == "help" ? cases::help_text() : cases::version_text() + "\n");
          return 0;
        }
      if (c.command == "parameters")
        {
          cases::print_parameters(c.scene_file, c.overrides, std::cout);
          return 0;
        }
      return c.command == "sweep" ? cases::run_sweep(c) : check_or_run(c);
    }
  catch (const std::exception &e)
    {
      // The DEM's and the structure's input errors: the scene asked for what cannot be.
      const bool input =
        dynamic_cast<const dem::InputError *>(&e) || dynamic_cast<const structure::ParameterError *>(&e);
      std::cerr << (input ? "floe: input error: " : "floe: error: ") << e.what() << '\n';
      return input ? 2 : 1;
    }
}
