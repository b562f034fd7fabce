#include "coupling/interface_energy.h"

#include "dem/input_error.h"

#include <cmath>
#include <string>

namespace floe::coupling
{
  void
  InterfaceAccount::add_step(const std::vector<dem::Vec3> &vertex_loads,
                             const std::vector<dem::Vec3> &vertex_velocities, const double dt)
  {
    double power = 0.0;
    for (std::size_t v = 0; v < vertex_loads.size(); ++v)
      power += vertex_loads[v].dot(vertex_velocities[v]);
    work_dem_side_ += power * dt;
  }

  InterfaceEnergy
  InterfaceAccount::energy(const structure::Structure &structure) const
  {
    const structure::StructureEnergy e = structure.energy();
    InterfaceEnergy i;
    i.work_by_ice_dem_side       = work_dem_side_;
    i.work_by_ice_structure_side = e.external_work;
    i.structure_kinetic          = e.kinetic;
    i.structure_strain           = e.strain;
    i.structure_dissipated       = e.external_work - e.kinetic - e.strain;
    return i;
  }

  void
  InterfaceAccount::check(const structure::Structure &structure, const std::vector<dem::Vec3> &displacement,
                          const std::vector<dem::Vec3> &velocity, const double time,
                          const unsigned int steps_per_exchange) const
  {
    const auto fail = [&](const std::string &what) {
      throw dem::InstabilityError("the coupled run became unstable at t = " + std::to_string(time) + " s: " + what +
                                  "; lower 'Coupling/steps per exchange' (now " +
                                  std::to_string(steps_per_exchange) + ") or 'Run/time step'");
    };
    for (std::size_t v = 0; v < displacement.size(); ++v)
      if (!displacement[v].allFinite() || !velocity[v].allFinite())
        fail("the structure's motion is not finite");
    // The structure cannot hold more energy than the ice gave it, and the ice's work seen from
    // the two sides of the interface may differ by the lag of one window, not by its own size.
    const InterfaceEnergy e = energy(structure);
    const double held = e.structure_kinetic + e.structure_strain;
    if (held > 1.001 * e.work_by_ice_structure_side + energy_floor)
      fail("the structure holds " + std::to_string(held) + " J but was given " +
           std::to_string(e.work_by_ice_structure_side) + " J (energy growing without input)");
    const double work = std::max(std::abs(e.work_by_ice_dem_side), std::abs(e.work_by_ice_structure_side));
    if (std::abs(e.mismatch()) > 0.5 * work + energy_floor)
      fail("the ice's work on the structure is " + std::to_string(e.work_by_ice_dem_side) +
           " J seen from the DEM but " + std::to_string(e.work_by_ice_structure_side) +
           " J seen from the structure");
  }
} // namespace floe::coupling
