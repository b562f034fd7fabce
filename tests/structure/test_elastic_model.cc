// The elastic finite-element model: the patch test (a uniaxial stress state reproduced exactly on
// a distorted mesh), the consistent load map (force and moment of point forces kept exactly),
// the static cantilever tube against beam theory with the shear term, and the rigid mode, which
// builds no finite-element system.
#include "structure/elastic_model.h"
#include "structure/structure_model.h"
#include "tube.h"

#include <deal.II/base/function.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/numerics/vector_tools.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <random>

using namespace floe::structure;
using namespace dealii;

namespace
{
  /// u = eps (x, -nu y, -nu z): uniaxial stress sigma_xx = E eps.
  class UniaxialStretch : public Function<3>
  {
  public:
    UniaxialStretch(double strain, double nu) : Function<3>(3), strain_(strain), nu_(nu) {}
    double value(const Point<3> &p, const unsigned int c) const override
    {
      return strain_ * (c == 0 ? p[0] : -nu_ * p[c]);
    }

  private:
    double strain_, nu_;
  };
} // namespace

TEST(ElasticModel, PatchTestOnADistortedMesh)
{
  Triangulation<3> triangulation;
  GridGenerator::subdivided_hyper_cube(triangulation, 3, 0.0, 1.0);
  GridTools::distort_random(0.25, triangulation, /*keep_boundary=*/true, 42);
  const MappingQ<3> mapping(2);
  const ElasticMaterial steel{2.0e11, 0.3, 7850.0};
  const ElasticModel model(triangulation, mapping, 2, steel, Supports{});

  FeVector u = model.make_vector(), ku = model.make_vector();
  const double strain = 1e-4;
  VectorTools::interpolate(mapping, model.dof_handler(), UniaxialStretch(strain, steel.poisson_ratio), u);
  model.stiffness_matrix().vmult(ku, u);

  // Interior equations hold exactly; on the boundary the nodal forces are the tractions: the
  // face x = 1 carries E eps (area 1) in x, and nothing else is loaded.
  std::vector<Point<3>> support(model.n_dofs());
  DoFTools::map_dofs_to_support_points(mapping, model.dof_handler(), support);
  const double scale = steel.youngs_modulus * strain;
  double pull = 0.0, worst_interior = 0.0;
  for (unsigned int i = 0; i < model.n_dofs(); ++i)
    {
      const Point<3> &x = support[i];
      const bool on_boundary = x[0] < 1e-12 || x[0] > 1 - 1e-12 || x[1] < 1e-12 || x[1] > 1 - 1e-12 ||
                               x[2] < 1e-12 || x[2] > 1 - 1e-12;
      if (!on_boundary)
        worst_interior = std::max(worst_interior, std::abs(ku(i)));
    }
  const IndexSet x_dofs = DoFTools::extract_dofs(model.dof_handler(), ComponentMask({true, false, false}));
  for (const auto i : x_dofs)
    if (support[i][0] > 1 - 1e-12)
      pull += ku(i);
  EXPECT_LT(worst_interior, 1e-9 * scale);
  EXPECT_NEAR(pull, scale, 1e-9 * scale);
}

