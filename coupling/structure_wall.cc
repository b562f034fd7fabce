#include "coupling/structure_wall.h"

namespace floe::coupling
{
  dem::TriangleMeshWallParameters
  structure_wall(std::vector<dem::Vec3> vertices, std::vector<std::array<std::uint32_t, 3>> triangles,
                 const structure::ElasticMaterial &material, const dem::InteractionProperties &interaction,
                 const dem::Vec3 &velocity)
  {
    dem::TriangleMeshWallParameters wall;
    wall.name        = "structure";
    wall.material    = dem::Material{"structure", material.youngs_modulus, material.poisson_ratio, material.density};
    wall.interaction = interaction;
    wall.velocity    = velocity;
    wall.vertices    = std::move(vertices);
    wall.triangles   = std::move(triangles);
    return wall;
  }
} // namespace floe::coupling
