// The triangle-mesh wall (physics.md section 5). The main oracle is the analytic PlaneWall: a
// flat plane made of triangles must push a sphere exactly like the plane, wherever the sphere
// touches it (a face, a shared edge, a vertex shared by six triangles) and while it slides across
// them, because one physical contact must be counted once. Then a concave corner (two contacts),
// a convex polyhedron (one contact, of the Hertz force of oracles.md Contact at the distance found
// by brute force), Newton's third law per triangle, and the motion of the mesh.
#include "dem/wall/plane_wall.h"
#include "dem/wall/triangle_mesh_wall.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <omp.h>

using namespace floe::dem;
using floe::dem::test_helpers::clear_forces;

namespace
{
  constexpr double radius  = 0.01;  // R [m]
  constexpr double density = 900.0; // [kg/m^3]
  constexpr double spacing = 0.012; // h, the legs of the grid's right triangles [m]
  constexpr double skin    = 0.3 * radius;
  constexpr double dt      = 1.0e-6; // [s]
  const Material   ice{"ice", 1.0e8, 0.3, 900.0};
  const Material   steel{"steel", 2.0e11, 0.3, 7850.0};
  const InteractionProperties interaction{0.3, 0.3, 0.0};

  /// F = 4/3 Y* sqrt(R) delta^(3/2) with 1/Y* = (1-nu_1^2)/Y_1 + (1-nu_2^2)/Y_2.
  double
  hertz_force(const double overlap)
  {
    const double y_star =
      1.0 / ((1.0 - 0.09) / ice.youngs_modulus + (1.0 - 0.09) / steel.youngs_modulus);
    return 4.0 / 3.0 * y_star * std::sqrt(radius) * std::pow(overlap, 1.5);
  }

  using Triangle = TriangleMeshWall::Triangle;

  /// The square [0, n h]^2 of the plane z = 0 as (n+1)^2 vertices (i h, j h, 0) and 2 n^2 right
  /// triangles, every square cut along the same diagonal: an interior vertex is shared by six
  /// triangles, a grid line or diagonal edge by two.
  TriangleMeshWallParameters
  flat_grid(const int n, const Vec3 &velocity = Vec3::Zero())
  {
    TriangleMeshWallParameters p;
    p.name = "flat";
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        p.vertices.emplace_back(i * spacing, j * spacing, 0.0);
    p.triangles = test_helpers::grid_triangles(n);
    p.material    = steel;
    p.interaction = interaction;
    p.velocity    = velocity;
    return p;
  }

  TriangleMeshWall
  make_mesh(TriangleMeshWallParameters p)
  {
    TriangleMeshWall mesh(std::move(p));
    mesh.prepare(MaterialTable({ice}, interaction));
    return mesh;
  }

  PlaneWall
  make_floor(const Vec3 &velocity = Vec3::Zero(), const Vec3 &normal = Vec3::UnitZ())
  {
    PlaneWallParameters p;
    p.name        = "plane";
    p.normal      = normal;
    p.material    = steel;
    p.interaction = interaction;
    p.velocity    = velocity;
    PlaneWall plane(p);
    plane.prepare(MaterialTable({ice}, interaction));
    return plane;
  }

  /// The same particles on the flat mesh and on the analytic plane, stepped side by side.
  struct FlatComparison
  {
    TriangleMeshWall mesh  = make_mesh(flat_grid(8));
    PlaneWall        plane = make_floor();
    ParticleStore    on_mesh, on_plane;

    void
    add(const Vec3 &centre, const Vec3 &velocity = Vec3::Zero(),
        const Vec3 &spin = Vec3::Zero())
    {
      for (ParticleStore *particles : {&on_mesh, &on_plane})
        {
          particles->add(centre, radius, density, 0, velocity);
          particles->angular_velocity.back() = spin;
        }
    }

    void
    update()
    {
      mesh.update_candidates(on_mesh, skin, {});
      plane.update_candidates(on_plane, skin, {});
    }

    /// One step of forces; the particles advance by their velocity when @p slide.
    void
    step(const bool slide)
    {
      clear_forces(on_mesh);
      clear_forces(on_plane);
      mesh.add_forces(on_mesh, dt);
      plane.add_forces(on_plane, dt);
      for (std::size_t i = 0; slide && i < on_mesh.size(); ++i)
        {
          on_mesh.position[i] += dt * on_mesh.velocity[i];
          on_plane.position[i] = on_mesh.position[i];
        }
    }

