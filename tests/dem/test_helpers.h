#pragma once
// Small pieces several DEM tests share: zeroing the forces between steps of a hand-driven wall
// test, the triangles of a square grid of vertices (the flat meshes of the wall tests), and the
// Hertz–Mindlin table of a MaterialTable (for the tests that drive a kernel by hand).
#include "dem/material_table.h"
#include "dem/particles.h"
#include "dem/wall/triangle_mesh_wall.h"

#include <cstdint>
#include <vector>

namespace floe::dem::test_helpers
{
  /// Zeroes every particle's force and torque.
  inline void
  clear_forces(ParticleStore &particles)
  {
    for (std::size_t i = 0; i < particles.size(); ++i)
      particles.force[i] = particles.torque[i] = Vec3::Zero();
  }

  /// The pair table of @p materials, built with the default law, Hertz–Mindlin.
  inline const LawTable<HertzMindlin> &
  hertz_pairs(const MaterialTable &materials)
  {
    return std::get<LawTable<HertzMindlin>>(materials.pairs());
  }

  /// The 2 n^2 triangles of an (n+1) x (n+1) grid of vertices numbered j (n+1) + i, every square
  /// cut along the same diagonal: an interior vertex is shared by six triangles.
  inline std::vector<TriangleMeshWall::Triangle>
  grid_triangles(const int n)
  {
    std::vector<TriangleMeshWall::Triangle> triangles;
    const auto v = [n](const int i, const int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        {
          triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
          triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
        }
    return triangles;
  }
} // namespace floe::dem::test_helpers
