#pragma once
// The DEM's wall that stands for the structure: a triangle-mesh wall of the structure's wetted
// surface (for the cone, the same vertices in the same order as the structure's, so that the
// surface map is vertex by vertex), of the structure's material, touching the ice with the
// scene's interaction properties. This is where the structure's elastic material becomes a DEM
// contact material.
#include "dem/material.h"
#include "dem/wall/triangle_mesh_wall.h"
#include "structure/structure_parameters.h"

#include <array>
#include <cstdint>
#include <vector>

namespace floe::coupling
{
  /// The wall of the surface @p vertices [m] and @p triangles at rest, moving with @p velocity
  /// [m/s] (a rigid surface's prescribed motion; zero where the coupling moves it).
  dem::TriangleMeshWallParameters structure_wall(std::vector<dem::Vec3>                   vertices,
                                                 std::vector<std::array<std::uint32_t, 3>> triangles,
                                                 const structure::ElasticMaterial        &material,
                                                 const dem::InteractionProperties        &interaction,
                                                 const dem::Vec3                         &velocity);
} // namespace floe::coupling