    /// Oracle: the analytic plane. Tolerance: the mesh finds the distance as the length of
    /// (point - centre) and the plane as a dot product; their rounding differs by about 1e-16 R,
    /// which is 1e-13 of an overlap of 1e-3 R, amplified by the 3/2 power of the Hertz law.
    /// 1e-9 of the force leaves a wide margin above that and far below any real double count
    /// (a factor 2) or lost history (an order-one change of the friction force). Where a
    /// nearest point was snapped onto an edge or vertex (at most feature_tolerance h away), the
    /// normal tilts by up to feature_tolerance h / R = 1.2e-9: such tests pass 1e-8.
    void
    expect_same_forces(const std::string &where, const double tolerance = 1.0e-9) const
    {
      for (std::size_t i = 0; i < on_mesh.size(); ++i)
        {
          const double scale = std::max(on_plane.force[i].norm(), 1.0e-30);
          EXPECT_LT((on_mesh.force[i] - on_plane.force[i]).norm(), tolerance * scale)
            << where << ", particle " << i << ": mesh " << on_mesh.force[i].transpose()
            << ", plane " << on_plane.force[i].transpose();
          EXPECT_LT((on_mesh.torque[i] - on_plane.torque[i]).norm(), tolerance * scale * radius)
            << where << ", particle " << i;
        }
    }
  };

  /// Where a sphere over the grid's interior vertex (4 h, 4 h) can sit: in a face, on a grid-line
  /// edge, on a diagonal edge, on the vertex.
  const Vec3 interior_vertex(4 * spacing, 4 * spacing, 0.0);
  const Vec3 over_face     = interior_vertex + Vec3(0.6 * spacing, 0.2 * spacing, 0.0);
  const Vec3 over_edge     = interior_vertex + Vec3(0.5 * spacing, 0.0, 0.0);
  const Vec3 over_diagonal = interior_vertex + Vec3(0.5 * spacing, 0.5 * spacing, 0.0);
  const Vec3 up            = Vec3::UnitZ();
} // namespace

TEST(TriangleMeshWall, GridVertexIsSharedBySixTriangles)
{
  // The premise of the vertex tests below, checked on the grid itself.
  const TriangleMeshWallParameters p = flat_grid(8);
  const std::uint32_t              v = 4 * 9 + 4; // (4 h, 4 h)
  const auto n = std::count_if(p.triangles.begin(), p.triangles.end(), [v](const Triangle &t) {
    return std::find(t.begin(), t.end(), v) != t.end();
  });
  EXPECT_EQ(n, 6);
}

TEST(TriangleMeshWall, FlatMeshPushesLikeThePlaneOnFaceEdgeAndVertex)
{
  const std::vector<std::pair<std::string, Vec3>> places = {
    {"face", over_face}, {"edge", over_edge}, {"diagonal", over_diagonal},
    {"vertex", interior_vertex}};
  // A deep press (delta = R / 20): the contact circle, of radius sqrt(2 R delta) = 3.2 mm,
  // reaches the neighbours of the face point (2.4 mm from an edge), which then report edge and
  // vertex contacts that must all be dropped.
  const double overlap = 0.05 * radius;
  for (const auto &[where, foot] : places)
    {
      FlatComparison c;
      c.add(foot + (radius - overlap) * up);
      c.update();
      c.step(false);
      c.expect_same_forces(where);
      // Oracle: one physical contact is one contact, whatever the feature.
      EXPECT_EQ(c.mesh.n_contacts(), 1u) << where;
      // Oracle: oracles.md Contact, F = 4/3 Y* sqrt(R) delta^(3/2) (at rest: no damping).
      EXPECT_NEAR(c.on_mesh.force[0].z(), hertz_force(overlap), 1.0e-9 * hertz_force(overlap))
        << where;
    }
}

TEST(TriangleMeshWall, FlatMeshKeepsThePlanesFrictionOverManySteps)
{
  // Held over each feature with a tangential velocity and a spin: the history grows through
  // the stick phase into sliding, and must do so exactly as on the plane.
  const std::vector<std::pair<std::string, Vec3>> places = {
    {"face", over_face}, {"edge", over_edge}, {"diagonal", over_diagonal},
    {"vertex", interior_vertex}};
  for (const auto &[where, foot] : places)
    {
      FlatComparison c;
      c.add(foot + (radius - 2.0e-5) * up, Vec3(0.05, -0.03, -0.001), Vec3(1.0, 2.0, -3.0));
      c.update();
      for (int step = 0; step < 300; ++step)
        {
          c.step(false);
          c.expect_same_forces(where + ", step " + std::to_string(step));
        }
    }
}

