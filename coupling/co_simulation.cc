#include "coupling/co_simulation.h"

#include <deal.II/base/timer.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace floe::coupling
{
  using dealii::TimerOutput;

  CoSimulation::CoSimulation(dem::System &system, const std::size_t wall_index, structure::Structure *structure,
                             const CouplingParameters &parameters, dealii::TimerOutput &timer)
    : system_(system)
    , wall_index_(wall_index)
    , structure_(structure && structure->mode() != structure::StructureMode::rigid ? structure : nullptr)
    , parameters_(parameters)
    , timer_(timer)
  {
    parameters_.check();
    if (structure && wall().vertices().size() != structure->surface_vertices().size())
      throw std::logic_error("the DEM's structure wall has " + std::to_string(wall().vertices().size()) +
                             " vertices, the structure's surface " +
                             std::to_string(structure->surface_vertices().size()));
    if (!structure_)
      return;
    structure_->set_time_step(parameters_.steps_per_exchange * system.time_step());
    stability_ = assess_coupling_stability(system, wall(), *structure_);
    if (parameters_.refuse_beyond_stability_bound)
      stability_.check(parameters_.steps_per_exchange);
    map_.emplace(wall().vertices());
    structure_->surface_motion(displacement_, velocity_);
    map_->begin_window(displacement_, velocity_);
    advance_structure(map_->window_mean_load(1)); // the first window's motion, under no load yet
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
  CoSimulation::step()
  {
    if (structure_)
      step_flexible();
    else
      {
        TimerOutput::Scope scope(timer_, "dem");
        system_.step();
      }
  }

  // One DEM step with the surface at the window's interpolated motion; the vertex loads go to
  // the window's sum and the DEM side of the energy account; at the window's end the structure
  // advances under their mean.
  void
  CoSimulation::step_flexible()
  {
    const unsigned int n = parameters_.steps_per_exchange;
    {
      TimerOutput::Scope scope(timer_, "mapping");
      map_->motion_at(static_cast<double>(step_in_window_ + 1) / n, positions_, velocities_);
      mutable_wall().set_vertex_motion(positions_, velocities_);
    }
    {
      TimerOutput::Scope scope(timer_, "dem");
      system_.step();
    }
    {
      TimerOutput::Scope scope(timer_, "mapping");
      map_->add_loads(wall().vertex_loads());
      account_.add_step(wall().vertex_loads(), velocities_, system_.time_step());
    }
    if (++step_in_window_ < n)
      return;
    step_in_window_ = 0;
    advance_structure(map_->window_mean_load(n));
  }

  void
  CoSimulation::advance_structure(const std::vector<dem::Vec3> &load)
  {
    {
      TimerOutput::Scope scope(timer_, "structure");
      structure_->advance(load);
    }
    account_.end_window(*structure_);
    {
      TimerOutput::Scope scope(timer_, "mapping");
      structure_->surface_motion(displacement_, velocity_);
      map_->begin_window(displacement_, velocity_);
    }
    if (++n_exchanges_ % std::max(1u, stability_check_steps / parameters_.steps_per_exchange) == 0)
      account_.check(*structure_, displacement_, velocity_, system_.time(), parameters_.steps_per_exchange);
  }

  void
  CoSimulation::archive_state(dem::StateArchive &archive)
  {
    archive.section("coupling", [&] {
      archive.same(parameters_.steps_per_exchange, "the DEM steps per exchange");
      archive.same(flexible(), "a flexible structure (0 rigid, 1 elastic or modal)");
      if (!structure_)
        return;
      archive.same(static_cast<int>(structure_->mode()), "the structure's mode (0 rigid, 1 elastic, 2 modal)");
      archive(step_in_window_);
      archive(n_exchanges_);
      map_->archive_state(archive);
      account_.archive_state(archive);
      std::vector<double> structure_state = structure_->state();
      archive(structure_state);
      if (archive.reading())
        structure_->restore(structure_state);
    });
  }

  InterfaceEnergy
  CoSimulation::energy() const
  {
    return structure_ ? account_.energy(*structure_) : InterfaceEnergy{};
  }
} // namespace floe::coupling
