#pragma once
// What a scene builds and a run advances: the DEM system with the structure's surface as its
// wall 0, the structure (none for an STL surface), the loop that couples them, the inflow
// boundary that feeds the ice and the start-up ramp of its drift where the scene has them.
#include "coupling/co_simulation.h"
#include "dem/drift.h"
#include "dem/inflow.h"
#include "dem/system.h"
#include "structure/structure_model.h"

#include <memory>
#include <optional>

namespace floe::cases
{
  struct Simulation
  {
    std::unique_ptr<dem::System>            system;
    std::unique_ptr<structure::Structure>   structure;
    std::unique_ptr<coupling::CoSimulation> loop;
    std::optional<dem::Inflow>              inflow;
    std::optional<dem::DriftRamp>           ramp;

    /// One step of the loop, whose DEM step is the ramp's speeds for the step, the DEM's step,
    /// then the inflow's feed.
    void step()
    {
      loop->step([this] {
        if (ramp)
          ramp->drive(*system);
        system->step();
        if (inflow)
          inflow->feed(*system);
      });
    }

    /// The wall that stands for the structure.
    const dem::TriangleMeshWall &wall() const { return loop->wall(); }
    /// The structure where it moves with the ice (elastic or modal), else nullptr.
    const structure::Structure *flexible_structure() const { return loop->flexible() ? structure.get() : nullptr; }
  };
} // namespace floe::cases