TEST(TriangleMeshWall, SphereSlidingAcrossEdgesAndVerticesKeepsThePlanesForce)
{
  // Sliding on straight paths across several triangles: obliquely (face to face across grid
  // lines and diagonals), along a grid line (edge to vertex to edge) and along a diagonal. The
  // friction force depends on the history, so losing it at a crossing would show at once.
  FlatComparison c;
  const double   speed = 2.0; // [m/s]: 2 mm in 1000 steps of 1 us
  c.add(Vec3(3.3 * spacing, 3.1 * spacing, radius - 3.0e-5), Vec3(speed, 0.7 * speed, 0.0));
  c.add(Vec3(2.7 * spacing, 6.0 * spacing, radius - 3.0e-5), Vec3(speed, 0.0, 0.0));
  c.add(Vec3(5.3 * spacing, 5.3 * spacing, radius - 3.0e-5), Vec3(-speed, -speed, 0.0));
  for (int step = 0; step < 4000; ++step)
    {
      if (step % 1000 == 0)
        c.update(); // every 2 mm of travel, inside the skin of 3 mm
      c.step(true);
      c.expect_same_forces("step " + std::to_string(step));
    }
  // The path covered several triangles (0.008 m against legs of 0.012 m and their diagonals).
  EXPECT_GT(c.on_mesh.position[0].x() - 3.3 * spacing, 0.5 * spacing);
}

TEST(TriangleMeshWall, RandomPressesOnTheFlatMeshMatchThePlane)
{
  // Many spheres at once, anywhere over the grid, some placed a hair (1e-12 to 1e-6 of h) off an
  // edge or a vertex, where rounding decides between face, edge and vertex.
  FlatComparison                         c;
  std::mt19937                           random(12345);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int n = 0; n < 2000; ++n)
    {
      const auto hair   = [&] { return spacing * std::pow(10.0, -12.0 + 6.0 * uniform(random)); };
      const auto on_grid = [](const double x) { return spacing * std::round(x / spacing); };
      Vec3 foot(spacing * (1.0 + 6.0 * uniform(random)), spacing * (1.0 + 6.0 * uniform(random)),
                0.0);
      if (n % 4 == 1) // near a grid line
        foot.y() = on_grid(foot.y()) + hair();
      if (n % 4 == 2) // near a vertex
        foot = Vec3(on_grid(foot.x()), on_grid(foot.y()), 0.0) +
               hair() * Vec3(uniform(random) - 0.5, uniform(random) - 0.5, 0.0);
      const double overlap = radius * (1.0e-3 + 0.05 * uniform(random));
      c.add(foot + (radius - overlap) * up,
            Vec3(0.1 * uniform(random), 0.1 * uniform(random), -0.01));
    }
  c.update();
  for (int step = 0; step < 20; ++step)
    {
      c.step(false);
      c.expect_same_forces("step " + std::to_string(step), 1.0e-8); // snapped points
    }
  // Oracle: every sphere touches the plane once.
  EXPECT_EQ(c.mesh.n_contacts(), c.on_mesh.size());

  // The vertex loads carry the same total force, and the moment of the forces at their contact
  // points (no rolling resistance here, so that is the wall's total moment).
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (std::size_t v = 0; v < c.mesh.vertices().size(); ++v)
    {
      force += c.mesh.vertex_loads()[v];
      moment += c.mesh.vertices()[v].cross(c.mesh.vertex_loads()[v]);
    }
  EXPECT_LT((force - c.mesh.total_force()).norm(), 1e-12 * c.mesh.total_force().norm());
  EXPECT_LT((moment - c.mesh.total_moment()).norm(), 1e-12 * c.mesh.total_moment().norm());
  // So do the triangle forces, however the edge and vertex contacts among them were shared.
  // Tolerance: as above, the same forces in shares summed in another order.
  Vec3 on_triangles = Vec3::Zero();
  for (const Vec3 &f : c.mesh.triangle_forces())
    on_triangles += f;
  EXPECT_LT((on_triangles - c.mesh.total_force()).norm(), 1e-12 * c.mesh.total_force().norm());
}

