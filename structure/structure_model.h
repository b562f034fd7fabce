#pragma once
// The structure as the coupling sees it: a wetted surface (a triangle mesh in the rest
// configuration) that takes loads at its vertices and returns the vertices' motion, in one of
// three modes behind one interface. `rigid` builds the cone's mesh and surface only, no
// finite-element system, and never advances: the coupling steps the DEM alone (the study's
// set-up), and a prescribed motion of the surface is the DEM wall's own. `elastic` is the full
// FE model integrated by HHT-alpha / Newmark; `modal` keeps the FE model's first modes. This
// header speaks Eigen only, so that its users compile without deal.II.
#include "structure/structure_parameters.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace floe::structure
{
  /// Energies of the structure [J].
  struct StructureEnergy
  {
    double kinetic       = 0.0;
    double strain        = 0.0;
    double external_work = 0.0; ///< work of the applied loads, as the structure integrated it
  };

  /// Set-up and running costs [s] and size.
  struct StructureCost
  {
    std::size_t   dofs    = 0; ///< of the time integration: the FE model's, or the modes kept (modal)
    std::size_t   fe_dofs = 0; ///< of the finite-element model
    double        assembly = 0.0, factorization = 0.0, modes = 0.0, steps = 0.0;
    unsigned long n_steps = 0;
  };

  class Structure
  {
  public:
    using Triangle = std::array<std::uint32_t, 3>;

    /// Builds the structure of @p parameters (checked first: throws ParameterError): the mesh
    /// and surface, and for elastic and modal the FE system and its modes.
    static std::unique_ptr<Structure> make(const StructureParameters &parameters);
    virtual ~Structure();

    /// Fixes the structural time step [s] (elastic: factorizes the effective matrix for it);
    /// once, before the first advance().
    virtual void set_time_step(double time_step);

    StructureMode mode() const { return mode_; }
    double        time_step() const { return time_step_; }
    double        time() const { return time_; }

    const std::vector<Eigen::Vector3d> &surface_vertices() const; ///< rest positions [m]
    const std::vector<Triangle>        &surface_triangles() const;
    std::size_t                         n_fe_cells() const;

    /// One structural step under the loads @p vertex_loads [N] (the force on the structure at
    /// each surface vertex), held over the step (the mean load of the DEM steps it spans), by the modal
    /// model and by Newmark / HHT alike.
    /// A rigid structure throws std::logic_error: nothing advances it.
    virtual void advance(const std::vector<Eigen::Vector3d> &vertex_loads);

    /// The surface vertices' displacement [m] and velocity [m/s] now (rigid: zero).
    virtual void surface_motion(std::vector<Eigen::Vector3d> &displacement,
                                std::vector<Eigen::Vector3d> &velocity) const;

    virtual StructureEnergy     energy() const { return {}; }
    /// [J], energy().external_work without the kinetic and strain energies' matrix products: the
    /// work of the loads so far, for an account kept every exchange.
    virtual double              external_work() const { return 0.0; }
    /// [Hz], of the structure as it runs: in water, with the added mass, where the scene has water.
    virtual std::vector<double> natural_frequencies() const { return {}; }
    /// [Hz], the lowest modes without the water's added mass (solved on their own: the k-th
    /// need not be the same mode as the k-th in water).
    virtual std::vector<double> natural_frequencies_in_air() const { return {}; }
    /// zeta [-] of each mode the structure keeps: Rayleigh's at the natural frequencies (elastic),
    /// or the modal model's own.
    virtual std::vector<double> damping_ratios() const { return {}; }
    virtual StructureCost       cost() const { return {}; }
    /// Writes the deformed structure with its stress (.vtu); false where there is nothing to
    /// write beyond the surface (rigid).
    virtual bool write_vtu(const std::string &file) const;
    /// Writes the natural mode shapes (.vtu); false where there are none (rigid).
    virtual bool write_modes(const std::string &file) const;

    /// Everything that evolves (time, motion, the loads' work), for a checkpoint; restore()
    /// takes it back into a structure built from the same parameters with the same time step
    /// (std::invalid_argument when the sizes do not fit).
    virtual std::vector<double> state() const { return {time_}; }
    virtual void                restore(const std::vector<double> &state);

  protected:
    struct Geometry; ///< the deal.II mesh, mapping and surface
    Structure(StructureMode mode, const StructureParameters &parameters);
    /// Throws std::logic_error unless set_time_step() was called.
    void require_time_step() const;

    StructureMode             mode_;
    double                    time_step_ = 0.0, time_ = 0.0;
    std::unique_ptr<Geometry> geometry_;
  };
} // namespace floe::structure