TEST(ElasticModel, PointForcesKeepTheirTotalForceAndMoment)
{
  StructureParameters p;
  Triangulation<3> triangulation;
  make_shell_mesh(cone_shell(p), triangulation);
  const MappingQ<3> mapping(p.fe_degree);
  const SurfaceTriangulation surface = triangulate_boundary(triangulation, mapping, boundary::wetted, 3);
  const ElasticModel model(triangulation, mapping, p.fe_degree, p.material, Supports{});
  const SurfaceInterpolation to_surface = model.interpolation(surface.vertex_points);

  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Eigen::Vector3d> forces(surface.vertices.size());
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < forces.size(); ++k)
    {
      forces[k] = Eigen::Vector3d(uniform(random), uniform(random), uniform(random));
      force += forces[k];
      moment += surface.vertices[k].cross(forces[k]);
    }
  FeVector f = model.make_vector();
  to_surface.add_point_forces(forces, f);

  std::vector<Point<3>> support(model.n_dofs());
  DoFTools::map_dofs_to_support_points(mapping, model.dof_handler(), support);
  Eigen::Vector3d nodal_force = Eigen::Vector3d::Zero(), nodal_moment = Eigen::Vector3d::Zero();
  const FiniteElement<3> &fe = model.dof_handler().get_fe();
  std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
  std::vector<bool> seen(model.n_dofs(), false);
  for (const auto &cell : model.dof_handler().active_cell_iterators())
    {
      cell->get_dof_indices(dofs);
      for (unsigned int i = 0; i < dofs.size(); ++i)
        if (!seen[dofs[i]])
          {
            seen[dofs[i]] = true;
            Eigen::Vector3d fi = Eigen::Vector3d::Zero();
            fi[fe.system_to_component_index(i).first] = f(dofs[i]);
            const Eigen::Vector3d xi(support[dofs[i]][0], support[dofs[i]][1], support[dofs[i]][2]);
            nodal_force += fi;
            nodal_moment += xi.cross(fi);
          }
    }
  EXPECT_LT((nodal_force - force).norm(), 1e-11 * forces.size());
  EXPECT_LT((nodal_moment - moment).norm(), 1e-11 * forces.size());

  // And motion comes back through the same map: a rigid translation is seen at every vertex.
  FeVector u = model.make_vector();
  VectorTools::interpolate(mapping, model.dof_handler(), Functions::ConstantFunction<3>(std::vector<double>{1e-3, 0, 0}), u);
  std::vector<Eigen::Vector3d> at_vertices;
  to_surface.evaluate(u, at_vertices);
  for (const Eigen::Vector3d &d : at_vertices)
    EXPECT_LT((d - Eigen::Vector3d(1e-3, 0, 0)).norm(), 1e-15);
}

TEST(ElasticModel, CantileverTubeBendsAsABeam)
{
  const test_shapes::Tube tube;
  Triangulation<3> triangulation;
  make_shell_mesh(tube.shell(16, 20), triangulation);
  const MappingQ<3> mapping(2);
  Supports supports;
  supports.clamped = boundary::foundation;
  const ElasticModel model(triangulation, mapping, 2, tube.material, supports);
  const SurfaceTriangulation surface = triangulate_boundary(triangulation, mapping, boundary::wetted, 1);
  const SurfaceInterpolation to_surface = model.interpolation(surface.vertex_points);

  // A tip force P spread over the top ring of the outer surface; the deflection is read at
  // mid-height, away from the local effects of the load and of the clamp.
  const double force = 1.0e4;
  std::vector<Eigen::Vector3d> loads(surface.vertices.size(), Eigen::Vector3d::Zero());
  std::vector<std::size_t> tip, middle;
  for (std::size_t k = 0; k < surface.vertices.size(); ++k)
    {
      if (std::abs(surface.vertices[k].z() - tube.length) < 1e-9)
        tip.push_back(k);
      if (std::abs(surface.vertices[k].z() - 0.5 * tube.length) < 1e-9)
        middle.push_back(k);
    }
  for (const std::size_t k : tip)
    loads[k].x() = force / tip.size();
  FeVector f = model.make_vector(), u = model.make_vector();
  to_surface.add_point_forces(loads, f);
  model.constraints().set_zero(f);
  SolverControl control;
  TrilinosWrappers::SolverDirect solver(control);
  solver.initialize(model.stiffness_matrix());
  solver.solve(u, f);
  std::vector<Eigen::Vector3d> displacement;
  to_surface.evaluate(u, displacement);
  double at_middle = 0.0;
  for (const std::size_t k : middle)
    at_middle += displacement[k].x() / middle.size();
  const double expected = tube.deflection(0.5 * tube.length, force);
  EXPECT_NEAR(at_middle, expected, 0.01 * expected) << "beam theory " << expected;
}

TEST(RigidStructure, BuildsNoFiniteElementSystem)
{
  StructureParameters p;
  p.mode = StructureMode::rigid;
  const auto rigid = Structure::make(p);
  EXPECT_EQ(rigid->cost().dofs, 0u);
  EXPECT_TRUE(rigid->natural_frequencies().empty());
  EXPECT_FALSE(rigid->write_vtu("unused.vtu"));
  EXPECT_GT(rigid->surface_triangles().size(), 10000u);
  // Nothing advances it: a prescribed motion is the DEM wall's own.
  EXPECT_THROW(rigid->advance(std::vector<Eigen::Vector3d>(rigid->surface_vertices().size(),
                                                           Eigen::Vector3d::Zero())),
               std::logic_error);
  std::vector<Eigen::Vector3d> d, v;
  rigid->surface_motion(d, v);
  EXPECT_EQ(d[0], Eigen::Vector3d::Zero());
  EXPECT_EQ(v[5], Eigen::Vector3d::Zero());
}