TEST(TriangleMeshWall, ConcaveCornerGivesTwoContacts)
{
  // The floor z = 0 and the wall x = 0, 0 <= y, z, x <= 4 h, one mesh sharing the crease's
  // vertices. A sphere in the corner touches both faces: two distinct contacts.
  TriangleMeshWallParameters p = flat_grid(4);
  const std::uint32_t        n_floor = p.vertices.size();
  for (int k = 1; k <= 4; ++k) // the wall's rows above the crease x = 0, z = k h
    for (int j = 0; j <= 4; ++j)
      p.vertices.emplace_back(0.0, j * spacing, k * spacing);
  const auto v = [n_floor](const int j, const int k) {
    return k == 0 ? std::uint32_t(j * 5) : std::uint32_t(n_floor + (k - 1) * 5 + j);
  };
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      {
        p.triangles.push_back({v(j, k), v(j + 1, k), v(j + 1, k + 1)});
        p.triangles.push_back({v(j, k), v(j + 1, k + 1), v(j, k + 1)});
      }
  TriangleMeshWall mesh  = make_mesh(p);
  PlaneWall        floor = make_floor();
  PlaneWall        wall  = make_floor(Vec3::Zero(), Vec3::UnitX());
  ParticleStore    on_mesh;
  on_mesh.add(Vec3(radius - 2.0e-5, 2.3 * spacing, radius - 1.0e-5), radius, density, 0);
  ParticleStore on_planes = on_mesh;
  mesh.update_candidates(on_mesh, skin, {});
  floor.update_candidates(on_planes, skin, {});
  wall.update_candidates(on_planes, skin, {});
  mesh.add_forces(on_mesh, dt);
  floor.add_forces(on_planes, dt);
  wall.add_forces(on_planes, dt);
  // Oracle: two distinct local minima of the distance, two contacts, each the plane's force
  // (oracles.md Contact: 4/3 Y* sqrt(R) delta^(3/2) along x and along z). Tolerance as for
  // the flat comparison.
  EXPECT_EQ(mesh.n_contacts(), 2u);
  EXPECT_LT((on_mesh.force[0] - on_planes.force[0]).norm(), 1.0e-9 * on_planes.force[0].norm());
  EXPECT_NEAR(on_mesh.force[0].x(), hertz_force(2.0e-5), 1.0e-9 * hertz_force(2.0e-5));
  EXPECT_NEAR(on_mesh.force[0].z(), hertz_force(1.0e-5), 1.0e-9 * hertz_force(1.0e-5));
}

namespace
{
  /// An icosahedron subdivided @p levels times, its vertices pushed onto the sphere of radius
  /// @p sphere_radius round the origin: a convex polyhedron.
  TriangleMeshWallParameters
  icosphere(const int levels, const double sphere_radius)
  {
    const double               g = (1.0 + std::sqrt(5.0)) / 2.0;
    TriangleMeshWallParameters p;
    p.name     = "icosphere";
    p.vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                  {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    p.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9},
                   {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2},
                   {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10},
                   {8, 6, 7}, {9, 8, 1}};
    for (int level = 0; level < levels; ++level)
      {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint;
        const auto middle = [&](std::uint32_t a, std::uint32_t b) {
          const auto key = std::minmax(a, b);
          const auto found = midpoint.find(key);
          if (found != midpoint.end())
            return found->second;
          p.vertices.push_back(0.5 * (p.vertices[a] + p.vertices[b]));
          return midpoint[key] = p.vertices.size() - 1;
        };
        std::vector<Triangle> finer;
        for (const Triangle &t : p.triangles)
          {
            const std::uint32_t ab = middle(t[0], t[1]), bc = middle(t[1], t[2]),
                                ca = middle(t[2], t[0]);
            finer.insert(finer.end(),
                         {{t[0], ab, ca}, {t[1], bc, ab}, {t[2], ca, bc}, {ab, bc, ca}});
          }
        p.triangles = finer;
      }
    for (Vec3 &x : p.vertices)
      x *= sphere_radius / x.norm();
    p.material    = steel;
    p.interaction = interaction;
    return p;
  }

  /// Distance from x to the triangle abc, computed independently of the wall (no snapping):
  /// the foot in the plane when inside, else the nearest of the three clamped segments.
  double
  brute_force_distance(const Vec3 &x, const Vec3 &a, const Vec3 &b, const Vec3 &c)
  {
    const Vec3 n    = (b - a).cross(c - a).normalized();
    const Vec3 foot = x - (x - a).dot(n) * n;
    const bool inside = (b - a).cross(foot - a).dot(n) >= 0 &&
                        (c - b).cross(foot - b).dot(n) >= 0 &&
                        (a - c).cross(foot - c).dot(n) >= 0;
    if (inside)
      return (x - foot).norm();
    double nearest = HUGE_VAL;
    for (const auto &[p, q] : {std::pair(a, b), std::pair(b, c), std::pair(c, a)})
      {
        const double t = std::clamp((x - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
        nearest        = std::min(nearest, (x - p - t * (q - p)).norm());
      }
    return nearest;
  }

  /// @p n spheres at random just outside the sphere of @p sphere_radius [m] round the origin,
  /// their centres up to R further out.
  ParticleStore
  spheres_round(const double sphere_radius, const int n)
  {
    ParticleStore                          particles;
    std::mt19937                           random(7);
    std::normal_distribution<double>       normal;
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int k = 0; k < n; ++k)
      {
        const Vec3 direction = Vec3(normal(random), normal(random), normal(random)).normalized();
        particles.add((sphere_radius + 1.0e-9 + radius * uniform(random)) * direction, radius,
                      density, 0, Vec3(uniform(random), uniform(random), uniform(random)));
      }
    return particles;
  }
} // namespace

