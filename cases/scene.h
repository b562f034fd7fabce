#pragma once
// A scene file (.prm, deal.II's ParameterHandler) turned into a simulation: level ice drifting
// against the cone, rigid (the study's set-up, cases.md section 2) or elastic or modal (section
// 3), coupled every step or every n steps. One struct per topic declares its parameters once
// (name, unit, range, meaning, default) and parses them into the plain structs the solvers take;
// only this file and floe.cc speak to ParameterHandler.
#include "coupling/co_simulation.h"
#include "dem/system.h"
#include "structure/structure_model.h"

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>

namespace floe::cases
{
  using dem::Vec3;
  /// Run control: how long, which step, how often to write.
  struct RunParameters
  {
    double       end_time         = 0.5;   ///< simulated time [s]
    double       time_step        = 0.0;   ///< [s]; 0 picks the recommended step
    double       frame_interval   = 0.02;  ///< between VTK frames [s]
    double       force_interval   = 2e-4;  ///< between rows of forces.csv [s]
    double       progress_seconds = 10.0;  ///< wall time between progress lines [s]
    double       checkpoint_interval = 0.1; ///< simulated time between checkpoints [s]; 0: on interrupt only
    unsigned int threads          = 0;     ///< 0: all cores

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };

  /// The level ice: an HCP sheet of bonded spheres drifting along +x towards the structure.
  struct IceParameters
  {
    double       width = 0.6, length = 0.6; ///< across (y) and along (x) the drift [m]
    double       particle_diameter = 0.0123; ///< [m]
    unsigned int n_layers          = 2;
    dem::Material              material{"ice", 1.0e8, 0.3, 900.0};
    dem::InteractionProperties interaction{0.1, 0.3, 0.0};
    double       drift_speed   = 0.1;  ///< [m/s]
    double       initial_gap   = 0.005; ///< sheet front to the structure at the waterline [m]
    double       pusher_depth  = 0.025; ///< the back strip driven at the drift speed [m]
    dem::ParallelBondParameters bonds;

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };

  /// The structure: the cone (rigid, elastic or modal; its wetted surface is the DEM's mesh
  /// wall), or a rigid surface read from an STL file; how it meets the ice; how often it
  /// exchanges with the DEM.
  struct StructureParameters
  {
    std::string                    surface = "cone"; ///< cone | stl
    std::string                    stl_file;
    structure::StructureParameters model;
    dem::InteractionProperties     interaction{0.1, 0.3, 0.0};
    unsigned int                   steps_per_exchange = 1;
    Vec3                           rigid_velocity = Vec3::Zero(); ///< rigid mode's prescribed motion [m/s]

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };

  /// What a scene builds: the DEM system with the structure's surface as its wall 0, the
  /// structure (none for an STL surface) and the loop that couples them.
  struct Simulation
  {
    std::unique_ptr<dem::System>             system;
    std::unique_ptr<structure::Structure>    structure;
    std::unique_ptr<coupling::CoSimulation>  loop;

    void step() { loop ? loop->step() : system->step(); }
    const dem::TriangleMeshWall &wall() const;

    /// Throws dem::InstabilityError when a particle's centre lies inside the cone's surface at
    /// rest by more than its radius plus @p surface_motion [m] (the largest displacement of the
    /// surface now): it went through the wall, the contact too soft for the speed or the step
    /// too long.
    void check_no_particle_inside(const structure::ConeGeometry &cone, double surface_motion) const;
  };

  /// All of a scene.
  struct Scene
  {
    RunParameters        run;
    IceParameters        ice;
    bool                 water_enabled = true;
    dem::WaterParameters water;
    StructureParameters  structure;

    /// Declares every parameter, reads @p file, then applies the "section/key=value" overrides.
    /// Throws dem::InputError with the parameter's name on any bad value.
    static Scene read(const std::string &file, const std::vector<std::string> &overrides,
                      dealii::ParameterHandler &prm);

    /// Builds the simulation (DEM initialized: bonds formed, time step checked; the structure's
    /// FE system and modes where elastic or modal).
    Simulation build() const;
  };
} // namespace floe::cases
