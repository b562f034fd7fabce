#pragma once
// What a scene says about its structure (physics.md section 7, cases.md sections 2 and 3): the
// cone-and-shaft geometry, the wall, the finite-element resolution, the material, the supports,
// damping and time integration, and which of the three modes runs. Plain data with a range check
// that names every parameter; no deal.II, so that the scene reader and the coupling build fast.
#include "structure/cone_geometry.h"

#include <string>
#include <vector>

namespace floe::structure
{
  /// rigid: the study's fixed surface, no finite-element system; elastic: the full FE model;
  /// modal: the FE model reduced to its first modes, each integrated exactly.
  enum class StructureMode
  {
    rigid,
    elastic,
    modal
  };

  StructureMode parse_structure_mode(const std::string &name); ///< "rigid" | "elastic" | "modal"
  std::string   to_string(StructureMode mode);

  /// Isotropic linear elastic solid [SI].
  struct ElasticMaterial
  {
    double youngs_modulus = 2.0e11; ///< E [Pa]
    double poisson_ratio  = 0.3;    ///< nu [-], in (-1, 0.5)
    double density        = 7850.0; ///< rho [kg/m^3]

    void   check(const std::string &section) const;
    double lame_lambda() const; ///< E nu / ((1 + nu)(1 - 2 nu)) [Pa]
    double shear_modulus() const; ///< E / (2 (1 + nu)) [Pa]
  };

  /// Time integration of the elastic model: Newmark's average acceleration (alpha = 0, no
  /// numerical damping) or HHT-alpha with numerical dissipation alpha in (0, 1/3].
  struct TimeIntegration
  {
    double hht_alpha = 0.0; ///< [-], in [0, 1/3]; 0 is Newmark's average acceleration
  };

  /// Rayleigh damping C = a M + b K fitted to two damping ratios at two frequencies.
  struct RayleighDamping
  {
    /// zeta at f_1 and f_2 [-], in [0, 1). 2 %: a welded steel structure in water is usually put at
    /// 1–3 % of critical; a scene sets its own, and 0 leaves the structure undamped.
    double ratio_1 = 0.02, ratio_2 = 0.02;
    double frequency_1 = 0.0, frequency_2 = 0.0; ///< [Hz]; 0: the first / second natural frequency

    /// a [1/s] and b [s] for the given frequencies [Hz] (both > 0 and distinct, or equal ratios).
    std::pair<double, double> coefficients(double f_1, double f_2) const;
  };

  /// The water round the structure's submerged part, below the waterline z = 0, as added mass
  /// (strip theory): per unit height C_a rho_w pi r^2 outside and, with the wall's inside flooded,
  /// rho_w pi r_i^2 inside, on the horizontal motion only (the water does not follow the wall
  /// along its axis). C_a = 1 is a circular cylinder in potential flow, exact for the beam
  /// modes. The mass acts on horizontal motion in any direction, so torsion, which carries no
  /// water in potential flow, gets rho_w pi r^4 per unit height of polar inertia, and an ovalling
  /// mode of n waves round the axis rho_w r (1 + 1/n^2) / 2 per area for the true rho_w r / n.
  struct SurroundingWater
  {
    double density                = 0.0;   ///< rho_w [kg/m^3]; 0: in air (the scene sets Water/density)
    double added_mass_coefficient = 1.0;   ///< C_a [-]
    bool   flooded                = false; ///< the wall's inside filled with water up to the waterline

    bool any() const { return density > 0.0 && (added_mass_coefficient > 0.0 || flooded); }
  };

  /// The structure of a scene.
  struct StructureParameters
  {
    StructureMode mode = StructureMode::rigid;
    ConeGeometry  cone;
    bool          solid                   = false; ///< a solid body instead of a thin wall
    double        wall_thickness          = 0.01; ///< normal to the wall [m]; unused when solid
    unsigned int  cells_around            = 16;   ///< finite elements round the axis (solid: a multiple of 4)
    unsigned int  cells_through_thickness = 1;    ///< solid: cells from the core square to the surface
    double        cell_length             = 0.05; ///< target element length along the wall [m]
    unsigned int  fe_degree               = 2;    ///< Q_p elements (Q2: thin walls do not lock)
    /// DEM triangles: each wetted FE face is cut into s x s quadrilaterals of two triangles.
    unsigned int    surface_subdivisions = 5;
    ElasticMaterial material;
    double          foundation_stiffness = 0.0; ///< springs per area [Pa/m]; 0: clamped
    double          top_mass             = 0.0; ///< lumped on the top face [kg]
    SurroundingWater water;
    RayleighDamping damping;
    /// The modal model's zeta per mode [-], in [0, 1) (fewer than the modes: the last repeats);
    /// empty: Rayleigh's at each mode's frequency.
    std::vector<double> modal_damping_ratios;
    TimeIntegration integration;
    unsigned int    n_modes = 6; ///< natural modes computed (and kept by the modal model)

    /// Throws ParameterError naming the parameter (under @p section) for impossible values.
    void check(const std::string &section = "Structure") const;
  };
} // namespace floe::structure