TEST(TriangleMeshWall, ConvexPolyhedronGivesOneHertzContactPerTouchingSphere)
{
  // 5120 triangles on a sphere of 0.1 m; 3000 spheres at random outside it (hence outside the
  // polyhedron, where the nearest point is unique), many within R of an edge or a vertex.
  const double                     sphere_radius = 0.1;
  const TriangleMeshWallParameters p             = icosphere(4, sphere_radius);
  TriangleMeshWall                 mesh          = make_mesh(p);
  ParticleStore                    particles     = spheres_round(sphere_radius, 3000);
  for (Vec3 &v : particles.velocity)
    v = Vec3::Zero(); // at rest: the force is the undamped Hertz force
  mesh.update_candidates(particles, skin, {});
  mesh.add_forces(particles, dt);
  std::size_t n_touching = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    {
      double distance = HUGE_VAL;
      for (const Triangle &t : p.triangles)
        distance = std::min(distance, brute_force_distance(particles.position[i], p.vertices[t[0]],
                                                           p.vertices[t[1]], p.vertices[t[2]]));
      const double expected = distance < radius ? hertz_force(radius - distance) : 0.0;
      n_touching += distance < radius;
      // Oracle: oracles.md Contact at the brute-force distance; a double count would double it,
      // a lost contact zero it. Tolerance: 1e-9 of the force at a tenth of R of overlap covers
      // the rounding of distances of order 0.1 m (1e-17 m) at any overlap.
      EXPECT_NEAR(particles.force[i].norm(), expected, 1.0e-9 * hertz_force(0.1 * radius))
        << "particle " << i << " at distance " << distance;
    }
  // Oracle: a convex surface has one nearest point, so one contact per touching sphere.
  EXPECT_EQ(mesh.n_contacts(), n_touching);
  EXPECT_GT(n_touching, 1000u); // the test did exercise many contacts
}

TEST(TriangleMeshWall, LoadsDoNotDependOnTheNumberOfThreads)
{
  // Thousands of moving spheres round a convex polyhedron, run once on one thread and once on
  // four: the loads are summed serially in a fixed order, so they must agree bit for bit.
  const double     sphere_radius = 0.1;
  TriangleMeshWall one_thread    = make_mesh(icosphere(4, sphere_radius));
  TriangleMeshWall four_threads  = make_mesh(icosphere(4, sphere_radius));
  ParticleStore    a             = spheres_round(sphere_radius, 3000);
  ParticleStore    b             = a;
  one_thread.update_candidates(a, skin, {});
  four_threads.update_candidates(b, skin, {});
  const int threads = omp_get_max_threads();
  for (int step = 0; step < 5; ++step)
    {
      omp_set_num_threads(1);
      one_thread.add_forces(a, dt);
      omp_set_num_threads(4);
      four_threads.add_forces(b, dt);
    }
  omp_set_num_threads(threads);
  // Oracle: determinism. Exact: the same operations in the same order.
  EXPECT_EQ(one_thread.total_force(), four_threads.total_force());
  EXPECT_EQ(one_thread.total_moment(), four_threads.total_moment());
  EXPECT_EQ(one_thread.triangle_forces(), four_threads.triangle_forces());
  EXPECT_EQ(a.force, b.force);
  EXPECT_EQ(a.torque, b.torque);
  EXPECT_GT(one_thread.n_contacts(), 1000u);
}

