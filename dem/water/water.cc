#include "dem/water/water.h"

#include "dem/input_error.h"

#include <algorithm>
#include <cmath>

namespace floe::dem
{
  namespace
  {
    /// Submerged depth s = clamp(z_w - (z - R), 0, 2R) [m] (physics.md section 4).
    double
    submerged_depth(const double radius, const double z, const double surface_level)
    {
      return std::clamp(surface_level - (z - radius), 0.0, 2.0 * radius);
    }

    /// V = pi s^2 (3R - s) / 3 [m^3], the volume of a spherical cap of depth s.
    double
    cap_volume(const double radius, const double depth)
    {
      return M_PI * depth * depth * (3.0 * radius - depth) / 3.0;
    }

    /// R^2 acos((R - s)/R) - (R - s) sqrt(s (2R - s)) [m^2], the circular segment of depth s;
    /// pi R^2 without the arc cosine for a sphere wholly under water (most of a floating sheet).
    double
    segment_area(const double radius, const double depth)
    {
      if (depth >= 2.0 * radius)
        return radius * radius * M_PI;
      const double h = radius - depth; // signed height of the chord above the disc's centre
      return radius * radius * std::acos(std::clamp(h / radius, -1.0, 1.0)) -
             h * std::sqrt(std::max(0.0, depth * (2.0 * radius - depth)));
    }
  } // namespace

  void
  WaterParameters::check() const
  {
    require_in_range("water.surface_level", surface_level, "m", -HUGE_VAL, Bound::open, HUGE_VAL,
                     Bound::open);
    require_positive("water.density", density, "kg/m^3");
    require_non_negative("water.drag_coefficient", drag_coefficient, "");
    require_non_negative("water.rotational_drag_coefficient", rotational_drag_coefficient, "");
    require_in_range("water.current_velocity (its magnitude, finite)", current_velocity.norm(),
                     "m/s", 0.0, Bound::closed, HUGE_VAL, Bound::open);
    // The free surface is the plane z = z_w, so gravity must be normal to it, pointing down.
    require_in_range("water.gravity.x (the surface z = z_w is horizontal)", gravity.x(), "m/s^2",
                     0.0, Bound::closed, 0.0, Bound::closed);
    require_in_range("water.gravity.y (the surface z = z_w is horizontal)", gravity.y(), "m/s^2",
                     0.0, Bound::closed, 0.0, Bound::closed);
    require_in_range("water.gravity.z", gravity.z(), "m/s^2", -HUGE_VAL, Bound::open, 0.0,
                     Bound::closed);
  }

  double
  submerged_volume(const double radius, const double z, const double surface_level)
  {
    return cap_volume(radius, submerged_depth(radius, z, surface_level));
  }

  double
  submerged_projected_area(const double radius, const double z, const double surface_level)
  {
    return segment_area(radius, submerged_depth(radius, z, surface_level));
  }

  void
  add_water_forces(ParticleStore &particles, const WaterParameters &water)
  {
    const long n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static) if (n >= 4096)
    for (long i = 0; i < n; ++i)
      {
        const double radius = particles.radius[i];
        const double depth =
          submerged_depth(radius, particles.position[i].z(), water.surface_level);
        if (depth == 0.0)
          continue;
        const double volume = cap_volume(radius, depth);

        // Buoyancy rho_w g V upward, at the centre; quadratic drag on the submerged projected area.
        const Vec3   relative_velocity = particles.velocity[i] - water.current_velocity;
        const double drag_factor       = 0.5 * water.density * water.drag_coefficient *
                                   segment_area(radius, depth) * relative_velocity.norm();
        particles.force[i] +=
          -water.density * volume * water.gravity - drag_factor * relative_velocity;

        // Rotational drag -C_r rho_w R^5 |w| w, scaled by the submerged volume fraction.
        const Vec3  &spin           = particles.angular_velocity[i];
        const double radius_squared = radius * radius;
        const double full_volume    = (4.0 / 3.0) * M_PI * radius_squared * radius;
        const double torque_factor  = water.rotational_drag_coefficient * water.density *
                                     radius_squared * radius_squared * radius *
                                     (volume / full_volume) * spin.norm();
        particles.torque[i] -= torque_factor * spin;
      }
  }

  double
  floating_shift(const ParticleStore &particles, const WaterParameters &water)
  {
    double mass = 0.0, z_low = HUGE_VAL, z_high = -HUGE_VAL;
    for (std::size_t i = 0; i < particles.size(); ++i)
      {
        mass += particles.mass[i];
        z_low  = std::min(z_low, particles.position[i].z() - particles.radius[i]);
        z_high = std::max(z_high, particles.position[i].z() + particles.radius[i]);
      }
    // buoyancy over weight minus one, rising with the depth of the surface above the bottom
    const auto surplus = [&](const double shift) {
      double volume = 0.0;
      for (std::size_t i = 0; i < particles.size(); ++i)
        volume += submerged_volume(particles.radius[i], particles.position[i].z() + shift, water.surface_level);
      return water.density * volume / mass - 1.0;
    };
    // shift = surface - z_high: all under water; surface - z_low: all above
    double deep = water.surface_level - z_high, dry = water.surface_level - z_low;
    if (particles.size() == 0 || surplus(deep) < 0.0)
      throw InputError("the ice is denser than the water and cannot float (Ice/density, Water/density)");
    while (dry - deep > 1.0e-9)
      {
        const double middle = 0.5 * (deep + dry);
        (surplus(middle) > 0.0 ? deep : dry) = middle;
      }
    return 0.5 * (deep + dry);
  }
} // namespace floe::dem
