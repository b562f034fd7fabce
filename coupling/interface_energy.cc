#include "coupling/interface_energy.h"

#include "dem/input_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace floe::coupling
{
  namespace
  {
    std::string
    joules(const double energy)
    {
      char text[32];
      std::snprintf(text, sizeof text, "%.4g J", energy);
      return text;
    }
  } // namespace

  void
  InterfaceAccount::add_step(const std::vector<dem::Vec3> &vertex_loads,
                             const std::vector<dem::Vec3> &vertex_velocities, const double dt)
  {
    double power = 0.0;
    for (std::size_t v = 0; v < vertex_loads.size(); ++v)
      power += vertex_loads[v].dot(vertex_velocities[v]);
    work_dem_side_ += power * dt;
    work_in_window_ += power * dt;
  }

  void
  InterfaceAccount::end_window(const structure::Structure &structure)
  {
    const double structure_work = structure.external_work();
    const double structure_side = std::abs(structure_work - structure_work_);
    crossed_dem_side_ += std::abs(work_in_window_);
    crossed_structure_side_ += structure_side;
    if (work_in_window_ != 0.0 || structure_side != 0.0)
      ++loaded_windows_;
    structure_work_ = structure_work;
    work_in_window_ = 0.0;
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
                          const std::string &shorter_step) const
  {
    const auto fail = [&](const std::string &what) {
      throw dem::InstabilityError("the coupled run became unstable at t = " + std::to_string(time) + " s: " + what +
                                  "; " + shorter_step + " or 'Run/time step'");
    };
    for (std::size_t v = 0; v < displacement.size(); ++v)
      if (!displacement[v].allFinite() || !velocity[v].allFinite())
        fail("the structure's motion is not finite");
    // The structure cannot hold more energy than the ice gave it (beyond round-off), and the
    // ice's work seen from the two sides of the interface may differ by a window's lag, not by a
    // large share of what crossed.
    const InterfaceEnergy e    = energy(structure);
    const double          held = e.structure_kinetic + e.structure_strain;
    if (held > e.work_by_ice_structure_side + 1e-3 * crossed_structure_side_)
      fail("the structure holds " + joules(held) + " but was given " + joules(e.work_by_ice_structure_side) +
           " (energy growing without input)");
    if (loaded_windows_ < windows_before_judging)
      return;
    // Judged against the net work (the larger side's), or a share of what crossed where the ice's
    // net work is small beside it (a structure ringing against the ice, the first contact's lag).
    const double crossed = std::max(crossed_dem_side_, crossed_structure_side_);
    const double net     = std::max(std::abs(e.work_by_ice_dem_side), std::abs(e.work_by_ice_structure_side));
    const double judged  = std::max(net, crossed_share_judged * crossed);
    if (std::abs(e.mismatch()) > work_tolerance * judged)
      fail("the ice's work on the structure is " + joules(e.work_by_ice_dem_side) + " seen from the DEM but " +
           joules(e.work_by_ice_structure_side) + " seen from the structure: the interface " +
           (e.mismatch() < 0.0 ? "made " : "lost ") + joules(std::abs(e.mismatch())) + ", " +
           std::to_string(std::lround(100.0 * std::abs(e.mismatch()) / judged)) + " % of " +
           (judged == net ? "the net work, " + joules(net)
                          : "a quarter of the " + joules(crossed) + " that crossed it window by window") +
           " (at most " + std::to_string(std::lround(100 * work_tolerance)) +
           " % may): the exchange window is too long for the structure's response to the ice");
  }
} // namespace floe::coupling