TEST(TriangleMeshWall, TriangleForcesAddUpToTheLoadOnTheWall)
{
  FlatComparison c;
  c.add(over_face + (radius - 1.0e-5) * up, Vec3(0.1, 0.0, 0.0), Vec3(0.0, 5.0, 0.0));
  c.add(over_edge + Vec3(2 * spacing, 0, radius - 2.0e-5), Vec3(0.0, 0.1, 0.0));
  c.add(interior_vertex + Vec3(-2 * spacing, 0, radius - 3.0e-5));
  c.update();
  for (int step = 0; step < 10; ++step)
    c.step(false);
  Vec3 sum = Vec3::Zero(), on_particles = Vec3::Zero(), moment_on_particles = Vec3::Zero();
  for (const Vec3 &f : c.mesh.triangle_forces())
    sum += f;
  for (std::size_t i = 0; i < c.on_mesh.size(); ++i)
    {
      on_particles += c.on_mesh.force[i];
      moment_on_particles += c.on_mesh.position[i].cross(c.on_mesh.force[i]) + c.on_mesh.torque[i];
    }
  // Oracle: Newton's third law, triangle by triangle and in total, and the balance of angular
  // momentum about the origin. Tolerance: the same numbers summed in another order.
  EXPECT_LT((sum - c.mesh.total_force()).norm(), 1.0e-12 * sum.norm());
  EXPECT_LT((c.mesh.total_force() + on_particles).norm(), 1.0e-12 * sum.norm());
  EXPECT_LT((c.mesh.total_moment() + moment_on_particles).norm(), 1.0e-12 * sum.norm() * 0.1);
  // Oracle: the face contact loads exactly the triangle it lies in (index 2 (4 n + 4) + 0 for
  // the square at (4, 4), lower triangle) and no other triangle of its square.
  const std::size_t face_triangle = 2 * (4 * 8 + 4);
  EXPECT_EQ(c.mesh.triangle_forces()[face_triangle], -c.on_mesh.force[0]);
  EXPECT_EQ(c.mesh.triangle_forces()[face_triangle + 1], Vec3::Zero());
  // Oracle: the loaded triangles are those with a force, each once: 1 (face) + 2 (edge) + 6
  // (vertex).
  std::vector<std::uint32_t> loaded = c.mesh.loaded_triangles(), nonzero;
  for (std::uint32_t t = 0; t < c.mesh.triangle_forces().size(); ++t)
    if (c.mesh.triangle_forces()[t] != Vec3::Zero())
      nonzero.push_back(t);
  std::sort(loaded.begin(), loaded.end());
  EXPECT_EQ(loaded, nonzero);
  EXPECT_EQ(loaded.size(), 9u);
  // Lifted off the mesh, the particles leave no force behind on any triangle.
  for (Vec3 &x : c.on_mesh.position)
    x += 2.0 * radius * up;
  c.update();
  c.step(false);
  EXPECT_TRUE(c.mesh.loaded_triangles().empty());
  for (const Vec3 &f : c.mesh.triangle_forces())
    ASSERT_EQ(f, Vec3::Zero());
}

namespace
{
  /// The triangles of @p p that have every vertex of @p corners.
  std::vector<std::size_t>
  triangles_with(const TriangleMeshWallParameters &p, const std::vector<std::uint32_t> &corners)
  {
    std::vector<std::size_t> found;
    for (std::size_t t = 0; t < p.triangles.size(); ++t)
      if (std::all_of(corners.begin(), corners.end(), [&](const std::uint32_t v) {
            return std::find(p.triangles[t].begin(), p.triangles[t].end(), v) != p.triangles[t].end();
          }))
        found.push_back(t);
    return found;
  }

  /// The angle [rad] of triangle @p t of @p p at its vertex @p v, by the law of cosines' dot product.
  double
  corner_angle(const TriangleMeshWallParameters &p, const std::size_t t, const std::uint32_t v)
  {
    std::vector<Vec3> legs;
    for (const std::uint32_t w : p.triangles[t])
      if (w != v)
        legs.push_back(p.vertices[w] - p.vertices[v]);
    return std::acos(legs[0].dot(legs[1]) / (legs[0].norm() * legs[1].norm()));
  }

  /// Presses one sphere at rest onto @p foot of the mesh @p p (overlap R / 100) and checks that
  /// the triangles @p sharing the nearest feature carry @p shares of the force on the wall, and
  /// the others nothing. Tolerance: a share is computed here from acos and in the wall from
  /// atan2, 1e-15 apart; the forces are those shares of one force, so 1e-14 of it.
  void
  expect_shared(const TriangleMeshWallParameters &p, const Vec3 &foot,
                const std::vector<std::size_t> &sharing, const std::vector<double> &shares)
  {
    TriangleMeshWall mesh = make_mesh(p);
    ParticleStore    particles;
    particles.add(foot + (radius - 0.01 * radius) * up, radius, density, 0);
    mesh.update_candidates(particles, skin, {});
    mesh.add_forces(particles, dt);
    ASSERT_EQ(mesh.n_contacts(), 1u);
    const Vec3 on_wall = mesh.total_force();
    Vec3       sum     = Vec3::Zero();
    for (std::size_t t = 0; t < p.triangles.size(); ++t)
      {
        const auto   k     = std::find(sharing.begin(), sharing.end(), t) - sharing.begin();
        const double share = k < static_cast<long>(sharing.size()) ? shares[k] : 0.0;
        EXPECT_LT((mesh.triangle_forces()[t] - share * on_wall).norm(), 1.0e-14 * on_wall.norm())
          << "triangle " << t << ", share " << share;
        sum += mesh.triangle_forces()[t];
      }
    // Oracle: the split moves no force: the triangles' forces add up to the wall's (the shares
    // sum to 1 to a few ulp).
    EXPECT_LT((sum - on_wall).norm(), 1.0e-14 * on_wall.norm());
  }
} // namespace

