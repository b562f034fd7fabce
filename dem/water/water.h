#pragma once
// Still water under the ice (physics.md section 4): buoyancy of each sphere's submerged cap,
// quadratic form drag on its submerged projected area, and a rotational drag torque opposing its
// spin. Each particle is treated on its own, as the study did (after Sun & Shen 2012): there is no
// flow field, no shielding of one sphere by its neighbours, no added mass and no waves. Water
// exists only in scenes that ask for it; those call add_water_forces() once per step, after the
// forces have been reset and before the integrator reads them.
#include "dem/particles.h"
#include "dem/vector.h"

namespace floe::dem
{
  /// The water of a scene, in SI units.
  struct WaterParameters
  {
    double surface_level = 0.0;    ///< z_w, height of the free surface [m], finite
    double density       = 1000.0; ///< rho_w [kg/m^3], > 0

    /// C_d [-], >= 0. A smooth sphere has C_d = 0.4–0.5 over particle Reynolds numbers
    /// |v - v_w| d / nu of 10^3 to 2 10^5 (the Newton regime); the study's 12.3 mm spheres at
    /// its drift speeds of 0.04–0.2 m/s are at 500–2500, so 0.5.
    double drag_coefficient = 0.5;

    /// C_r [-], >= 0, of the rotational drag torque T = -C_r rho_w R^5 |w| w f, f the submerged
    /// volume fraction. In the moment coefficient C_M = |T| / (1/2 rho_w w^2 R^5) of a sphere
    /// spinning in still water, C_r = C_M / 2; C_M is of order 0.5 at spin Reynolds numbers
    /// w R^2 / nu of 10^2–10^3 (laminar boundary layer: the study's 6 mm spheres at a few rad/s),
    /// so 0.25. The torque mainly damps the spin of free pieces; inside an intact sheet it is
    /// small against the bond moments.
    double rotational_drag_coefficient = 0.25;

    Vec3 current_velocity = Vec3::Zero();          ///< v_w, uniform current [m/s], finite
    Vec3 gravity          = Vec3(0.0, 0.0, -9.81); ///< g [m/s^2], along -z (the surface normal)

    /// Throws InputError naming the parameter, its value, unit and valid range.
    void check() const;
  };

  /// Submerged volume V = pi s^2 (3R - s) / 3 [m^3] of a sphere of radius R [m] with centre
  /// height z [m] under a surface at z_w [m]; s = clamp(z_w - (z - R), 0, 2R) (physics.md 4).
  double submerged_volume(double radius, double z, double surface_level);

  /// The area [m^2] of the sphere's projection on a vertical plane that lies under water: the
  /// circular segment of depth s of a disc of radius R, R^2 acos((R - s)/R) - (R - s) sqrt(s (2R -
  /// s)). It is exact for horizontal relative flow, the drift that dominates the ice's motion, and
  /// gives 0, pi R^2 / 2 and pi R^2 when the sphere is out of the water, half and fully submerged.
  /// For vertical flow the exact area is the cap's base pi s (2R - s) while s < R and pi R^2
  /// beyond: 16 % more than the segment for a floating ice sphere (rho_i / rho_w = 0.9, s = 1.61
  /// R).
  double submerged_projected_area(double radius, double z, double surface_level);

  /// Adds buoyancy, drag and the rotational drag torque of still water to every particle's force
  /// and torque (physics.md section 4); particles above the surface get nothing.
  ///   buoyancy  F_b = -rho_w V g, at the centre
  ///   drag      F_d = -1/2 rho_w C_d A_sub |v - v_w| (v - v_w)
  ///   torque    T   = -C_r rho_w R^5 (V / (4/3 pi R^3)) |w| w
  /// Parameters must have passed WaterParameters::check().
  void add_water_forces(ParticleStore &particles, const WaterParameters &water);

  /// The height [m] by which to raise (negative: lower) the particles, as one rigid body, so that
  /// they float in equilibrium in @p water: the summed buoyancy of their submerged caps equals
  /// their weight (oracles.md, "A bonded sheet floats ..."). For a sheet of spheres this is not
  /// the draft rho_i / rho_w h of a solid slab of the same thickness, since the spheres fill only
  /// part of it (two HCP layers of 12.3 mm: 18.8 mm, not 20.1 mm). Found by bisection on the
  /// monotone buoyancy curve to a nanometre. Throws InputError when the particles, fully
  /// submerged, are too heavy to float.
  double floating_shift(const ParticleStore &particles, const WaterParameters &water);
} // namespace floe::dem
