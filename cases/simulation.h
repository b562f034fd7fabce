#pragma once
// What a scene builds and a run advances: the DEM system with the structure's surface as its
// wall 0, the structure (none for an STL surface), and the loop that couples them.
#include "coupling/co_simulation.h"
#include "dem/system.h"
#include "structure/structure_model.h"

#include <memory>

namespace floe::cases
{
  struct Simulation
  {
    std::unique_ptr<dem::System>            system;
    std::unique_ptr<structure::Structure>   structure;
    std::unique_ptr<coupling::CoSimulation> loop;

    /// The wall that stands for the structure.
    const dem::TriangleMeshWall &wall() const { return loop->wall(); }
    /// The structure where it moves with the ice (elastic or modal), else nullptr.
    const structure::Structure *flexible_structure() const { return loop->flexible() ? structure.get() : nullptr; }
  };
} // namespace floe::cases