TEST(TriangleMeshWall, EdgeContactLoadsEachOfItsTwoTrianglesHalf)
{
  // The grid-line edge from vertex (4, 4) to (5, 4), shared by two coplanar triangles.
  const TriangleMeshWallParameters p       = flat_grid(8);
  const std::vector<std::size_t>   sharing = triangles_with(p, {4 * 9 + 4, 4 * 9 + 5});
  ASSERT_EQ(sharing.size(), 2u);
  // Oracle: each triangle subtends pi at a point of the edge: half the force each.
  expect_shared(p, over_edge, sharing, {0.5, 0.5});
  expect_shared(p, over_diagonal, triangles_with(p, {4 * 9 + 4, 5 * 9 + 5}), {0.5, 0.5});
}

TEST(TriangleMeshWall, VertexContactLoadsItsTrianglesByTheirAnglesThere)
{
  // The grid's interior vertex: of its six triangles, four have 45 degrees there and two 90, so
  // equal sixths would not be the pressure's split; then a fan of five unequal triangles.
  const TriangleMeshWallParameters grid    = flat_grid(8);
  const std::uint32_t              vertex  = 4 * 9 + 4;
  const std::vector<std::size_t>   sharing = triangles_with(grid, {vertex});
  std::vector<double>              shares;
  for (const std::size_t t : sharing)
    shares.push_back(corner_angle(grid, t, vertex) / (2.0 * M_PI));
  const auto n_shares = [&](const double share) {
    return std::count_if(shares.begin(), shares.end(), [&](double s) { return std::abs(s - share) < 1e-15; });
  };
  EXPECT_EQ(n_shares(0.125), 4);
  EXPECT_EQ(n_shares(0.25), 2);
  // Oracle: a pressure spread evenly round the vertex loads each triangle with the part of the
  // circle round the vertex that it covers, its angle there over 2 pi.
  expect_shared(grid, interior_vertex, sharing, shares);

  TriangleMeshWallParameters fan = flat_grid(1); // for the material and interaction
  const std::vector<double>  degrees{0.0, 50.0, 130.0, 200.0, 290.0};
  fan.vertices = {Vec3::Zero()};
  fan.triangles.clear();
  for (std::size_t k = 0; k < degrees.size(); ++k)
    {
      const double a = degrees[k] * M_PI / 180.0;
      fan.vertices.emplace_back(2.0 * spacing * std::cos(a), 2.0 * spacing * std::sin(a), 0.0);
      fan.triangles.push_back({0, std::uint32_t(k + 1), std::uint32_t((k + 1) % degrees.size() + 1)});
    }
  std::vector<std::size_t> all(fan.triangles.size());
  std::vector<double>      fan_shares;
  for (std::size_t t = 0; t < all.size(); ++t)
    {
      all[t] = t;
      fan_shares.push_back(corner_angle(fan, t, 0) / (2.0 * M_PI));
    }
  expect_shared(fan, Vec3::Zero(), all, fan_shares); // 50, 80, 70, 90 and 70 degrees of 360
}

TEST(TriangleMeshWall, RigidlyMovingMeshPushesLikeAMovingPlane)
{
  // The mesh and the plane move with the same velocity (up into the sphere and sideways), the
  // first through its vertices, the second as a whole; the sphere is held still.
  const Vec3       v(0.02, 0.01, 0.05);
  TriangleMeshWall mesh  = make_mesh(flat_grid(8, v));
  PlaneWall        plane = make_floor(v);
  ParticleStore    on_mesh;
  on_mesh.add(over_diagonal + (radius - 1.0e-6) * up, radius, density, 0);
  ParticleStore on_plane = on_mesh;
  mesh.update_candidates(on_mesh, skin, {});
  plane.update_candidates(on_plane, skin, {});
  for (int step = 0; step < 200; ++step)
    {
      clear_forces(on_mesh);
      clear_forces(on_plane);
      mesh.add_forces(on_mesh, dt);
      plane.add_forces(on_plane, dt);
      mesh.move(dt);
      plane.move(dt);
      // Oracle: the analytic moving plane (damping and friction from the wall velocity).
      // Tolerance: vertex and plane positions are advanced separately, rounding 1e-18 m a step
      // against overlaps of 1e-6 m and more.
      EXPECT_LT((on_mesh.force[0] - on_plane.force[0]).norm(), 1.0e-9 * on_plane.force[0].norm())
        << "step " << step;
    }
  // Oracle: the rebuild criterion, vertex displacement > skin / 2: 200 us at 0.055 m/s is
  // 1.1e-5 m, far below; 0.03 s more is 1.6e-3 m > 1.5e-3 m.
  EXPECT_FALSE(mesh.needs_update(skin));
  mesh.move(0.03);
  EXPECT_TRUE(mesh.needs_update(skin));
}

