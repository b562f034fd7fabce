#include "structure/structure_model.h"

#include "structure/sparse_cholesky.h"

#include "structure/parameter_error.h"

#include "structure/elastic_model.h"
#include "structure/modal.h"
#include "structure/newmark.h"
#include "structure/shell_mesh.h"
#include "structure/surface.h"

#include <deal.II/base/timer.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/tria.h>

#include <stdexcept>

namespace floe::structure
{
  using namespace dealii;

  struct Structure::Geometry
  {
    explicit Geometry(const StructureParameters &parameters) : mapping(parameters.fe_degree)
    {
      make_shell_mesh(cone_shell(parameters), triangulation);
      surface = triangulate_boundary(triangulation, mapping, boundary::wetted, parameters.surface_subdivisions);
    }
    Triangulation<3>     triangulation;
    MappingQ<3>          mapping;
    SurfaceTriangulation surface;
  };

  Structure::Structure(const StructureMode mode, const StructureParameters &parameters)
    : mode_(mode)
    , geometry_(std::make_unique<Geometry>(parameters))
  {}

  void
  Structure::set_time_step(const double time_step)
  {
    if (time_step_ > 0.0)
      throw std::logic_error("the structure's time step is set once");
    check_parameter("structure time step (Coupling/steps per exchange x the DEM's Run/time step)", time_step, "s",
                    ValidRange::positive());
    time_step_ = time_step;
  }

  void
  Structure::require_time_step() const
  {
    if (time_step_ <= 0.0)
      throw std::logic_error("Structure::advance() before set_time_step()");
  }

  Structure::~Structure() = default;

  const std::vector<Eigen::Vector3d> &
  Structure::surface_vertices() const
  {
    return geometry_->surface.vertices;
  }

  const std::vector<Structure::Triangle> &
  Structure::surface_triangles() const
  {
    return geometry_->surface.triangles;
  }

  std::size_t
  Structure::n_fe_cells() const
  {
    return geometry_->triangulation.n_active_cells();
  }

  void
  Structure::advance(const std::vector<Eigen::Vector3d> &)
  {
    throw std::logic_error("a rigid structure does not advance: the coupling steps the DEM alone");
  }

  void
  Structure::surface_motion(std::vector<Eigen::Vector3d> &displacement, std::vector<Eigen::Vector3d> &velocity) const
  {
    displacement.assign(surface_vertices().size(), Eigen::Vector3d::Zero());
    velocity.assign(surface_vertices().size(), Eigen::Vector3d::Zero());
  }

  bool
  Structure::write_vtu(const std::string &) const
  {
    return false;
  }

  bool
  Structure::write_modes(const std::string &) const
  {
    return false;
  }

  void
  Structure::restore(const std::vector<double> &state)
  {
    if (state.empty())
      throw std::invalid_argument("an empty structure state");
    time_ = state.front();
  }

  namespace
  {
    /// What the elastic and the modal structure share: the FE model on the cone's mesh, its
    /// modes, Rayleigh damping fitted to them, and the map to the surface vertices.
    struct FiniteElementStructure
    {
      FiniteElementStructure(const Triangulation<3> &triangulation, const Mapping<3> &mapping,
                             const SurfaceTriangulation &surface, const StructureParameters &p)
        : model(triangulation, mapping, p.fe_degree, p.material, supports(p))
      {
        Timer timer;
        const SparseCholesky stiffness_inverse(model.stiffness_matrix());
        modes = compute_modes(model, std::max(2u, p.n_modes), ModeMass::in_water, &stiffness_inverse);
        frequencies_in_air =
          model.has_added_mass()
            ? compute_modes(model, std::max(2u, p.n_modes), ModeMass::in_air, &stiffness_inverse).frequencies_hz()
            : modes.frequencies_hz();
        mode_seconds = timer.wall_time();
        // The first two distinct frequencies: an axisymmetric structure's modes come in pairs.
        const std::vector<double> f = modes.frequencies_hz();
        double second = f[0];
        for (const double fk : f)
          if (fk > (1.0 + 1e-3) * f[0])
            {
              second = fk;
              break;
            }
        std::tie(mass_damping, stiffness_damping) = p.damping.coefficients(
          p.damping.frequency_1 > 0.0 ? p.damping.frequency_1 : f[0],
          p.damping.frequency_2 > 0.0 ? p.damping.frequency_2 : second);
        to_surface = model.interpolation(surface.vertex_points);
      }

      static Supports supports(const StructureParameters &p)
      {
        Supports s;
        if (p.foundation_stiffness > 0.0)
          s.springs = boundary::foundation, s.spring_stiffness = p.foundation_stiffness;
        else
          s.clamped = boundary::foundation;
        s.mass_boundary = boundary::top;
        s.lumped_mass   = p.top_mass;
        if (p.water.any())
          {
            s.added_mass.push_back({boundary::wetted, p.water.added_mass_coefficient * p.water.density});
            if (p.water.flooded)
              s.added_mass.push_back({boundary::inner, p.water.density});
            s.waterline = 0.0;
            s.axis      = Point<2>(p.cone.centre.x(), p.cone.centre.y());
          }
        return s;
      }

