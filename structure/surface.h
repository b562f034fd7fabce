#pragma once
// The structure's wetted surface as the DEM sees it: a triangle mesh whose every vertex is a
// point of a finite-element face, given by its cell and its coordinates in the reference cell.
// Each wetted FE face is cut into s x s quadrilaterals in reference coordinates and each of those
// into two triangles, so the DEM mesh can be finer than the FE mesh while every vertex stays on
// the curved (mapped) FE surface. Because the vertices lie on the mapped surface and the mapping
// is isoparametric, a load split among a triangle's vertices and spread with the shape functions
// keeps the total force and moment exactly (see SurfaceInterpolation).
#include <deal.II/base/point.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace floe::structure
{
  /// A point on the structure: an active cell (its index in the triangulation's active cells)
  /// and the point's coordinates in that cell's reference cell.
  struct SurfacePoint
  {
    unsigned int     active_cell;
    dealii::Point<3> reference;
  };

  /// The triangle mesh of a boundary, in the undeformed configuration.
  struct SurfaceTriangulation
  {
    std::vector<Eigen::Vector3d>              vertices;  ///< [m]
    std::vector<std::array<std::uint32_t, 3>> triangles; ///< counter-clockwise seen from outside
    std::vector<unsigned int>                 fe_face_of_triangle; ///< index into fe_faces
    std::vector<SurfacePoint>                 vertex_points;       ///< per vertex
    /// The FE faces that carry triangles: (active cell index, face number in the cell).
    std::vector<std::pair<unsigned int, unsigned int>> fe_faces;
  };

  /// Triangulates the faces with @p boundary_id, each cut into @p subdivisions^2 quadrilaterals
  /// of two triangles; vertices shared between faces are merged.
  SurfaceTriangulation triangulate_boundary(const dealii::Triangulation<3> &triangulation,
                                            const dealii::Mapping<3>       &mapping,
                                            dealii::types::boundary_id      boundary_id,
                                            unsigned int                    subdivisions);
} // namespace floe::structure
