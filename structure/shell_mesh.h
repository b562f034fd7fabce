#pragma once
// The hexahedral mesh of an axisymmetric body, thin-walled or solid: the cone on its shaft, or a
// plain tube or rod for the tests. The body follows an outer profile (radius, height) from the
// foundation up, each segment of the profile a layer of cells of its own.
// - Thin-walled: the inner surface lies a wall thickness inside the outer one, mitred at the
//   profile's corners (the neck). A cylindrical manifold round the axis is attached to every
//   cell, face and edge: in cylindrical coordinates the cone's and the shaft's surfaces are
//   straight lines, so refinement and the higher-order mapping stay on the true surfaces.
// - Solid: every horizontal section is a disk meshed as an O-grid, a square core of (n/4)^2 cells
//   and a ring of n cells round it (cells_through of them from the square to the surface); the
//   outer surface carries the cylindrical manifold, the interior is flat (the higher-order
//   mapping blends the curved faces into the cells).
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
    double                        thickness;     ///< normal to the wall [m]; unused when solid
    unsigned int                  cells_around;  ///< a multiple of 4 when solid
    unsigned int                  cells_through; ///< through the thickness (solid: the ring)
    bool                          solid = false;
    double                        centre_x = 0.0, centre_y = 0.0;
  };

  /// Fills @p triangulation (empty) with the body, its boundary ids (no `inner` when solid) and
  /// manifold 0 (cylindrical: every cell of a shell; the outer surface of a solid).
  void make_shell_mesh(const ShellDescription &shell, dealii::Triangulation<3> &triangulation);

  /// The cone and shaft of the scene (profile from the foundation through the neck and the
  /// waterline to the top; cells along each segment from parameters.cell_length).
  ShellDescription cone_shell(const StructureParameters &parameters);
} // namespace floe::structure
