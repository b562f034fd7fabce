#include "structure/surface.h"

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <tuple>

namespace floe::structure
{
  namespace
  {
    /// Merges points that coincide up to a tolerance: a grid of cells of the tolerance's size,
    /// searched in the 27 cells round a point.
    class PointMerger
    {
    public:
      explicit PointMerger(double tolerance) : tolerance_(tolerance) {}

      /// The index of @p x if a point within the tolerance was seen, else a new index.
      std::uint32_t index_of(const Eigen::Vector3d &x, std::vector<Eigen::Vector3d> &points)
      {
        const Key key = key_of(x);
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz)
              {
                const auto range = bins_.equal_range({std::get<0>(key) + dx, std::get<1>(key) + dy,
                                                      std::get<2>(key) + dz});
                for (auto it = range.first; it != range.second; ++it)
                  if ((points[it->second] - x).norm() < tolerance_)
                    return it->second;
              }
        const auto index = static_cast<std::uint32_t>(points.size());
        points.push_back(x);
        bins_.insert({key, index});
        return index;
      }

    private:
      using Key = std::tuple<long, long, long>;
      Key key_of(const Eigen::Vector3d &x) const
      {
        return {std::lround(x.x() / tolerance_), std::lround(x.y() / tolerance_),
                std::lround(x.z() / tolerance_)};
      }
      double                             tolerance_;
      std::multimap<Key, std::uint32_t> bins_;
    };

    /// The reference-cell point of face @p face at face coordinates (a, b) in [0, 1]^2.
    dealii::Point<3>
    face_point(const unsigned int face, const double a, const double b)
    {
      const unsigned int normal_axis = face / 2;
      dealii::Point<3> p;
      p[normal_axis]           = face % 2;
      p[(normal_axis + 1) % 3] = a;
      p[(normal_axis + 2) % 3] = b;
      return p;
    }
  } // namespace

  SurfaceTriangulation
  triangulate_boundary(const dealii::Triangulation<3> &triangulation,
                       const dealii::Mapping<3>       &mapping,
                       const dealii::types::boundary_id boundary_id,
                       const unsigned int               s)
  {
    SurfaceTriangulation surface;
    PointMerger merger(1e-9 * dealii::GridTools::diameter(triangulation));
    const auto to_eigen = [](const dealii::Point<3> &p) { return Eigen::Vector3d(p[0], p[1], p[2]); };
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        {
          if (!cell->face(f)->at_boundary() || cell->face(f)->boundary_id() != boundary_id)
            continue;
          const auto face_index = static_cast<unsigned int>(surface.fe_faces.size());
          surface.fe_faces.emplace_back(cell->active_cell_index(), f);
          // Grid of (s + 1)^2 points on the face.
          std::vector<std::uint32_t> grid((s + 1) * (s + 1));
          for (unsigned int b = 0; b <= s; ++b)
            for (unsigned int a = 0; a <= s; ++a)
              {
                const dealii::Point<3> reference = face_point(f, double(a) / s, double(b) / s);
                const dealii::Point<3> x = mapping.transform_unit_to_real_cell(cell, reference);
                const std::size_t before = surface.vertices.size();
                grid[b * (s + 1) + a] = merger.index_of(to_eigen(x), surface.vertices);
                if (surface.vertices.size() > before)
                  surface.vertex_points.push_back({cell->active_cell_index(), reference});
              }
          // Orientation: the triangles' right-hand normal must point out of the cell.
          const Eigen::Vector3d outward = to_eigen(cell->face(f)->center()) - to_eigen(cell->center());
          for (unsigned int b = 0; b < s; ++b)
            for (unsigned int a = 0; a < s; ++a)
              {
                const std::uint32_t v00 = grid[b * (s + 1) + a], v10 = grid[b * (s + 1) + a + 1],
                                    v01 = grid[(b + 1) * (s + 1) + a], v11 = grid[(b + 1) * (s + 1) + a + 1];
                std::array<std::array<std::uint32_t, 3>, 2> pair{{{v00, v10, v11}, {v00, v11, v01}}};
                for (auto &t : pair)
                  {
                    const Eigen::Vector3d &p0 = surface.vertices[t[0]], &p1 = surface.vertices[t[1]],
                                          &p2 = surface.vertices[t[2]];
                    if ((p1 - p0).cross(p2 - p0).dot(outward) < 0.0)
                      std::swap(t[1], t[2]);
                    surface.triangles.push_back(t);
                    surface.fe_face_of_triangle.push_back(face_index);
                  }
              }
        }
    return surface;
  }
} // namespace floe::structure
