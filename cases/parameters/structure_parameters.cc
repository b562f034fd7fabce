#include "cases/parameters/structure_parameters.h"

#include "cases/parameters/entries.h"
#include "dem/input_error.h"

#include <deal.II/base/utilities.h>

namespace floe::cases
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;

  namespace
  {
    void
    declare_geometry(ParameterHandler &prm, const structure::StructureParameters &d)
    {
      prm.declare_entry("cone angle", default_text(d.cone.cone_angle_degrees), Double(0, 90),
                        "from horizontal [degrees]");
      prm.declare_entry("waterline diameter", default_text(d.cone.waterline_diameter), Double(0), "[m]");
      prm.declare_entry("neck depth", default_text(d.cone.neck_depth), Double(0),
                        "below the waterline, where the shaft starts [m]");
      prm.declare_entry("height above waterline", default_text(d.cone.height_above_waterline), Double(0),
                        "top of the cone [m]");
      prm.declare_entry("shaft depth", default_text(d.cone.shaft_depth), Double(0),
                        "the foundation, below the waterline [m]");
      prm.declare_entry("solid", d.solid ? "true" : "false", Bool(),
                        "a solid cone and shaft instead of a thin wall (cells around: a multiple of 4)");
      prm.declare_entry("wall thickness", default_text(d.wall_thickness), Double(0),
                        "normal to the wall [m]; unused when solid");
    }

    void
    declare_discretization(ParameterHandler &prm, const structure::StructureParameters &d)
    {
      prm.declare_entry("cells around", std::to_string(d.cells_around), Integer(6, 4096),
                        "finite elements round the axis");
      prm.declare_entry("cells through thickness", std::to_string(d.cells_through_thickness), Integer(1, 16),
                        "");
      prm.declare_entry("cell length", default_text(d.cell_length), Double(0),
                        "target element length along the wall [m]");
      prm.declare_entry("fe degree", std::to_string(d.fe_degree), Integer(1, 4),
                        "Q_p elements; 2 keeps thin walls from locking");
      prm.declare_entry("surface subdivisions", std::to_string(d.surface_subdivisions), Integer(1, 64),
                        "DEM triangles: 2 s^2 per wetted FE face (16 x 15 faces, s = 5: 12,000, the study's 11,680)");
    }

    void
    declare_dynamics(ParameterHandler &prm, const structure::StructureParameters &d)
    {
      prm.declare_entry("foundation stiffness", default_text(d.foundation_stiffness), Double(0),
                        "springs at the foundation [Pa/m]; 0: clamped");
      prm.declare_entry("top mass", default_text(d.top_mass), Double(0), "lumped on the top face [kg]");
      prm.declare_entry("added mass coefficient", default_text(d.water.added_mass_coefficient), Double(0, 10),
                        "C_a: the water below the waterline moves with the structure horizontally, C_a rho_w pi r^2 per "
                        "unit height (1: a circular cylinder; 0: none; no water without Water/enabled) [-]");
      prm.declare_entry("flooded", d.water.flooded ? "true" : "false", Bool(),
                        "the wall's inside filled with water up to the waterline, moving with it (rho_w pi r_i^2 per "
                        "unit height; with Water/enabled)");
      prm.declare_entry("damping ratio 1", default_text(d.damping.ratio_1), Double(0, 1),
                        "Rayleigh: zeta at frequency 1 [-]");
      prm.declare_entry("damping ratio 2", default_text(d.damping.ratio_2), Double(0, 1),
                        "Rayleigh: zeta at frequency 2 [-]");
      prm.declare_entry("damping frequency 1", default_text(d.damping.frequency_1), Double(0),
                        "[Hz]; 0: the first natural frequency");
      prm.declare_entry("damping frequency 2", default_text(d.damping.frequency_2), Double(0),
                        "[Hz]; 0: the second natural frequency");
      prm.declare_entry("modal damping ratios", "", dealii::Patterns::List(Double(0, 1), 0, 200),
                        "mode = modal: zeta of each mode, e.g. 0.02, 0.01 (fewer than the modes: the last "
                        "repeats); empty: the Rayleigh damping's at each mode [-]");
      prm.declare_entry("hht alpha", default_text(d.integration.hht_alpha), Double(0, 1.0 / 3.0),
                        "0: Newmark average acceleration; up to 1/3: HHT numerical damping");
      prm.declare_entry("modes", std::to_string(d.n_modes), Integer(1, 200),
                        "natural modes computed (and kept by the modal model)");
    }

    void
    parse_model(ParameterHandler &prm, structure::StructureParameters &m)
    {
      m.mode                        = structure::parse_structure_mode(prm.get("mode"));
      m.cone.cone_angle_degrees     = prm.get_double("cone angle");
      m.cone.waterline_diameter     = prm.get_double("waterline diameter");
      m.cone.neck_depth             = prm.get_double("neck depth");
      m.cone.height_above_waterline = prm.get_double("height above waterline");
      m.cone.shaft_depth            = prm.get_double("shaft depth");
      m.solid                       = prm.get_bool("solid");
      m.wall_thickness              = prm.get_double("wall thickness");
      m.cells_around                = prm.get_integer("cells around");
      m.cells_through_thickness     = prm.get_integer("cells through thickness");
      m.cell_length                 = prm.get_double("cell length");
      m.fe_degree                   = prm.get_integer("fe degree");
      m.surface_subdivisions        = prm.get_integer("surface subdivisions");
      m.material.youngs_modulus     = prm.get_double("youngs modulus");
      m.material.poisson_ratio      = prm.get_double("poisson ratio");
      m.material.density            = prm.get_double("density");
      m.foundation_stiffness        = prm.get_double("foundation stiffness");
      m.top_mass                    = prm.get_double("top mass");
      m.water.added_mass_coefficient = prm.get_double("added mass coefficient");
      m.water.flooded               = prm.get_bool("flooded");
      m.damping.ratio_1             = prm.get_double("damping ratio 1");
      m.damping.ratio_2             = prm.get_double("damping ratio 2");
      m.damping.frequency_1         = prm.get_double("damping frequency 1");
      m.damping.frequency_2         = prm.get_double("damping frequency 2");
      m.integration.hht_alpha       = prm.get_double("hht alpha");
      for (const std::string &zeta : dealii::Utilities::split_string_list(prm.get("modal damping ratios")))
        m.modal_damping_ratios.push_back(std::stod(zeta));
      m.n_modes                     = prm.get_integer("modes");
    }
  } // namespace

  void
  StructureParameters::declare(ParameterHandler &prm)
  {
    const StructureParameters d;
    prm.enter_subsection("Structure");
    prm.declare_entry("surface", d.surface, Selection("cone|stl"),
                      "the wetted surface: the cone, or a rigid STL surface");
    prm.declare_entry("stl file", d.stl_file, dealii::Patterns::Anything(),
                      "for surface = stl: ASCII or binary STL [m]");
    prm.declare_entry("mode", structure::to_string(d.model.mode), Selection("rigid|elastic|modal"),
                      "rigid: fixed surface, no FE system (the study); elastic: full FE model; modal: its first modes");
    declare_geometry(prm, d.model);
    declare_discretization(prm, d.model);
    const structure::ElasticMaterial &steel = d.model.material;
    declare_material(prm, dem::Material{"steel", steel.youngs_modulus, steel.poisson_ratio, steel.density});
    declare_interaction(prm, d.interaction);
    declare_dynamics(prm, d.model);
    const dem::Vec3 &v = d.rigid_velocity;
    prm.declare_entry("rigid velocity", default_text(v.x()) + ", " + default_text(v.y()) + ", " + default_text(v.z()),
                      dealii::Patterns::List(Double(), 3, 3),
                      "mode = rigid: the surface's prescribed velocity vx, vy, vz [m/s] (0: fixed)");
    prm.leave_subsection();
  }

  void
  StructureParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Structure");
    surface  = prm.get("surface");
    stl_file = prm.get("stl file");
    parse_model(prm, model);
    parse_interaction(prm, interaction);
    const std::string              velocity = prm.get("rigid velocity");
    const std::vector<std::string> v        = dealii::Utilities::split_string_list(velocity);
    rigid_velocity = dem::Vec3(std::stod(v[0]), std::stod(v[1]), std::stod(v[2]));
    prm.leave_subsection();
    if (surface == "stl" && stl_file.empty())
      throw dem::InputError("parameter 'Structure/stl file' is empty, but 'Structure/surface' = stl");
    if (rigid_velocity != dem::Vec3::Zero() && model.mode != structure::StructureMode::rigid)
      throw dem::InputError("parameter 'Structure/rigid velocity' = " + velocity + " m/s is set, but "
                                                                                   "'Structure/mode' = " +
                            structure::to_string(model.mode) + " (a prescribed motion is for the rigid mode)");
    if (surface == "stl" && model.mode != structure::StructureMode::rigid)
      throw dem::InputError("parameter 'Structure/mode' = " + structure::to_string(model.mode) +
                            " needs 'Structure/surface' = cone (an STL surface is rigid)");
    model.check();
  }
} // namespace floe::cases