      void write_modes(const std::string &file) const
      {
        model.write_modes(file, modes.shapes, modes.frequencies_hz());
      }

      /// zeta_i = a / (2 omega_i) + b omega_i / 2 from the Rayleigh coefficients.
      std::vector<double> rayleigh_ratios(const std::vector<double> &omega) const
      {
        std::vector<double> zeta;
        for (const double w : omega)
          zeta.push_back(0.5 * mass_damping / w + 0.5 * stiffness_damping * w);
        return zeta;
      }

      ElasticModel         model;
      Modes                modes;
      std::vector<double>  frequencies_in_air; ///< [Hz]
      double               mode_seconds = 0.0, mass_damping = 0.0, stiffness_damping = 0.0;
      SurfaceInterpolation to_surface;
    };

    class ElasticStructure : public Structure
    {
    public:
      ElasticStructure(const StructureParameters &p)
        : Structure(StructureMode::elastic, p)
        , fe_(geometry_->triangulation, geometry_->mapping, geometry_->surface, p)
        , hht_alpha_(p.integration.hht_alpha)
        , load_(fe_.model.make_vector())
        , zero_(fe_.model.make_vector())
      {}

      void set_time_step(const double dt) override
      {
        Structure::set_time_step(dt);
        integrator_ = std::make_unique<NewmarkIntegrator>(fe_.model, dt, hht_alpha_, fe_.mass_damping,
                                                          fe_.stiffness_damping);
      }

      void advance(const std::vector<Eigen::Vector3d> &vertex_loads) override
      {
        require_time_step();
        Timer timer;
        load_ = 0.0;
        fe_.to_surface.add_point_forces(vertex_loads, load_);
        integrator_->advance(load_);
        time_ += time_step_;
        step_seconds_ += timer.wall_time();
        ++n_steps_;
      }

      void surface_motion(std::vector<Eigen::Vector3d> &displacement,
                          std::vector<Eigen::Vector3d> &velocity) const override
      {
        fe_.to_surface.evaluate(integrator_ ? integrator_->displacement() : zero_,
                                integrator_ ? integrator_->velocity() : zero_, displacement, velocity);
      }

      StructureEnergy energy() const override
      {
        if (!integrator_)
          return {};
        return {integrator_->kinetic_energy(), integrator_->strain_energy(), integrator_->external_work()};
      }
      double external_work() const override { return integrator_ ? integrator_->external_work() : 0.0; }
      std::vector<double> natural_frequencies() const override { return fe_.modes.frequencies_hz(); }
      std::vector<double> natural_frequencies_in_air() const override { return fe_.frequencies_in_air; }
      std::vector<double> damping_ratios() const override { return fe_.rayleigh_ratios(fe_.modes.omega); }
      bool write_modes(const std::string &file) const override
      {
        fe_.write_modes(file);
        return true;
      }
      StructureCost cost() const override
      {
        return {fe_.model.n_dofs(), fe_.model.n_dofs(), fe_.model.assembly_seconds(),
                integrator_ ? integrator_->factorization_seconds() : 0.0, fe_.mode_seconds, step_seconds_, n_steps_};
      }
      bool write_vtu(const std::string &file) const override
      {
        fe_.model.write_vtu(file, integrator_ ? integrator_->displacement() : zero_,
                            integrator_ ? integrator_->velocity() : zero_);
        return true;
      }

      std::vector<double> state() const override
      {
        require_time_step();
        std::vector<double> s = integrator_->state();
        s.insert(s.begin(), time_);
        return s;
      }
      void restore(const std::vector<double> &state) override
      {
        require_time_step();
        Structure::restore(state);
        integrator_->restore({state.begin() + 1, state.end()});
      }

    private:
      FiniteElementStructure             fe_;
      double                             hht_alpha_;
      std::unique_ptr<NewmarkIntegrator> integrator_;
      FeVector                           load_, zero_;
      double                 step_seconds_ = 0.0;
      unsigned long          n_steps_      = 0;
    };

    class ModalStructure : public Structure
    {
    public:
      ModalStructure(const StructureParameters &p)
        : Structure(StructureMode::modal, p)
        , fe_(geometry_->triangulation, geometry_->mapping, geometry_->surface, p)
        , omega_(kept(fe_.modes.omega, p.n_modes))
        , given_ratios_(p.modal_damping_ratios)
        , integrator_(omega_, ratios_for(omega_), 0.0)
        , modal_force_(omega_.size())
      {
        shapes_at_surface_.resize(omega_.size());
        for (std::size_t i = 0; i < omega_.size(); ++i)
          fe_.to_surface.evaluate(fe_.modes.shapes[i], shapes_at_surface_[i]);
      }

      void set_time_step(const double dt) override
      {
        Structure::set_time_step(dt);
        integrator_ = ModalIntegrator(omega_, ratios_for(omega_), dt);
      }

