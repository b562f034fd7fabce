#include "coupling/co_simulation.h"

#include <deal.II/base/timer.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace floe::coupling
{
  using dealii::TimerOutput;

  namespace
  {
    /// The surface's motion as the implicit exchange's unknown: every vertex's displacement [m],
    /// then its velocity times the @p window [m], so that both weigh alike in the residual.
    Eigen::VectorXd
    pack(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity, const double window)
    {
      const std::size_t n = displacement.size();
      Eigen::VectorXd   motion(6 * n);
      for (std::size_t v = 0; v < n; ++v)
        {
          motion.segment<3>(3 * v)       = displacement[v];
          motion.segment<3>(3 * (n + v)) = window * velocity[v];
        }
      return motion;
    }

    void
    unpack(const Eigen::VectorXd &motion, const double window, std::vector<dem::Vec3> &displacement,
           std::vector<dem::Vec3> &velocity)
    {
      const std::size_t n = motion.size() / 6;
      displacement.resize(n), velocity.resize(n);
      for (std::size_t v = 0; v < n; ++v)
        {
          displacement[v] = motion.segment<3>(3 * v);
          velocity[v]     = motion.segment<3>(3 * (n + v)) / window;
        }
    }
  } // namespace

  CoSimulation::CoSimulation(dem::System &system, const std::size_t wall_index, structure::Structure *structure,
                             const CouplingParameters &parameters, dealii::TimerOutput &timer)
    : system_(system)
    , wall_index_(wall_index)
    , structure_(structure && structure->mode() != structure::StructureMode::rigid ? structure : nullptr)
    , parameters_(parameters)
    , timer_(timer)
    , relaxation_(parameters.implicit_initial_relaxation)
  {
    parameters_.check();
    if (structure && wall().vertices().size() != structure->surface_vertices().size())
      throw std::logic_error("the DEM's structure wall has " + std::to_string(wall().vertices().size()) +
                             " vertices, the structure's surface " +
                             std::to_string(structure->surface_vertices().size()));
    if (!structure_)
      return;
    structure_->set_time_step(parameters_.steps_per_structure_step() * system.time_step());
    stability_ = assess_coupling_stability(system, wall(), *structure_);
    if (parameters_.refuse_beyond_stability_bound)
      stability_.check(parameters_.steps_per_exchange, implicit(), parameters_.structure_substeps);
    map_.emplace(wall().vertices(), parameters_.structure_substeps);
    structure_->surface_motion(displacement_, velocity_);
    if (implicit())
      map_->begin_window_at(displacement_, velocity_);
    else
      {
        map_->begin_window(displacement_, velocity_);
        advance_structure(map_->window_mean_loads(1).front()); // the first window's motion, under no load yet
      }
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
    step([this] { system_.step(); });
  }

  void
  CoSimulation::step(const DemStep &dem_step)
  {
    if (!structure_)
      {
        TimerOutput::Scope scope(timer_, "dem");
        dem_step();
        return;
      }
    if (implicit() && step_in_window_ == 0)
      iterate_window(dem_step);
    step_in_window(dem_step);
    if (++step_in_window_ < parameters_.steps_per_exchange)
      return;
    step_in_window_ = 0;
    if (implicit())
      end_implicit_window();
    else
      advance_structure(map_->window_mean_loads(parameters_.steps_per_exchange).front());
  }

  void
  CoSimulation::step_in_window(const DemStep &dem_step)
  {
    {
      TimerOutput::Scope scope(timer_, "mapping");
      map_->motion_at(step_in_window_ + 1, parameters_.steps_per_exchange, positions_, velocities_);
      mutable_wall().set_vertex_motion(positions_, velocities_);
    }
    {
      TimerOutput::Scope scope(timer_, "dem");
      dem_step();
    }
    TimerOutput::Scope scope(timer_, "mapping");
    map_->add_loads(wall().vertex_loads(), step_in_window_ + 1, parameters_.steps_per_exchange);
    account_.add_step(wall().vertex_loads(), velocities_, system_.time_step());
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
    check_stability();
  }

  void
  CoSimulation::check_stability()
  {
    if (++n_exchanges_ % std::max(1u, stability_check_steps / parameters_.steps_per_exchange) == 0)
      account_.check(*structure_, displacement_, velocity_, system_.time(), shorter_step());
  }

  std::string
  CoSimulation::shorter_step() const
  {
    const std::string n = std::to_string(parameters_.steps_per_exchange);
    if (parameters_.structure_substeps == 1)
      return "lower 'Coupling/steps per exchange' (now " + n + ")";
    return "raise 'Coupling/structure substeps' (now " + std::to_string(parameters_.structure_substeps) +
           ", dividing 'Coupling/steps per exchange' = " + n + ") or lower the steps per exchange";
  }

  std::size_t
  CoSimulation::packed_size() const
  {
    return 6 * wall().vertices().size();
  }

  Eigen::VectorXd
  CoSimulation::answer_to(const std::vector<std::vector<dem::Vec3>> &loads, const std::vector<double> &start)
  {
    const std::size_t one = packed_size();
    Eigen::VectorXd   answer(one * loads.size());
    for (std::size_t j = 0; j < loads.size(); ++j)
      {
        {
          TimerOutput::Scope scope(timer_, "structure");
          structure_->advance(loads[j]);
        }
        TimerOutput::Scope scope(timer_, "mapping");
        structure_->surface_motion(displacement_, velocity_);
        answer.segment(j * one, one) = pack(displacement_, velocity_, structure_->time_step());
      }
    TimerOutput::Scope scope(timer_, "mapping");
    answered_state_ = structure_->state();
    structure_->restore(start);
    return answer;
  }

  void
  CoSimulation::set_guess(const Eigen::VectorXd &guess)
  {
    const std::size_t one = packed_size();
    for (unsigned int j = 0; j < parameters_.structure_substeps; ++j)
      {
        unpack(guess.segment(j * one, one), structure_->time_step(), displacement_, velocity_);
        map_->set_substep_end(j, displacement_, velocity_);
      }
  }

  // The fixed point of one window: the guess x~ of the surface's motion at the end of each of
  // its substeps (one: at the window's end) the DEM runs against, and the structure's answer x,
  // substep by substep under each one's mean load. The first guess is the explicit exchange's
  // (the structure under the last substep's load); the residual is judged against the surface's
  // motion over the window (x less its start). A window not converged in the iterations allowed
  // takes the guess with the smallest residual; the structure's answer to it is kept for the
  // window's end.
  void
  CoSimulation::iterate_window(const DemStep &dem_step)
  {
    const unsigned int        n     = parameters_.steps_per_exchange;
    const std::vector<double> start = structure_->state();
    const InterfaceAccount    account_at_start = account_;
    {
      TimerOutput::Scope scope(timer_, "mapping");
      window_start_.str(std::string());
      window_start_.clear();
      system_.save_state(window_start_);
    }
    // The DEM and the account back at the window's start, and what to change when it fails.
    const auto back_to_start = [&] {
      TimerOutput::Scope scope(timer_, "mapping");
      window_start_.seekg(0);
      system_.load_state(window_start_);
      account_ = account_at_start;
    };
    const auto what_to_change = [&] {
      return "lower 'Coupling/implicit initial relaxation' (now " +
             std::to_string(parameters_.implicit_initial_relaxation) + "), or " + shorter_step();
    };
    const unsigned int    substeps = parameters_.structure_substeps, substep_steps = n / substeps;
    const Eigen::VectorXd at_start =
      pack(map_->start_displacement(), map_->start_velocity(), structure_->time_step()).replicate(substeps, 1);
    Eigen::VectorXd guess =
                      answer_to(std::vector<std::vector<dem::Vec3>>(substeps, map_->last_mean_load()), start),
                    best = guess;
    double          best_residual = HUGE_VAL;
    relaxation_.begin_window();
    unsigned int iteration = 0;
    while (true)
      {
        set_guess(guess);
        try
          {
            for (step_in_window_ = 0; step_in_window_ < n; ++step_in_window_)
              step_in_window(dem_step);
          }
        catch (const dem::InstabilityError &e)
          {
            // back to the window's start, so that what the run writes is a whole state
            step_in_window_ = 0;
            map_->clear_loads();
            back_to_start();
            throw dem::InstabilityError(std::string(e.what()) + " (in iteration " + std::to_string(iteration + 1) +
                                        " of the implicit exchange's window from t = " +
                                        std::to_string(system_.time()) +
                                        " s, against a relaxed guess of the surface's motion: " + what_to_change() +
                                        ")");
          }
        step_in_window_ = 0;
        const Eigen::VectorXd answer = answer_to(map_->window_mean_loads(substep_steps), start);
        back_to_start();
        ++iteration;
        if (!answer.allFinite())
          throw dem::InstabilityError("the implicit exchange diverged at t = " + std::to_string(system_.time()) +
                                      " s: the structure's motion is not finite after " + std::to_string(iteration) +
                                      " iterations of the window; " + what_to_change());
        const double motion   = (answer - at_start).norm();
        const double residual = (answer - guess).norm() / std::max(motion, 1e-12 * answer.norm() + 1e-300);
        if (residual < best_residual)
          best_residual = residual, best = guess, window_end_state_ = answered_state_;
        if (residual <= parameters_.implicit_tolerance || iteration >= parameters_.implicit_max_iterations)
          break;
        guess = relaxation_.next_input(guess, answer);
      }
    set_guess(best);
    ++iterations_.windows;
    iterations_.iterations += iteration;
    iterations_.most_in_a_window = std::max(iterations_.most_in_a_window, iteration);
    iterations_.largest_residual = std::max(iterations_.largest_residual, best_residual);
    if (best_residual > parameters_.implicit_tolerance)
      ++iterations_.not_converged;
  }

  // The last pass ran against the guess whose answer was kept: the same DEM steps, the same load,
  // so the structure takes that answer's state instead of advancing again.
  void
  CoSimulation::end_implicit_window()
  {
    map_->window_mean_loads(parameters_.steps_per_structure_step());
    structure_->restore(window_end_state_);
    account_.end_window(*structure_);
    {
      TimerOutput::Scope scope(timer_, "mapping");
      structure_->surface_motion(displacement_, velocity_);
      map_->begin_window_at(displacement_, velocity_);
    }
    check_stability();
  }

  std::string
  CoSimulation::describe() const
  {
    const std::string bound =
      stability_.describe(parameters_.steps_per_exchange, implicit(), parameters_.structure_substeps);
    if (!implicit())
      return bound;
    const unsigned int k = parameters_.structure_substeps;
    char               numbers[3][32];
    std::snprintf(numbers[0], sizeof numbers[0], "%u", parameters_.steps_per_exchange);
    std::snprintf(numbers[1], sizeof numbers[1], "%.3g", parameters_.implicit_tolerance);
    std::snprintf(numbers[2], sizeof numbers[2], "%.3g", parameters_.implicit_initial_relaxation);
    const std::string in_substeps = k > 1 ? " in " + std::to_string(k) + " structural steps" : "";
    return "coupling: implicit exchange every " + std::string(numbers[0]) + " DEM steps" + in_substeps +
           ", each window repeated until the surface's motion at " + (k > 1 ? "their ends" : "its end") +
           " agrees with the structure's answer within " + numbers[1] +
           " of its motion over the window (at most " + std::to_string(parameters_.implicit_max_iterations) +
           " iterations; Aitken's relaxation from " + numbers[2] +
           "); of the explicit exchange's bound it keeps the window's and the mode's parts" +
           (k > 1 ? " on each structural step" : "") + ", not the added mass's: " + bound.substr(bound.find(':') + 2);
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
      archive.same(static_cast<int>(parameters_.exchange), "the exchange (0 explicit, 1 implicit)");
      archive.same(parameters_.structure_substeps, "the structural steps a window (Coupling/structure substeps)");
      archive(step_in_window_);
      archive(n_exchanges_);
      map_->archive_state(archive);
      account_.archive_state(archive);
      std::vector<double> structure_state = structure_->state();
      archive(structure_state);
      if (archive.reading())
        structure_->restore(structure_state);
      if (!implicit())
        return;
      archive(iterations_.windows);
      archive(iterations_.iterations);
      archive(iterations_.not_converged);
      archive(iterations_.most_in_a_window);
      archive(iterations_.largest_residual);
      relaxation_.archive_state(archive);
      archive(window_end_state_);
    });
  }

  InterfaceEnergy
  CoSimulation::energy() const
  {
    return structure_ ? account_.energy(*structure_) : InterfaceEnergy{};
  }
} // namespace floe::coupling
