#pragma once
// The linear elastic finite-element model of a solid (physics.md section 7): vector Q_p
// elements on a hexahedral mesh with the isoparametric mapping, the mass and stiffness matrices
// (Trilinos, through deal.II), the supports (a clamped boundary, or springs on it), a mass
// lumped on a boundary, the consistent map between surface points and the FE space, and the
// structure's VTK output (displacement, velocity, von Mises stress). It knows nothing of time
// stepping or of particles.
#include "structure/structure_parameters.h"
#include "structure/surface.h"

#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace floe::structure
{
  using FeVector = dealii::LinearAlgebra::distributed::Vector<double>;

  /// x^T A x (energies: v^T M v, u^T K u).
  double quadratic_form(const dealii::TrilinosWrappers::SparseMatrix &a, const FeVector &x);

  /// Water that moves with a boundary of the solid below the waterline, horizontally: per unit
  /// height density * pi r^2, r the boundary's distance from the vertical axis. On the boundary it
  /// is the areal mass density * r |n_h| / 2 (n_h the horizontal part of the unit normal), which
  /// integrates to that over every strip of a cylinder or a cone.
  struct AddedMass
  {
    dealii::types::boundary_id boundary;
    double                     density; ///< C_a rho_w outside, rho_w on a flooded inside [kg/m^3]
  };

  /// Where the solid is held, where extra mass sits, and the water round it.
  struct Supports
  {
    /// Boundary whose displacement is zero; invalid_boundary_id: none (a free solid).
    dealii::types::boundary_id clamped = dealii::numbers::invalid_boundary_id;
    /// Boundary on springs of stiffness spring_stiffness [Pa/m] in every direction.
    dealii::types::boundary_id springs          = dealii::numbers::invalid_boundary_id;
    double                     spring_stiffness = 0.0;
    /// Boundary carrying lumped_mass [kg], spread uniformly over its area.
    dealii::types::boundary_id mass_boundary = dealii::numbers::invalid_boundary_id;
    double                     lumped_mass   = 0.0;
    /// The wetted boundaries and the water's level and axis.
    std::vector<AddedMass> added_mass;
    double                 waterline = 0.0;                       ///< z [m]
    dealii::Point<2>       axis      = dealii::Point<2>(0.0, 0.0); ///< (x, y) of the vertical axis [m]
  };

  /// The sparse map P from FE coefficients to the displacement at given points (3 rows per
  /// point): motion at the points is P u, and forces at the points become the consistent nodal
  /// load P^T F. With vertices on the mapped surface and an isoparametric mapping, P^T preserves
  /// the total force and the total moment of the point forces exactly.
  struct SurfaceInterpolation
  {
    /// Nodes of point k: [offsets[k], offsets[k+1]); each node's x, y and z DoFs share the scalar
    /// shape function's value at the point, so a node is one entry, not three.
    std::vector<std::uint32_t>                                 offsets{0};
    std::vector<std::array<dealii::types::global_dof_index, 3>> node_dofs; ///< x, y, z
    std::vector<double>                                        values;    ///< shape-function value at the point

    std::size_t n_points() const { return offsets.size() - 1; }
    /// f += P^T F: adds the forces @p forces [N] at the points to the nodal load @p f.
    void add_point_forces(const std::vector<Eigen::Vector3d> &forces, FeVector &f) const;
    /// Motion at the points: @p at_points = P u.
    void evaluate(const FeVector &u, std::vector<Eigen::Vector3d> &at_points) const;
    /// Two fields in one pass over the entries: @p u_at_points = P u, @p v_at_points = P v.
    void evaluate(const FeVector &u, const FeVector &v, std::vector<Eigen::Vector3d> &u_at_points,
                  std::vector<Eigen::Vector3d> &v_at_points) const;

  private:
    /// P x for each of @p fields (the local entries of FE vectors; one process: all of them).
    template <std::size_t n_fields>
    void evaluate_fields(const std::array<const double *, n_fields> &fields,
                         const std::array<std::vector<Eigen::Vector3d> *, n_fields> &at_points) const;
  };

  class ElasticModel
  {
  public:
    /// Distributes Q_@p degree DoFs and assembles M and K. @p mapping must be of the same degree.
    ElasticModel(const dealii::Triangulation<3> &triangulation, const dealii::Mapping<3> &mapping,
                 unsigned int degree, const ElasticMaterial &material, const Supports &supports);

    dealii::types::global_dof_index n_dofs() const { return dof_handler_.n_dofs(); }
    const dealii::DoFHandler<3>          &dof_handler() const { return dof_handler_; }
    const dealii::Mapping<3>             &mapping() const { return mapping_; }
    const dealii::AffineConstraints<double> &constraints() const { return constraints_; }
    /// M: the solid's, the lumped mass's and the water's added mass (what the dynamics use).
    const dealii::TrilinosWrappers::SparseMatrix &mass_matrix() const { return mass_; }
    /// The water's part of M (zero on constrained DoFs); empty when the solid is in air.
    const dealii::TrilinosWrappers::SparseMatrix &added_mass_matrix() const { return added_mass_; }
    bool has_added_mass() const { return has_added_mass_; }
    const dealii::TrilinosWrappers::SparseMatrix &stiffness_matrix() const { return stiffness_; }
    FeVector make_vector() const; ///< zero, of size n_dofs
    double   assembly_seconds() const { return assembly_seconds_; }

    /// P for the given points of the solid.
    SurfaceInterpolation interpolation(const std::vector<SurfacePoint> &points) const;

    /// Total mass [kg]: rho times the volume, plus the lumped mass (the water's not included).
    double total_mass() const;

    /// Writes @p file (.vtu): displacement [m], velocity [m/s] and von Mises stress [Pa] on the
    /// curved cells.
    void write_vtu(const std::string &file, const FeVector &displacement, const FeVector &velocity) const;

    /// Writes @p file (.vtu) with one vector field per mode shape, mode_1_<f>Hz, ... (unit
    /// modal mass), for ParaView's Warp By Vector.
    void write_modes(const std::string &file, const std::vector<FeVector> &shapes,
                     const std::vector<double> &frequencies_hz) const;

  private:
    void assemble(const Supports &supports);

    const dealii::Mapping<3>         &mapping_;
    ElasticMaterial                   material_;
    dealii::FESystem<3>               fe_;
    dealii::DoFHandler<3>             dof_handler_;
    dealii::AffineConstraints<double> constraints_;
    dealii::TrilinosWrappers::SparseMatrix mass_, stiffness_, added_mass_;
    double                            lumped_mass_;
    bool                              has_added_mass_;
    double                            assembly_seconds_ = 0.0;
  };
} // namespace floe::structure
