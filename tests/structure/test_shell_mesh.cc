// The cone-and-shaft mesh and the DEM's triangle mesh of its wetted surface: boundary ids, the
// surface on the true cone (the manifold), triangles facing outwards and sharing their edges, the
// study's triangle count, and impossible geometry refused by name.
#include "structure/parameter_error.h"
#include "structure/shell_mesh.h"
#include "structure/structure_parameters.h"
#include "structure/surface.h"

#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace floe::structure;

namespace
{
  StructureParameters
  study_cone()
  {
    StructureParameters p; // the study's cone: 55 degrees, 0.381 m at the waterline, neck at 0.135 m
    return p;
  }

  struct MeshedCone
  {
    explicit MeshedCone(const StructureParameters &p) : mapping(p.fe_degree)
    {
      make_shell_mesh(cone_shell(p), triangulation);
      surface = triangulate_boundary(triangulation, mapping, boundary::wetted, p.surface_subdivisions);
    }
    dealii::Triangulation<3> triangulation;
    dealii::MappingQ<3>      mapping;
    SurfaceTriangulation     surface;
  };
} // namespace

TEST(ShellMesh, BoundaryIdsCoverTheShell)
{
  const StructureParameters p = study_cone();
  MeshedCone cone(p);
  std::map<dealii::types::boundary_id, unsigned int> faces;
  for (const auto &cell : cone.triangulation.active_cell_iterators())
    for (const auto &face : cell->face_iterators())
      if (face->at_boundary())
        ++faces[face->boundary_id()];
  const unsigned int around = p.cells_around;
  EXPECT_EQ(faces[boundary::foundation], around);
  EXPECT_EQ(faces[boundary::top], around);
  EXPECT_EQ(faces[boundary::wetted], faces[boundary::inner]);
  EXPECT_EQ(faces[boundary::wetted], cone.triangulation.n_active_cells());
  // Positive volume: the wall's volume is close to the shell's (2 pi r t per length).
  EXPECT_GT(dealii::GridTools::volume(cone.triangulation, cone.mapping), 0.0);
}

TEST(ShellMesh, SurfaceVerticesLieOnTheCone)
{
  const StructureParameters p = study_cone();
  MeshedCone cone(p);
  double worst = 0.0;
  for (const Eigen::Vector3d &x : cone.surface.vertices)
    {
      const double r = std::hypot(x.x() - p.cone.centre.x(), x.y() - p.cone.centre.y());
      worst = std::max(worst, std::abs(r - p.cone.radius_at(x.z())) / p.cone.radius_at(x.z()));
    }
  // Q2 mapping of 22.5-degree arcs: the chord error of a parabola through three points of the arc.
  EXPECT_LT(worst, 1e-4);
  EXPECT_EQ(cone.surface.vertex_points.size(), cone.surface.vertices.size());
}

TEST(ShellMesh, TrianglesFaceOutwardsAndShareEdges)
{
  const StructureParameters p = study_cone();
  MeshedCone cone(p);
  const auto &v = cone.surface.vertices;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use;
  for (const auto &t : cone.surface.triangles)
    {
      const Eigen::Vector3d normal = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
      const Eigen::Vector3d centre = (v[t[0]] + v[t[1]] + v[t[2]]) / 3.0;
      const Eigen::Vector3d radial(centre.x() - p.cone.centre.x(), centre.y() - p.cone.centre.y(), 0.0);
      EXPECT_GT(normal.dot(radial), 0.0);
      for (int k = 0; k < 3; ++k)
        ++edge_use[std::minmax(t[k], t[(k + 1) % 3])];
    }
  // A closed band: every edge is shared by two triangles, except the rings at the two ends.
  unsigned int open_edges = 0;
  for (const auto &[edge, uses] : edge_use)
    {
      EXPECT_LE(uses, 2);
      open_edges += uses == 1;
    }
  EXPECT_EQ(open_edges, 2 * p.cells_around * p.surface_subdivisions);
}