TEST(TriangleMeshWall, VertexMotionGivesTheContactItsVelocity)
{
  // The structure moves the vertices itself: each vertex gets a velocity linear in x, so the
  // wall's velocity at a contact point is the barycentric interpolation of it, which equals the
  // linear field there. A plane moving with the field's value at the contact point is the oracle.
  TriangleMeshWall  mesh = make_mesh(flat_grid(8));
  const auto        field = [](const Vec3 &x) { return Vec3(0.0, 0.0, 0.02 + 3.0 * x.x()); };
  std::vector<Vec3> velocities;
  for (const Vec3 &x : mesh.vertices())
    velocities.push_back(field(x));
  mesh.set_vertex_motion(mesh.vertices(), velocities);
  PlaneWall     plane = make_floor(field(over_face));
  ParticleStore on_mesh;
  on_mesh.add(over_face + (radius - 1.0e-6) * up, radius, density, 0);
  ParticleStore on_plane = on_mesh;
  mesh.update_candidates(on_mesh, skin, {});
  plane.update_candidates(on_plane, skin, {});
  mesh.add_forces(on_mesh, dt);
  plane.add_forces(on_plane, dt);
  // Oracle: barycentric interpolation reproduces a linear field exactly; the damping force then
  // equals the plane's. Tolerance: rounding of the interpolation, 1e-16 relative.
  EXPECT_LT((on_mesh.force[0] - on_plane.force[0]).norm(), 1.0e-9 * on_plane.force[0].norm());
  EXPECT_THROW(mesh.set_vertex_motion(mesh.vertices(), {}), InputError);
}

TEST(TriangleMeshWall, HistoryFollowsTheParticlesThroughAReordering)
{
  FlatComparison reference, reordered;
  for (int i = 0; i < 3; ++i)
    {
      const Vec3 centre = over_face + Vec3(-2.0 * i * spacing, 0.0, radius - 1.0e-5 * (i + 1));
      reference.add(centre, Vec3(0.5, 0.2 * i, 0.0));
      reordered.add(centre, Vec3(0.5, 0.2 * i, 0.0));
    }
  reference.update();
  reordered.update();
  for (int step = 0; step < 200; ++step)
    {
      if (step == 100)
        {
          // New slot 0 holds old slot 2, new slot 1 old slot 0; old slot 1 is dropped.
          reordered.on_mesh.reorder({2, 0});
          reordered.on_plane.reorder({2, 0});
          reordered.mesh.update_candidates(reordered.on_mesh, skin, {1, invalid_slot, 0});
          reordered.plane.update_candidates(reordered.on_plane, skin, {1, invalid_slot, 0});
        }
      reference.step(true);
      reordered.step(true);
      // Oracle: a reordering changes no physics. Exact: the same operations on the same numbers.
      const ParticleStore &b = reordered.on_mesh;
      for (std::size_t k = 0; k < b.size(); ++k)
        EXPECT_EQ(b.force[k], reference.on_mesh.force[b.id[k]])
          << "step " << step << ", particle " << b.id[k];
      reordered.expect_same_forces("step " + std::to_string(step));
    }
}

TEST(TriangleMeshWall, RejectsDegenerateEmptyAndOutOfRangeMeshes)
{
  // Oracle: style.md, every message names the wall and the offending item.
  const auto message_of = [](TriangleMeshWallParameters p) {
    try
      {
        TriangleMeshWall mesh(std::move(p));
      }
    catch (const InputError &e)
      {
        return std::string(e.what());
      }
    return std::string("accepted");
  };
  TriangleMeshWallParameters collinear = flat_grid(1);
  collinear.vertices.emplace_back(2.0 * spacing, 0.0, 0.0);
  collinear.triangles.push_back({0, 1, 4}); // (0,0), (h,0), (2h,0): on one line
  EXPECT_NE(message_of(collinear).find("'flat': triangle 2 (vertices 0, 1, 4)"), std::string::npos)
    << message_of(collinear);

  TriangleMeshWallParameters empty;
  empty.name = "nothing";
  EXPECT_NE(message_of(empty).find("'nothing': the mesh has 0 vertices and 0 triangles"),
            std::string::npos);

  TriangleMeshWallParameters out_of_range = flat_grid(1);
  out_of_range.triangles.push_back({0, 1, 9});
  EXPECT_NE(message_of(out_of_range).find("triangle 2 vertex index' = 9"), std::string::npos)
    << message_of(out_of_range);
}
