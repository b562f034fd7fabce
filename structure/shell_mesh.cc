#include "structure/shell_mesh.h"

#include "structure/structure_parameters.h"

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <array>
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

    /// The inner surface: the outer one moved inwards by the thickness normal to each segment.
    /// Where two segments meet at a corner the point is mitred (the bisector scaled by 1 / cos of
    /// half the corner); elsewhere (the ends, and points between segments in line, such as the
    /// waterline) it moves horizontally onto the offset line, so that those inner points lie at
    /// their outer points' heights and the waterline is a mesh line inside as well as outside
    /// (segments flatter than about 15 degrees keep the normal move, which stays short).
    std::vector<Point<2>>
    inner_profile(const ShellDescription &shell)
    {
      const auto &p = shell.outer_profile;
      const std::size_t n = p.size();
      std::vector<Point<2>> inner(n);
      for (std::size_t k = 0; k < n; ++k)
        {
          const Point<2> n1 = segment_normal(p[k == 0 ? 0 : k - 1], p[k == 0 ? 1 : k]);
          const Point<2> n2 = k + 1 < n ? segment_normal(p[k], p[k + 1]) : n1;
          constexpr double in_line = 1.0 - 1e-12; // cosine between the segments' normals
          constexpr double steep   = 0.25;          // least horizontal part of the normal moved along
          const Point<2>   m = n1 * n2 < in_line || n1[0] < steep ? Point<2>((n1 + n2) / (1.0 + n1 * n2))
                                                                  : Point<2>(1.0 / n1[0], 0.0);
          inner[k] = Point<2>(p[k] - shell.thickness * m);
        }
      return inner;
    }
  } // namespace

  namespace
  {
    /// The profile's points along the body, the ends of every layer of cells: (radius, height).
    std::vector<Point<2>>
    stations(const std::vector<Point<2>> &profile, const std::vector<unsigned int> &cells_along)
    {
      std::vector<Point<2>> along{profile[0]};
      for (std::size_t s = 0; s + 1 < profile.size(); ++s)
        for (unsigned int c = 1; c <= cells_along[s]; ++c)
          {
            const double w = static_cast<double>(c) / cells_along[s];
            along.emplace_back((1 - w) * profile[s] + w * profile[s + 1]);
          }
      return along;
    }

    /// Sets the boundary id of every boundary face from its vertices: @p id_of gets the face's
    /// four vertex indices and returns the id.
    template <typename IdOf>
    void
    set_boundary_ids(dealii::Triangulation<3> &triangulation, const IdOf &id_of)
    {
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              std::array<unsigned int, 4> v;
              for (unsigned int k = 0; k < 4; ++k)
                v[k] = face->vertex_index(k);
              face->set_boundary_id(id_of(v));
            }
    }

    /// Cylindrical coordinates round the body's vertical axis.
    dealii::CylindricalManifold<3>
    axis_manifold(const ShellDescription &body)
    {
      return dealii::CylindricalManifold<3>(dealii::Tensor<1, 3>({0.0, 0.0, 1.0}),
                                            Point<3>(body.centre_x, body.centre_y, 0.0));
    }

    void
    create(dealii::Triangulation<3> &triangulation, std::vector<Point<3>> &vertices,
           std::vector<dealii::CellData<3>> &cells)
    {
      dealii::GridTools::invert_all_negative_measure_cells(vertices, cells);
      dealii::GridTools::consistently_order_cells(cells);
      triangulation.create_triangulation(vertices, cells, dealii::SubCellData());
    }

    /// The solid body: O-grid disks at every station (see the header).
    void
    make_solid_mesh(const ShellDescription &body, dealii::Triangulation<3> &triangulation)
    {
      const std::vector<Point<2>> along = stations(body.outer_profile, body.cells_along);
      const unsigned int n = body.cells_around, m = n / 4, rings = body.cells_through;
      const unsigned int per_station = (m + 1) * (m + 1) + n * rings;
      const auto core = [&](unsigned int k, unsigned int i, unsigned int j) { return k * per_station + j * (m + 1) + i; };
      // Ring vertex q (counter-clockwise from the corner (a, -a)) of layer l; layer 0 is the
      // core's boundary.
      const auto ring = [&](unsigned int k, unsigned int q, unsigned int l) {
        q %= n;
        if (l > 0)
          return k * per_station + (m + 1) * (m + 1) + (l - 1) * n + q;
        const unsigned int side = q / m, t = q % m;
        const unsigned int i[] = {m, m - t, 0, t}, j[] = {t, m, m - t, 0};
        return core(k, i[side], j[side]);
      };
      constexpr double core_fraction = 0.5; // half-width of the core square / the radius
      std::vector<Point<3>> vertices(along.size() * per_station);
      for (unsigned int k = 0; k < along.size(); ++k)
        {
          const double radius = along[k][0], z = along[k][1], a = core_fraction * radius;
          const auto at = [&](double x, double y) { return Point<3>(body.centre_x + x, body.centre_y + y, z); };
          for (unsigned int j = 0; j <= m; ++j)
            for (unsigned int i = 0; i <= m; ++i)
              vertices[core(k, i, j)] = at(a * (-1.0 + 2.0 * i / m), a * (-1.0 + 2.0 * j / m));
          for (unsigned int q = 0; q < n; ++q)
            {
              const Point<3> square = vertices[ring(k, q, 0)];
              const double phi = -0.25 * M_PI + 2.0 * M_PI * q / n;
              const Point<3> circle = at(radius * std::cos(phi), radius * std::sin(phi));
              for (unsigned int l = 1; l <= rings; ++l)
                {
                  const double w = static_cast<double>(l) / rings;
                  vertices[ring(k, q, l)] = Point<3>((1 - w) * square + w * circle);
                }
            }
        }
      std::vector<dealii::CellData<3>> cells;
      const auto add = [&](auto vertex_of) {
        dealii::CellData<3> cell;
        for (unsigned int v = 0; v < 8; ++v)
          cell.vertices[v] = vertex_of(v & 1, (v >> 1) & 1, (v >> 2) & 1);
        cells.push_back(cell);
      };
      for (unsigned int k = 0; k + 1 < along.size(); ++k)
        {
          for (unsigned int j = 0; j < m; ++j)
            for (unsigned int i = 0; i < m; ++i)
              add([&](unsigned a, unsigned b, unsigned c) { return core(k + c, i + a, j + b); });
          for (unsigned int l = 0; l < rings; ++l)
            for (unsigned int q = 0; q < n; ++q)
              add([&](unsigned a, unsigned b, unsigned c) { return ring(k + c, q + b, l + a); }); // radial, round, up
        }
      create(triangulation, vertices, cells);
      const unsigned int first_outer = (m + 1) * (m + 1) + (rings - 1) * n;
      set_boundary_ids(triangulation, [&](const std::array<unsigned int, 4> &v) {
        bool bottom = true, outer = true;
        for (const unsigned int index : v)
          bottom &= index / per_station == 0, outer &= index % per_station >= first_outer;
        return outer ? boundary::wetted : bottom ? boundary::foundation : boundary::top;
      });
      triangulation.set_all_manifold_ids(dealii::numbers::flat_manifold_id);
      for (const auto &face : triangulation.active_face_iterators())
        if (face->at_boundary() && face->boundary_id() == boundary::wetted)
          face->set_all_manifold_ids(0); // the face and its lines, not the other boundaries' lines
      triangulation.set_manifold(0, axis_manifold(body));
    }
  } // namespace

  void
  make_shell_mesh(const ShellDescription &shell, dealii::Triangulation<3> &triangulation)
  {
    if (shell.solid)
      return make_solid_mesh(shell, triangulation);
    const std::vector<Point<2>> along_outer = stations(shell.outer_profile, shell.cells_along);
    const std::vector<Point<2>> along_inner = stations(inner_profile(shell), shell.cells_along);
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
    create(triangulation, vertices, cells);
    // Boundary ids from the vertex rings a face lies on.
    set_boundary_ids(triangulation, [&](const std::array<unsigned int, 4> &v) {
      bool outer_ring = true, inner_ring = true, bottom = true;
      for (const unsigned int index : v)
        {
          const unsigned int j = (index / n_i) % n_j, k = index / (n_i * n_j);
          outer_ring &= j == 0, inner_ring &= j == n_j - 1, bottom &= k == 0;
        }
      return outer_ring ? boundary::wetted : inner_ring ? boundary::inner : bottom ? boundary::foundation : boundary::top;
    });
    triangulation.set_all_manifold_ids(0);
    triangulation.set_manifold(0, axis_manifold(shell));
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
    shell.solid         = parameters.solid;
    shell.cells_around  = parameters.cells_around;
    shell.cells_through = parameters.cells_through_thickness;
    shell.centre_x = cone.centre.x(), shell.centre_y = cone.centre.y();
    return shell;
  }
} // namespace floe::structure
