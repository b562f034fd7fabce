#pragma once
// What the parameter topics share (the step-44 idiom: one struct per topic, declare() and
// parse()): a default written so that it reads back to the same double, and the entries of a
// material and of an interaction, which the ice and the structure both declare, and of the
// bonds, which the ice sheet and the bending test's beam both declare. Only cases/
// speaks to deal.II's ParameterHandler; the solvers receive plain structs.
#include "dem/bond/parallel_bond.h"
#include "dem/contact/contact_law.h"
#include "dem/material.h"

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace floe::cases
{
  /// @p x as the shortest text that reads back to the same double ("0.0123", "2e+11").
  std::string default_text(double x);

  /// "youngs modulus", "poisson ratio", "density", with @p defaults' values. The parse functions
  /// check what the patterns cannot, naming the entries under @p section ("Ice", "Beam").
  void declare_material(dealii::ParameterHandler &prm, const dem::Material &defaults);
  void parse_material(dealii::ParameterHandler &prm, const std::string &section, dem::Material &material);

  /// "restitution", "friction", "rolling friction", with @p defaults' values.
  void declare_interaction(dealii::ParameterHandler &prm, const dem::InteractionProperties &defaults);
  void parse_interaction(dealii::ParameterHandler &prm, dem::InteractionProperties &interaction);
  /// "contact law" (hertz | hooke) and Hooke's "characteristic velocity", with @p defaults'.
  void            declare_contact_law(dealii::ParameterHandler &prm, const dem::ContactLaw &defaults);
  dem::ContactLaw parse_contact_law(dealii::ParameterHandler &prm);

  /// The subsection "Bonds": "tensile strength", "shear strength", "radius ratio", "failure
  /// criterion" (signed | absolute), with @p defaults' values. parse_bonds() takes the bonds'
  /// E and nu from @p material, the material of the particles they join.
  void declare_bonds(dealii::ParameterHandler &prm, const dem::ParallelBondParameters &defaults);
  void parse_bonds(dealii::ParameterHandler &prm, const std::string &section, const dem::Material &material,
                   dem::ParallelBondParameters &bonds);
} // namespace floe::cases
