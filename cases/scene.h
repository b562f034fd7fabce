#pragma once
// A scene: every parameter of a run, by topic (run, ice, water, structure, coupling, analysis), and what
// it builds. read() takes a scene file (.prm, deal.II's ParameterHandler) and command-line
// overrides; build() turns the parameters into the simulation: the ice sheet and its DEM system,
// the structure (rigid, elastic or modal) with its surface as the DEM's wall, and the loop that
// couples them.
#include "cases/parameters/analysis_parameters.h"
#include "cases/parameters/ice_parameters.h"
#include "cases/parameters/run_parameters.h"
#include "cases/parameters/structure_parameters.h"
#include "cases/parameters/water_parameters.h"
#include "cases/simulation.h"
#include "coupling/coupling_parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace floe::cases
{
  struct Scene
  {
    RunParameters                run;
    IceParameters                ice;
    WaterParameters              water;
    StructureParameters          structure;
    coupling::CouplingParameters coupling;
    AnalysisParameters           analysis;

    /// Declares every parameter of a cone scene in @p prm (its defaults, ranges and documents).
    static void declare(dealii::ParameterHandler &prm);

    /// Declares every parameter in @p prm, reads @p file, then applies the "section/key=value"
    /// @p overrides. Throws dem::InputError (the structure's own checks: structure::ParameterError)
    /// naming the parameter on any bad value.
    static Scene read(const std::string &file, const std::vector<std::string> &overrides,
                      dealii::ParameterHandler &prm);

    /// Builds the simulation (DEM initialized: bonds formed, time step checked; the structure's
    /// FE system and modes where elastic or modal). The loop's phases are timed in @p timer,
    /// which must outlive the simulation.
    Simulation build(dealii::TimerOutput &timer) const;
  };
} // namespace floe::cases
