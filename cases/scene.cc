#include "cases/scene.h"

#include "cases/ice_sheet.h"
#include "coupling/structure_wall.h"
#include "dem/wall/stl_reader.h"

namespace floe::cases
{
  namespace
  {
    /// The DEM system of the scene's ice: the sheet, its bonds and the water (not initialized).
    std::unique_ptr<dem::System>
    make_ice(const Scene &scene)
    {
      const structure::ConeGeometry &cone = scene.structure.model.cone;
      auto system = std::make_unique<dem::System>(make_ice_sheet(scene.ice, scene.water, cone),
                                                  dem::MaterialTable({scene.ice.material}, scene.ice.interaction,
                                                                     scene.ice.contact_law),
                                                  ice_system_parameters(scene.run, scene.ice, cone));
      system->add_bonds(scene.ice.bonds);
      if (scene.water.enabled)
        {
          // A current that follows the ice starts with it: at rest where the drift has a ramp.
          dem::WaterParameters water = scene.water.model;
          if (scene.water.current_follows_drift)
            water.current_velocity = dem::Vec3(scene.ice.drift().speed_at(0.0), 0.0, 0.0);
          system->set_water(water);
        }
      return system;
    }
  } // namespace

  Simulation
  Scene::build(dealii::TimerOutput &timer) const
  {
    Simulation simulation;
    simulation.system = make_ice(*this);
    std::vector<dem::Vec3>                     vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    if (structure.surface == "stl")
      {
        dem::StlMesh stl = dem::read_stl(structure.stl_file);
        vertices = std::move(stl.vertices), triangles = std::move(stl.triangles);
      }
    else
      {
        simulation.structure = structure::Structure::make(structure.model);
        const std::vector<dem::Vec3> &surface = simulation.structure->surface_vertices();
        vertices.assign(surface.begin(), surface.end());
        triangles = simulation.structure->surface_triangles();
      }
    simulation.system->add_wall(dem::TriangleMeshWall(coupling::structure_wall(
      std::move(vertices), std::move(triangles), structure.model.material, structure.interaction,
      structure.rigid_velocity)));
    if (ice.side_boundary == SideBoundary::walls)
      for (const dem::PlaneWall::Parameters &wall : ice_side_walls(ice, simulation.system->particles()))
        simulation.system->add_wall(dem::PlaneWall(wall));
    simulation.system->initialize();
    if (ice.window_length > 0.0)
      simulation.inflow.emplace(ice_inflow(ice, water, structure.model.cone));
    if (ice.drift_ramp_time > 0.0)
      simulation.ramp.emplace(ice.drift(), water.enabled && water.current_follows_drift
                                             ? std::optional<dem::WaterParameters>(water.model)
                                             : std::nullopt);
    simulation.loop = std::make_unique<coupling::CoSimulation>(*simulation.system, 0, simulation.structure.get(),
                                                               coupling, timer);
    return simulation;
  }
} // namespace floe::cases
