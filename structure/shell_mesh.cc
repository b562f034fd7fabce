#include "structure/shell_mesh.h"

#include "structure/structure_parameters.h"

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <cmath>

namespace floe::structure
{
  using dealii::Point;

  namespace
  {
    /// Outward unit normal (away from the axis) of the profile segment a -> b (upwards).
    Point<2>
    segment_normal(const Point<2> &a, const Point<2> &b)
    {
      const dealii::Tensor<1, 2> t = (b - a) / (b - a).norm();
      return Point<2>(t[1], -t[0]);
    }

    /// The inner surface: each profile point moved inwards by the thickness along the normal,
    /// mitred (the bisector scaled by 1 / cos of half the corner) where two segments meet.
    std::vector<Point<2>>
    inner_profile(const ShellDescription &shell)
    {
      const auto &p = shell.outer_profile;
      const std::size_t n = p.size();
      std::vector<Point<2>> inner(n);
      for (std::size_t k = 0; k < n; ++k)
        {
          Point<2> m;
          if (k == 0)
            m = segment_normal(p[0], p[1]);
          else if (k == n - 1)
            m = segment_normal(p[n - 2], p[n - 1]);
          else
            {
              const Point<2> n1 = segment_normal(p[k - 1], p[k]), n2 = segment_normal(p[k], p[k + 1]);
              m = Point<2>((n1 + n2) / (1.0 + n1 * n2));
            }
          inner[k] = Point<2>(p[k] - shell.thickness * m);
        }
      return inner;
    }
  } // namespace

  void
  make_shell_mesh(const ShellDescription &shell, dealii::Triangulation<3> &triangulation)
  {
    const auto &outer = shell.outer_profile;
    const std::vector<Point<2>> inner = inner_profile(shell);

    // Rings of vertices along the wall (k), through it (j, 0 = outer) and round the axis (i).
    std::vector<Point<2>> along_outer, along_inner;
    along_outer.push_back(outer[0]), along_inner.push_back(inner[0]);
    for (std::size_t s = 0; s + 1 < outer.size(); ++s)
      for (unsigned int c = 1; c <= shell.cells_along[s]; ++c)
        {
          const double w = static_cast<double>(c) / shell.cells_along[s];
          along_outer.push_back(Point<2>((1 - w) * outer[s] + w * outer[s + 1]));
          along_inner.push_back(Point<2>((1 - w) * inner[s] + w * inner[s + 1]));
        }
    const unsigned int n_k = along_outer.size(), n_j = shell.cells_through + 1, n_i = shell.cells_around;
    const auto vertex_index = [&](unsigned int i, unsigned int j, unsigned int k) {
      return (k * n_j + j) * n_i + i % n_i;
    };

    std::vector<Point<3>> vertices(n_k * n_j * n_i);
    for (unsigned int k = 0; k < n_k; ++k)
      for (unsigned int j = 0; j < n_j; ++j)
        for (unsigned int i = 0; i < n_i; ++i)
          {
            const double w = static_cast<double>(j) / shell.cells_through;
            const Point<2> rz((1 - w) * along_outer[k] + w * along_inner[k]);
            const double phi = 2.0 * M_PI * i / n_i;
            vertices[vertex_index(i, j, k)] =
              Point<3>(shell.centre_x + rz[0] * std::cos(phi), shell.centre_y + rz[0] * std::sin(phi), rz[1]);
          }

    std::vector<dealii::CellData<3>> cells;
    for (unsigned int k = 0; k + 1 < n_k; ++k)
      for (unsigned int j = 0; j + 1 < n_j; ++j)
        for (unsigned int i = 0; i < n_i; ++i)
          {
            dealii::CellData<3> cell;
            for (unsigned int v = 0; v < 8; ++v)
              cell.vertices[v] = vertex_index(i + (v & 1), j + ((v >> 1) & 1), k + ((v >> 2) & 1));
            cells.push_back(cell);
          }
    dealii::GridTools::invert_all_negative_measure_cells(vertices, cells);
    dealii::GridTools::consistently_order_cells(cells);
    triangulation.create_triangulation(vertices, cells, dealii::SubCellData());

    // Boundary ids from the vertex rings a face lies on.
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            bool outer_ring = true, inner_ring = true, bottom = true;
            for (unsigned int v = 0; v < 4; ++v)
              {
                const unsigned int index = face->vertex_index(v);
                const unsigned int j = (index / n_i) % n_j, k = index / (n_i * n_j);
                outer_ring &= j == 0, inner_ring &= j == n_j - 1, bottom &= k == 0;
              }
            face->set_boundary_id(outer_ring ? boundary::wetted
                                  : inner_ring ? boundary::inner
                                  : bottom     ? boundary::foundation
                                               : boundary::top);
          }
    triangulation.set_all_manifold_ids(0);
    triangulation.set_manifold(0, dealii::CylindricalManifold<3>(dealii::Tensor<1, 3>({0.0, 0.0, 1.0}),
                                                                 Point<3>(shell.centre_x, shell.centre_y, 0.0)));
  }

  ShellDescription
  cone_shell(const StructureParameters &parameters)
  {
    const ConeGeometry &cone = parameters.cone;
    ShellDescription shell;
    shell.outer_profile = {Point<2>(cone.radius_at(-cone.shaft_depth), -cone.shaft_depth),
                           Point<2>(cone.radius_at(-cone.neck_depth), -cone.neck_depth),
                           Point<2>(cone.radius_at(0.0), 0.0)};
    if (cone.height_above_waterline > 0.0)
      shell.outer_profile.emplace_back(cone.radius_at(cone.height_above_waterline), cone.height_above_waterline);
    for (std::size_t s = 0; s + 1 < shell.outer_profile.size(); ++s)
      {
        const double length = shell.outer_profile[s].distance(shell.outer_profile[s + 1]);
        shell.cells_along.push_back(std::max(1u, static_cast<unsigned int>(std::ceil(length / parameters.cell_length - 1e-9))));
      }
    shell.thickness     = parameters.wall_thickness;
    shell.cells_around  = parameters.cells_around;
    shell.cells_through = parameters.cells_through_thickness;
    shell.centre_x = cone.centre.x(), shell.centre_y = cone.centre.y();
    return shell;
  }
} // namespace floe::structure
