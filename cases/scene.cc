#include "cases/scene.h"

#include "dem/input_error.h"
#include "dem/lattice.h"
#include "dem/wall/stl_reader.h"
#include "dem/wall/triangle_mesh_wall.h"

#include <deal.II/base/utilities.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace floe::cases
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;
  using dem::Vec3;

  namespace
  {
    void
    declare_material(ParameterHandler &prm, const dem::Material &m)
    {
      prm.declare_entry("youngs modulus", std::to_string(m.youngs_modulus), Double(0), "E [Pa], > 0");
      prm.declare_entry("poisson ratio", std::to_string(m.poisson_ratio), Double(-1, 0.5), "nu [-], in (-1, 0.5)");
      prm.declare_entry("density", std::to_string(m.density), Double(0), "rho [kg/m^3], > 0");
    }

    void
    parse_material(ParameterHandler &prm, dem::Material &m)
    {
      m.youngs_modulus = prm.get_double("youngs modulus");
      m.poisson_ratio  = prm.get_double("poisson ratio");
      m.density        = prm.get_double("density");
    }

    void
    declare_interaction(ParameterHandler &prm, const dem::InteractionProperties &i)
    {
      prm.declare_entry("restitution", std::to_string(i.restitution), Double(0, 1), "e [-], in (0, 1]");
      prm.declare_entry("friction", std::to_string(i.friction), Double(0), "mu [-], >= 0");
      prm.declare_entry("rolling friction", std::to_string(i.rolling_friction), Double(0),
                        "mu_r [-], >= 0; 0 switches rolling resistance off (the study gives no value)");
    }

    void
    parse_interaction(ParameterHandler &prm, dem::InteractionProperties &i)
    {
      i.restitution      = prm.get_double("restitution");
      i.friction         = prm.get_double("friction");
      i.rolling_friction = prm.get_double("rolling friction");
    }
  } // namespace

  void
  RunParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Run");
    prm.declare_entry("end time", "0.5", Double(0), "simulated time [s]");
    prm.declare_entry("time step", "0", Double(0), "[s]; 0 picks the recommended step");
    prm.declare_entry("frame interval", "0.02", Double(0), "between VTK frames [s]");
    prm.declare_entry("force interval", "0.0002", Double(0), "between rows of forces.csv [s]");
    prm.declare_entry("progress interval", "10", Double(0), "wall time between progress lines [s]");
    prm.declare_entry("checkpoint interval", "0.1", Double(0),
                      "simulated time between checkpoints [s]; 0: only when interrupted (SIGINT, SIGTERM)");
    prm.declare_entry("threads", "0", Integer(0, 1024), "0: all cores");
    prm.leave_subsection();
  }

  void
  RunParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Run");
    end_time         = prm.get_double("end time");
    time_step        = prm.get_double("time step");
    frame_interval   = prm.get_double("frame interval");
    force_interval   = prm.get_double("force interval");
    progress_seconds = prm.get_double("progress interval");
    checkpoint_interval = prm.get_double("checkpoint interval");
    threads          = prm.get_integer("threads");
    prm.leave_subsection();
    dem::require_positive("Run/end time", end_time, "s");
    dem::require_positive("Run/frame interval", frame_interval, "s");
    dem::require_positive("Run/force interval", force_interval, "s");
  }

  void
  IceParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Ice");
    prm.declare_entry("width", "0.6", Double(0), "across the drift (y) [m]");
    prm.declare_entry("length", "0.6", Double(0), "along the drift (x) [m]");
    prm.declare_entry("particle diameter", "0.0123", Double(0), "d [m]");
    prm.declare_entry("layers", "2", Integer(1, 100),
                      "HCP layers: 2 of 12.3 mm make 22.3 mm, near the study's 23 mm (cases.md 5)");
    declare_material(prm, dem::Material{"ice", 1.0e8, 0.3, 900.0});
    declare_interaction(prm, dem::InteractionProperties{0.1, 0.3, 0.0});
    prm.declare_entry("drift speed", "0.1", Double(0), "[m/s], along +x");
    prm.declare_entry("initial gap", "0.005", Double(0), "sheet front to the structure's waterline [m]");
    prm.declare_entry("pusher depth", "0.025", Double(0), "back strip driven at the drift speed [m]");
    prm.enter_subsection("Bonds");
    prm.declare_entry("tensile strength", "33e3", Double(0), "sigma_max [Pa] (the study's calibration)");
    prm.declare_entry("shear strength", "33e3", Double(0), "tau_max [Pa]");
    prm.declare_entry("radius ratio", "1", Double(0, 1), "lambda [-]: Rb = lambda min(R_i, R_j)");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void
  IceParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Ice");
    width             = prm.get_double("width");
    length            = prm.get_double("length");
    particle_diameter = prm.get_double("particle diameter");
    n_layers          = prm.get_integer("layers");
    parse_material(prm, material);
    parse_interaction(prm, interaction);
    drift_speed   = prm.get_double("drift speed");
    initial_gap   = prm.get_double("initial gap");
    pusher_depth  = prm.get_double("pusher depth");
    prm.enter_subsection("Bonds");
    bonds.youngs_modulus   = material.youngs_modulus;
    bonds.poisson_ratio    = material.poisson_ratio;
    bonds.tensile_strength = prm.get_double("tensile strength");
    bonds.shear_strength   = prm.get_double("shear strength");
    bonds.radius_ratio     = prm.get_double("radius ratio");
    prm.leave_subsection();
    prm.leave_subsection();
    dem::require_in_range("Ice/pusher depth", pusher_depth, "m", particle_diameter, dem::Bound::closed,
                          0.5 * length, dem::Bound::closed);
  }

  void
  StructureParameters::declare(ParameterHandler &prm)
  {
    const structure::StructureParameters d;
    const auto number = [](double x) {
      std::ostringstream s;
      s << x;
      return s.str();
    };
    prm.enter_subsection("Structure");
    prm.declare_entry("surface", "cone", Selection("cone|stl"), "the wetted surface: the cone, or a rigid STL surface");
    prm.declare_entry("stl file", "", dealii::Patterns::Anything(), "for surface = stl: ASCII or binary STL [m]");
    prm.declare_entry("mode", "rigid", Selection("rigid|elastic|modal"),
                      "rigid: fixed surface, no FE system (the study); elastic: full FE model; modal: its first modes");
    prm.declare_entry("cone angle", number(d.cone.cone_angle_degrees), Double(0, 90), "from horizontal [degrees]");
    prm.declare_entry("waterline diameter", number(d.cone.waterline_diameter), Double(0), "[m]");
    prm.declare_entry("neck depth", number(d.cone.neck_depth), Double(0), "below the waterline, where the shaft starts [m]");
    prm.declare_entry("height above waterline", number(d.cone.height_above_waterline), Double(0), "top of the cone [m]");
    prm.declare_entry("shaft depth", number(d.cone.shaft_depth), Double(0), "the foundation, below the waterline [m]");
    prm.declare_entry("solid", "false", Bool(), "a solid cone and shaft instead of a thin wall (cells around: a multiple of 4)");
    prm.declare_entry("wall thickness", number(d.wall_thickness), Double(0), "normal to the wall [m]; unused when solid");
    prm.declare_entry("cells around", std::to_string(d.cells_around), Integer(6, 4096), "finite elements round the axis");
    prm.declare_entry("cells through thickness", std::to_string(d.cells_through_thickness), Integer(1, 16), "");
    prm.declare_entry("cell length", number(d.cell_length), Double(0), "target element length along the wall [m]");
    prm.declare_entry("fe degree", std::to_string(d.fe_degree), Integer(1, 4), "Q_p elements; 2 keeps thin walls from locking");
    prm.declare_entry("surface subdivisions", std::to_string(d.surface_subdivisions), Integer(1, 64),
                      "DEM triangles: 2 s^2 per wetted FE face (16 x 15 faces, s = 5: 12,000, the study's 11,680)");
    declare_material(prm, dem::Material{"steel", d.material.youngs_modulus, d.material.poisson_ratio, d.material.density});
    declare_interaction(prm, dem::InteractionProperties{0.1, 0.3, 0.0});
    prm.declare_entry("foundation stiffness", "0", Double(0), "springs at the foundation [Pa/m]; 0: clamped");
    prm.declare_entry("top mass", "0", Double(0), "lumped on the top face [kg]");
    prm.declare_entry("damping ratio 1", "0.02", Double(0, 1), "Rayleigh: zeta at frequency 1 [-]");
    prm.declare_entry("damping ratio 2", "0.02", Double(0, 1), "Rayleigh: zeta at frequency 2 [-]");
    prm.declare_entry("damping frequency 1", "0", Double(0), "[Hz]; 0: the first natural frequency");
    prm.declare_entry("damping frequency 2", "0", Double(0), "[Hz]; 0: the second natural frequency");
    prm.declare_entry("hht alpha", "0", Double(0, 1.0 / 3.0), "0: Newmark average acceleration; up to 1/3: HHT numerical damping");
    prm.declare_entry("modes", std::to_string(d.n_modes), Integer(1, 200), "natural modes computed (and kept by the modal model)");
    prm.declare_entry("steps per exchange", "1", Integer(1, 100000), "DEM steps per structural step");
    prm.declare_entry("rigid velocity", "0, 0, 0", dealii::Patterns::List(Double(), 3, 3),
                      "mode = rigid: the surface's prescribed velocity vx, vy, vz [m/s] (0: fixed)");
    prm.leave_subsection();
  }

  void
  StructureParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Structure");
    surface  = prm.get("surface");
    stl_file = prm.get("stl file");
    structure::StructureParameters &m = model;
    m.mode                         = structure::parse_structure_mode(prm.get("mode"));
    m.cone.cone_angle_degrees      = prm.get_double("cone angle");
    m.cone.waterline_diameter      = prm.get_double("waterline diameter");
    m.cone.neck_depth              = prm.get_double("neck depth");
    m.cone.height_above_waterline  = prm.get_double("height above waterline");
    m.cone.shaft_depth             = prm.get_double("shaft depth");
    m.solid                        = prm.get_bool("solid");
    m.wall_thickness               = prm.get_double("wall thickness");
    m.cells_around                 = prm.get_integer("cells around");
    m.cells_through_thickness      = prm.get_integer("cells through thickness");
    m.cell_length                  = prm.get_double("cell length");
    m.fe_degree                    = prm.get_integer("fe degree");
    m.surface_subdivisions         = prm.get_integer("surface subdivisions");
    m.material.youngs_modulus      = prm.get_double("youngs modulus");
    m.material.poisson_ratio       = prm.get_double("poisson ratio");
    m.material.density             = prm.get_double("density");
    parse_interaction(prm, interaction);
    m.foundation_stiffness         = prm.get_double("foundation stiffness");
    m.top_mass                     = prm.get_double("top mass");
    m.damping.ratio_1              = prm.get_double("damping ratio 1");
    m.damping.ratio_2              = prm.get_double("damping ratio 2");
    m.damping.frequency_1          = prm.get_double("damping frequency 1");
    m.damping.frequency_2          = prm.get_double("damping frequency 2");
    m.integration.hht_alpha        = prm.get_double("hht alpha");
    m.n_modes                      = prm.get_integer("modes");
    steps_per_exchange             = prm.get_integer("steps per exchange");
    const std::vector<std::string> v = dealii::Utilities::split_string_list(prm.get("rigid velocity"));
    rigid_velocity = Vec3(std::stod(v[0]), std::stod(v[1]), std::stod(v[2]));
    prm.leave_subsection();
    if (surface == "stl" && stl_file.empty())
      throw dem::InputError("parameter 'Structure/stl file' is empty, but 'Structure/surface' = stl");
    if (rigid_velocity != Vec3::Zero() && m.mode != structure::StructureMode::rigid)
      throw dem::InputError("parameter 'Structure/rigid velocity' is set, but 'Structure/mode' = " +
                            structure::to_string(m.mode) + " (a prescribed motion is for the rigid mode)");
    if (surface == "stl" && m.mode != structure::StructureMode::rigid)
      throw dem::InputError("parameter 'Structure/mode' = " + structure::to_string(m.mode) +
                            " needs 'Structure/surface' = cone (an STL surface is rigid)");
    m.check();
  }

  namespace
  {
    /// The "Additional information" of a deal.II exception, on one line, without the stack.
    std::string
    what_deal_ii_says(const std::exception &e)
    {
      std::string text = e.what();
      const auto begin = text.find("Additional information:");
      if (begin != std::string::npos)
        text = text.substr(begin + 23);
      const auto end = text.find("Stacktrace:");
      if (end != std::string::npos)
        text = text.substr(0, end);
      // Join the lines, dropping deal.II's rules of dashes and the indentation.
      std::string        one_line, line;
      std::istringstream lines(text);
      while (std::getline(lines, line))
        {
          const auto first = line.find_first_not_of(" \t");
          if (first == std::string::npos || line.find_first_not_of('-', first) == std::string::npos)
            continue;
          one_line += (one_line.empty() ? "" : " ") + line.substr(first);
        }
      return one_line;
    }
  } // namespace

  Scene
  Scene::read(const std::string &file, const std::vector<std::string> &overrides, ParameterHandler &prm)
  {
    RunParameters::declare(prm);
    IceParameters::declare(prm);
    prm.enter_subsection("Water");
    prm.declare_entry("enabled", "true", Bool(), "buoyancy and drag of still water");
    prm.declare_entry("density", "1000", Double(0), "rho_w [kg/m^3]");
    prm.declare_entry("drag coefficient", "0.5", Double(0), "C_d [-]");
    prm.declare_entry("rotational drag coefficient", "0.25", Double(0), "C_r [-]");
    prm.leave_subsection();
    StructureParameters::declare(prm);

    try
      {
        if (!file.empty())
          prm.parse_input(file, "", true);
        for (const std::string &o : overrides)
          {
            const auto equal = o.find('=');
            if (equal == std::string::npos)
              throw dem::InputError("override '" + o + "' is not of the form section/key=value");
            std::string path = o.substr(0, equal);
            const std::string value = o.substr(equal + 1);
            unsigned int depth = 0;
            for (auto slash = path.find('/'); slash != std::string::npos; slash = path.find('/'))
              {
                prm.enter_subsection(path.substr(0, slash));
                path = path.substr(slash + 1);
                ++depth;
              }
            try
              {
                prm.set(path, value);
              }
            catch (const std::exception &e)
              {
                throw dem::InputError("override '" + o + "': " + what_deal_ii_says(e));
              }
            for (; depth > 0; --depth)
              prm.leave_subsection();
          }
      }
    catch (const dem::InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        throw dem::InputError("scene '" + file + "': " + what_deal_ii_says(e));
      }

    Scene scene;
    scene.run.parse(prm);
    scene.ice.parse(prm);
    prm.enter_subsection("Water");
    scene.water_enabled                     = prm.get_bool("enabled");
    scene.water.density                     = prm.get_double("density");
    scene.water.drag_coefficient            = prm.get_double("drag coefficient");
    scene.water.rotational_drag_coefficient = prm.get_double("rotational drag coefficient");
    prm.leave_subsection();
    scene.structure.parse(prm);
    return scene;
  }

  const dem::TriangleMeshWall &
  Simulation::wall() const
  {
    return std::get<dem::TriangleMeshWall>(system->walls().front());
  }

  void
  Simulation::check_no_particle_inside(const structure::ConeGeometry &cone, const double surface_motion) const
  {
    const dem::ParticleStore &p = system->particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        const Vec3 &x = p.position[i];
        if (x.z() < -cone.shaft_depth || x.z() > cone.height_above_waterline)
          continue;
        const double from_axis = std::hypot(x.x() - cone.centre.x(), x.y() - cone.centre.y());
        if (from_axis < cone.radius_at(x.z()) - p.radius[i] - surface_motion)
          throw dem::InstabilityError(
            "particle " + std::to_string(p.id[i]) + " went through the structure's surface at t = " +
            std::to_string(system->time()) + " s (its centre is " +
            std::to_string(cone.radius_at(x.z()) - from_axis) + " m inside); lower 'Run/time step'");
      }
  }

  Simulation
  Scene::build() const
  {
    const structure::ConeGeometry &cone = structure.model.cone;
    // The sheet floats at its equilibrium draft and its front stands initial_gap off the
    // structure's waterline; it spans y in [-width/2, width/2].
    dem::HcpSheetParameters sheet;
    sheet.width             = ice.length; // the sheet generator's x is the drift direction here
    sheet.length            = ice.width;
    sheet.particle_diameter = ice.particle_diameter;
    sheet.n_layers          = ice.n_layers;
    sheet.density           = ice.material.density;
    const double radius     = 0.5 * ice.particle_diameter;
    const double thickness  = dem::hcp_sheet_thickness(ice.particle_diameter, ice.n_layers);
    const double draft      = water_enabled ? ice.material.density / water.density * thickness : 0.0;
    const double front      = -0.5 * cone.waterline_diameter - ice.initial_gap - radius;
    sheet.origin = Vec3(front - ice.length, -0.5 * ice.width, -draft);
    sheet.check();

    dem::ParticleStore particles;
    dem::add_hcp_sheet(particles, sheet);
    for (std::size_t i = 0; i < particles.size(); ++i)
      {
        particles.velocity[i] = Vec3(ice.drift_speed, 0.0, 0.0);
        if (particles.position[i].x() < sheet.origin.x() + ice.pusher_depth)
          particles.motion[i] = dem::Motion::prescribed;
      }

    dem::SystemParameters parameters;
    parameters.time_step        = run.time_step;
    parameters.max_impact_speed = std::max(1.0, 2.0 * ice.drift_speed);
    const double margin = 0.5;
    parameters.domain = dem::DomainBox{
      Vec3(sheet.origin.x() - margin, -0.5 * ice.width - margin, -cone.shaft_depth - margin),
      Vec3(cone.centre.x() + 0.5 * cone.waterline_diameter + ice.length + margin,
           0.5 * ice.width + margin, cone.height_above_waterline + margin)};

    Simulation simulation;
    simulation.system = std::make_unique<dem::System>(
      std::move(particles), dem::MaterialTable({ice.material}, ice.interaction), parameters);
    dem::System &system = *simulation.system;
    system.add_bonds(ice.bonds);
    if (water_enabled)
      system.set_water(water);

    dem::TriangleMeshWallParameters wall;
    wall.name        = "structure";
    const structure::ElasticMaterial &steel = structure.model.material;
    wall.material    = dem::Material{"structure", steel.youngs_modulus, steel.poisson_ratio, steel.density};
    wall.interaction = structure.interaction;
    wall.velocity    = structure.rigid_velocity;
    if (structure.surface == "stl")
      {
        const dem::StlMesh stl = dem::read_stl(structure.stl_file);
        wall.vertices  = stl.vertices;
        wall.triangles = stl.triangles;
      }
    else
      {
        simulation.structure = structure::Structure::make(structure.model, structure.rigid_velocity);
        wall.vertices.assign(simulation.structure->surface_vertices().begin(),
                             simulation.structure->surface_vertices().end());
        wall.triangles = simulation.structure->surface_triangles();
      }
    system.add_wall(dem::TriangleMeshWall(wall));
    system.initialize();
    if (simulation.structure)
      {
        simulation.structure->set_time_step(structure.steps_per_exchange * system.time_step());
        simulation.loop = std::make_unique<coupling::CoSimulation>(system, 0, *simulation.structure,
                                                                   structure.steps_per_exchange);
      }
    return simulation;
  }
} // namespace floe::cases
