#include "coupling/co_simulation.h"

#include "dem/input_error.h"

#include <chrono>
#include <cmath>
#include <string>

namespace floe::coupling
{
  namespace
  {
    /// Seconds since @p start.
    double
    since(const std::chrono::steady_clock::time_point start)
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } // namespace

  CoSimulation::CoSimulation(dem::System &system, const std::size_t wall_index,
                             structure::Structure &structure, const unsigned int steps_per_exchange)
    : system_(system)
    , wall_index_(wall_index)
    , structure_(structure)
    , steps_per_exchange_(steps_per_exchange)
  {
    dem::require_in_range("Structure/steps per exchange", steps_per_exchange, "", 1, dem::Bound::closed,
                          100000, dem::Bound::closed);
    const double window = steps_per_exchange * system.time_step();
    if (std::abs(structure.time_step() - window) > 1e-9 * window)
      throw dem::InputError("the structure's time step " + std::to_string(structure.time_step()) +
                            " s is not steps_per_exchange x the DEM's " + std::to_string(system.time_step()) + " s");
    rest_ = wall().vertices();
    if (rest_.size() != structure.surface_vertices().size())
      throw dem::InputError("the DEM's structure wall and the structure's surface differ in their vertices");
    if (structure.mode() == structure::StructureMode::rigid)
      return;
    load_sum_.assign(rest_.size(), dem::Vec3::Zero());
    average_load_ = load_sum_;
    structure.surface_motion(displacement_1_, velocity_1_);
    advance_structure(); // the first window's motion, under no load yet
  }

  const dem::TriangleMeshWall &
  CoSimulation::wall() const
  {
    return std::get<dem::TriangleMeshWall>(system_.walls().at(wall_index_));
  }

  dem::TriangleMeshWall &
  CoSimulation::mutable_wall()
  {
    return std::get<dem::TriangleMeshWall>(system_.walls().at(wall_index_));
  }

  void
  CoSimulation::advance_structure()
  {
    auto start = std::chrono::steady_clock::now();
    std::swap(displacement_0_, displacement_1_);
    std::swap(velocity_0_, velocity_1_);
    structure_.advance(average_load_);
    times_.structure += since(start);
    start = std::chrono::steady_clock::now();
    structure_.surface_motion(displacement_1_, velocity_1_);
    times_.mapping += since(start);
    if (++n_exchanges_ % std::max(1u, stability_check_steps / steps_per_exchange_) == 0)
      check_stability();
  }

  void
  CoSimulation::check_stability() const
  {
    const auto fail = [&](const std::string &what) {
      throw dem::InstabilityError("the coupled run became unstable at t = " + std::to_string(system_.time()) +
                                  " s: " + what + "; lower 'Structure/steps per exchange' (now " +
                                  std::to_string(steps_per_exchange_) + ") or 'Run/time step'");
    };
    for (std::size_t v = 0; v < displacement_1_.size(); ++v)
      if (!displacement_1_[v].allFinite() || !velocity_1_[v].allFinite())
        fail("the structure's motion is not finite");
    // The structure cannot hold more energy than the ice gave it, and the ice's work seen from
    // the two sides of the interface may differ by the lag of one window, not by its own size.
    const InterfaceEnergy e = energy();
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

  void
  CoSimulation::step()
  {
    if (structure_.mode() == structure::StructureMode::rigid)
      {
        // The mesh moves with its own (prescribed) velocity; the structure keeps the clock.
        const auto start = std::chrono::steady_clock::now();
        system_.step();
        times_.dem += since(start);
        if (++step_in_window_ == steps_per_exchange_)
          step_in_window_ = 0, structure_.advance(average_load_);
        return;
      }
    auto start = std::chrono::steady_clock::now();
    // The surface at the end of this DEM step, interpolated within the window.
    const double w = static_cast<double>(step_in_window_ + 1) / steps_per_exchange_;
    positions_.resize(rest_.size());
    velocities_.resize(rest_.size());
    for (std::size_t v = 0; v < rest_.size(); ++v)
      {
        positions_[v]  = rest_[v] + (1.0 - w) * displacement_0_[v] + w * displacement_1_[v];
        velocities_[v] = (1.0 - w) * velocity_0_[v] + w * velocity_1_[v];
      }
    mutable_wall().set_vertex_motion(positions_, velocities_);
    times_.mapping += since(start);

    start = std::chrono::steady_clock::now();
    system_.step();
    times_.dem += since(start);

    start = std::chrono::steady_clock::now();
    const std::vector<dem::Vec3> &loads = wall().vertex_loads();
    double power = 0.0;
    for (std::size_t v = 0; v < rest_.size(); ++v)
      {
        load_sum_[v] += loads[v];
        power += loads[v].dot(velocities_[v]);
      }
    work_dem_side_ += power * system_.time_step();
    times_.mapping += since(start);

    if (++step_in_window_ < steps_per_exchange_)
      return;
    for (std::size_t v = 0; v < rest_.size(); ++v)
      average_load_[v] = load_sum_[v] / steps_per_exchange_, load_sum_[v].setZero();
    step_in_window_ = 0;
    advance_structure();
  }

  void
  CoSimulation::archive_state(dem::StateArchive &archive)
  {
    archive.section("coupling", [&] {
      archive.same(steps_per_exchange_, "the DEM steps per exchange");
      archive.same(static_cast<int>(structure_.mode()), "the structure's mode (0 rigid, 1 elastic, 2 modal)");
      archive(step_in_window_);
      archive(n_exchanges_);
      for (std::vector<dem::Vec3> *v : {&load_sum_, &average_load_, &displacement_0_, &velocity_0_,
                                        &displacement_1_, &velocity_1_})
        archive(*v);
      archive(work_dem_side_);
      archive(times_);
      std::vector<double> structure_state = structure_.state();
      archive(structure_state);
      if (archive.reading())
        structure_.restore(structure_state);
    });
  }

  InterfaceEnergy
  CoSimulation::energy() const
  {
    const structure::StructureEnergy e = structure_.energy();
    InterfaceEnergy i;
    i.work_by_ice_dem_side       = work_dem_side_;
    i.work_by_ice_structure_side = e.external_work;
    i.structure_kinetic          = e.kinetic;
    i.structure_strain           = e.strain;
    i.structure_dissipated       = e.external_work - e.kinetic - e.strain;
    return i;
  }
} // namespace floe::coupling