      void advance(const std::vector<Eigen::Vector3d> &vertex_loads) override
      {
        require_time_step();
        Timer timer;
        const std::vector<double> q_before = integrator_.coordinates();
        for (std::size_t i = 0; i < integrator_.n_modes(); ++i)
          {
            double f = 0.0;
            for (std::size_t v = 0; v < vertex_loads.size(); ++v)
              f += shapes_at_surface_[i][v].dot(vertex_loads[v]);
            modal_force_[i] = f;
          }
        integrator_.advance(modal_force_);
        for (std::size_t i = 0; i < integrator_.n_modes(); ++i)
          external_work_ += modal_force_[i] * (integrator_.coordinates()[i] - q_before[i]);
        time_ += time_step_;
        step_seconds_ += timer.wall_time();
        ++n_steps_;
      }

      void surface_motion(std::vector<Eigen::Vector3d> &displacement,
                          std::vector<Eigen::Vector3d> &velocity) const override
      {
        displacement.assign(surface_vertices().size(), Eigen::Vector3d::Zero());
        velocity.assign(surface_vertices().size(), Eigen::Vector3d::Zero());
        for (std::size_t i = 0; i < integrator_.n_modes(); ++i)
          for (std::size_t v = 0; v < displacement.size(); ++v)
            {
              displacement[v] += integrator_.coordinates()[i] * shapes_at_surface_[i][v];
              velocity[v] += integrator_.rates()[i] * shapes_at_surface_[i][v];
            }
      }

      StructureEnergy energy() const override
      {
        return {integrator_.kinetic_energy(), integrator_.strain_energy(), external_work_};
      }
      double external_work() const override { return external_work_; }
      std::vector<double> natural_frequencies() const override { return fe_.modes.frequencies_hz(); }
      std::vector<double> natural_frequencies_in_air() const override { return fe_.frequencies_in_air; }
      std::vector<double> damping_ratios() const override { return ratios_for(omega_); }
      bool write_modes(const std::string &file) const override
      {
        fe_.write_modes(file);
        return true;
      }
      StructureCost cost() const override
      {
        return {integrator_.n_modes(), fe_.model.n_dofs(), fe_.model.assembly_seconds(), 0.0, fe_.mode_seconds,
                step_seconds_, n_steps_};
      }
      bool write_vtu(const std::string &file) const override
      {
        FeVector u = fe_.model.make_vector(), v = fe_.model.make_vector();
        for (std::size_t i = 0; i < integrator_.n_modes(); ++i)
          {
            u.add(integrator_.coordinates()[i], fe_.modes.shapes[i]);
            v.add(integrator_.rates()[i], fe_.modes.shapes[i]);
          }
        fe_.model.write_vtu(file, u, v);
        return true;
      }

      /// time, the loads' work, q, q'.
      std::vector<double> state() const override
      {
        std::vector<double> s{time_, external_work_};
        s.insert(s.end(), integrator_.coordinates().begin(), integrator_.coordinates().end());
        s.insert(s.end(), integrator_.rates().begin(), integrator_.rates().end());
        return s;
      }
      void restore(const std::vector<double> &state) override
      {
        require_time_step();
        const std::size_t n = integrator_.n_modes();
        if (state.size() != 2 + 2 * n)
          throw std::invalid_argument("a modal structure state of another number of modes");
        Structure::restore(state);
        external_work_ = state[1];
        integrator_.restore({state.begin() + 2, state.begin() + 2 + n}, {state.begin() + 2 + n, state.end()});
      }

    private:
      static std::vector<double> kept(const std::vector<double> &omega, const unsigned int n)
      {
        return {omega.begin(), omega.begin() + std::min<std::size_t>(n, omega.size())};
      }
      /// The scene's ratio per mode (the last one repeated), or Rayleigh's where it gives none.
      std::vector<double> ratios_for(const std::vector<double> &omega) const
      {
        if (given_ratios_.empty())
          return fe_.rayleigh_ratios(omega);
        std::vector<double> zeta;
        for (std::size_t i = 0; i < omega.size(); ++i)
          zeta.push_back(given_ratios_[std::min(i, given_ratios_.size() - 1)]);
        return zeta;
      }

      FiniteElementStructure                    fe_;
      std::vector<double>                       omega_; ///< of the modes kept [rad/s]
      std::vector<double>                       given_ratios_; ///< Structure/modal damping ratios
      ModalIntegrator                           integrator_;
      std::vector<double>                       modal_force_;
      std::vector<std::vector<Eigen::Vector3d>> shapes_at_surface_; ///< [mode][vertex]
      double                                    external_work_ = 0.0, step_seconds_ = 0.0;
      unsigned long                             n_steps_ = 0;
    };
  } // namespace

  std::unique_ptr<Structure>
  Structure::make(const StructureParameters &parameters)
  {
    parameters.check();
    switch (parameters.mode)
      {
        case StructureMode::elastic:
          return std::make_unique<ElasticStructure>(parameters);
        case StructureMode::modal:
          return std::make_unique<ModalStructure>(parameters);
        case StructureMode::rigid:
          break;
      }
    return std::unique_ptr<Structure>(new Structure(StructureMode::rigid, parameters));
  }
} // namespace floe::structure
