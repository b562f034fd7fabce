#pragma once
// The hexahedral mesh of a thin-walled axisymmetric shell: the cone on its shaft, or a plain
// tube for the tests. The wall follows an outer profile (radius, height) from the foundation up;
// the inner surface lies a wall thickness inside it, mitred at the profile's corners (the neck),
// so each segment of the profile is a layer of cells of its own. A cylindrical manifold round
// the axis is attached to every cell, face and edge: in cylindrical coordinates the cone's and
// the shaft's surfaces are straight lines, so refinement and the higher-order mapping stay on the
// true surfaces.
#include <deal.II/base/point.h>
#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

#include <vector>

namespace floe::structure
{
  struct StructureParameters;

  /// Boundary ids of the shell.
  namespace boundary
  {
    constexpr dealii::types::boundary_id wetted     = 0; ///< the outer (lateral) surface
    constexpr dealii::types::boundary_id inner      = 1;
    constexpr dealii::types::boundary_id foundation = 2; ///< the bottom end
    constexpr dealii::types::boundary_id top        = 3;
  } // namespace boundary

  /// An axisymmetric shell about the vertical axis through (centre_x, centre_y).
  struct ShellDescription
  {
    /// Outer surface (radius, height) [m], from the foundation upwards; at least two points.
    std::vector<dealii::Point<2>> outer_profile;
    std::vector<unsigned int>     cells_along;   ///< per segment of the profile
    double                        thickness;     ///< normal to the wall [m]
    unsigned int                  cells_around;
    unsigned int                  cells_through; ///< through the thickness
    double                        centre_x = 0.0, centre_y = 0.0;
  };

  /// Fills @p triangulation (empty) with the shell, boundary ids and manifold 0 (cylindrical).
  void make_shell_mesh(const ShellDescription &shell, dealii::Triangulation<3> &triangulation);

  /// The cone and shaft of the scene (profile from the foundation through the neck and the
  /// waterline to the top; cells along each segment from parameters.cell_length).
  ShellDescription cone_shell(const StructureParameters &parameters);
} // namespace floe::structure
