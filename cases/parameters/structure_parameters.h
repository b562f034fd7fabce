#pragma once
// The structure (section "Structure"): the cone (rigid, elastic or modal; its wetted surface is
// the DEM's mesh wall) or a rigid surface read from an STL file, and how it meets the ice. The
// structural model's own parameters and defaults are structure::StructureParameters'.
#include "dem/material.h"
#include "dem/vector.h"
#include "structure/structure_parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace floe::cases
{
  struct StructureParameters
  {
    std::string                    surface = "cone"; ///< cone | stl
    std::string                    stl_file;         ///< for surface = stl [m]
    structure::StructureParameters model;
    dem::InteractionProperties     interaction; ///< ice on the structure: e, mu, mu_r
    dem::Vec3 rigid_velocity = dem::Vec3::Zero(); ///< rigid mode's prescribed motion of the surface [m/s]

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };
} // namespace floe::cases