TEST(ShellMesh, TriangleCountFollowsTheSubdivisions)
{
  StructureParameters p = study_cone();
  p.surface_subdivisions = 5;
  MeshedCone cone(p);
  const std::size_t wetted_faces = cone.surface.fe_faces.size();
  EXPECT_EQ(cone.surface.triangles.size(), 2 * 25 * wetted_faces);
  // The default cone has 16 x 15 wetted faces: 12,000 triangles, the study's 11,680 within 3 %.
  EXPECT_EQ(wetted_faces, 16u * 15u);
}

TEST(StructureParameters, ImpossibleGeometryIsRefusedByName)
{
  const auto message = [](StructureParameters p) {
    try
      {
        p.check();
      }
    catch (const floe::structure::ParameterError &e)
      {
        return std::string(e.what());
      }
    return std::string();
  };
  StructureParameters p = study_cone();
  EXPECT_EQ(message(p), "");
  p.wall_thickness = 0.2;
  EXPECT_NE(message(p).find("wall thickness"), std::string::npos);
  p = study_cone();
  p.cone.shaft_depth = 0.1; // the foundation above the neck
  EXPECT_NE(message(p).find("shaft depth"), std::string::npos);
  p = study_cone();
  p.cone.cone_angle_degrees = 95.0;
  EXPECT_NE(message(p).find("cone angle"), std::string::npos);
  p = study_cone();
  p.material.poisson_ratio = 0.5;
  EXPECT_NE(message(p).find("poisson ratio"), std::string::npos);
  p = study_cone();
  p.material.youngs_modulus = -1.0;
  EXPECT_NE(message(p).find("youngs modulus"), std::string::npos);
  p = study_cone();
  p.cells_around = 6;
  p.wall_thickness = 0.001; // 100 mm wide cells on a 1 mm wall
  EXPECT_NE(message(p).find("cells around"), std::string::npos);
  p = study_cone();
  p.cone.neck_depth = 0.002; // the inside's mitre at the neck (3 mm up for a 10 mm wall) above the water
  EXPECT_NE(message(p).find("'Structure/neck depth' = 0.002"), std::string::npos) << message(p);
}

TEST(ShellMesh, SolidConeFillsTheSolidOfRevolution)
{
  StructureParameters p = study_cone();
  p.solid                   = true;
  p.cells_through_thickness = 2;
  MeshedCone cone(p);
  // Frusta: pi h (r1^2 + r1 r2 + r2^2) / 3 for the shaft, the cone below and above the waterline.
  const ConeGeometry &g = p.cone;
  const auto frustum = [](double h, double r1, double r2) { return M_PI * h * (r1 * r1 + r1 * r2 + r2 * r2) / 3.0; };
  const double volume = frustum(g.shaft_depth - g.neck_depth, g.radius_at(-g.shaft_depth), g.radius_at(-g.neck_depth)) +
                        frustum(g.neck_depth, g.radius_at(-g.neck_depth), g.radius_at(0.0)) +
                        frustum(g.height_above_waterline, g.radius_at(0.0), g.radius_at(g.height_above_waterline));
  EXPECT_NEAR(dealii::GridTools::volume(cone.triangulation, cone.mapping), volume, 1e-4 * volume);
  std::map<dealii::types::boundary_id, unsigned int> faces;
  for (const auto &cell : cone.triangulation.active_cell_iterators())
    for (const auto &face : cell->face_iterators())
      if (face->at_boundary())
        ++faces[face->boundary_id()];
  EXPECT_EQ(faces.count(boundary::inner), 0u);
  const unsigned int per_section = (p.cells_around / 4) * (p.cells_around / 4) + p.cells_around * 2;
  EXPECT_EQ(faces[boundary::foundation], per_section);
  EXPECT_EQ(faces[boundary::top], per_section);
  EXPECT_EQ(faces[boundary::wetted], p.cells_around * 15);
  // The surface the DEM sees is the same cone as the thin-walled one's.
  p.solid = false;
  MeshedCone shell(p);
  EXPECT_EQ(cone.surface.triangles.size(), shell.surface.triangles.size());
}
