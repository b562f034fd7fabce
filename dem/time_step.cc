#include "dem/time_step.h"

#include "dem/bond/bond_frequency.h"
#include "dem/input_error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace floe::dem
{
  namespace
  {
    double
    rayleigh_time(const double radius, const Material &m)
    {
      return pi * radius * std::sqrt(m.density / m.shear_modulus()) /
             (0.1631 * m.poisson_ratio + 0.8766);
    }

    double
    hertz_time(const double effective_mass, const double effective_radius,
               const double effective_modulus, const double speed)
    {
      return 2.87 * std::pow(effective_mass * effective_mass /
                               (effective_radius * effective_modulus * effective_modulus * speed),
                             0.2);
    }

    /// The shortest Hertz contact time of particle @p i: against a particle of its own kind
    /// (m* = m/2, R* = R/2) and against each wall (m* = m, R* = R, dem/wall/wall_contact.h),
    /// with the effective modulus of each pair.
    double
    shortest_hertz_time(const ParticleStore &p, const std::size_t i, const MaterialTable &materials,
                        const std::vector<Wall> &walls, const double speed)
    {
      const unsigned int m = p.material[i];
      double shortest = hertz_time(0.5 * p.mass[i], 0.5 * p.radius[i],
                                   materials.pair(m, m).effective_youngs_modulus, speed);
      for (const Wall &wall : walls)
        {
          const double modulus = std::visit(
            [m](const auto &w) { return w.coefficients().at(m).effective_youngs_modulus; }, wall);
          shortest = std::min(shortest, hertz_time(p.mass[i], p.radius[i], modulus, speed));
        }
      return shortest;
    }

    /// omega_max of the intact bonds [rad/s]: the Lanczos estimate with its safety factor, never
    /// above the rigorous bound.
    double
    bond_frequency(const ParticleStore &p, const BondStore &bonds)
    {
      return std::min(bond_frequency_safety * estimate_bond_frequency(p, bonds),
                      bond_frequency_bound(p, bonds));
    }
  } // namespace

  TimeStepLimits
  compute_time_step_limits(const ParticleStore &p, const MaterialTable &materials,
                           const BondStore *bonds, const std::vector<Wall> &walls,
                           const double max_impact_speed)
  {
    require_positive("max_impact_speed", max_impact_speed, "m/s");
    TimeStepLimits limits;
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        const Material &m = materials.material(p.material[i]);
        limits.rayleigh   = std::min(limits.rayleigh, rayleigh_time(p.radius[i], m));
        limits.hertz =
          std::min(limits.hertz, shortest_hertz_time(p, i, materials, walls, max_impact_speed));
      }
    if (bonds && bonds->n_intact() > 0)
      limits.bond = 2.0 / bond_frequency(p, *bonds);

    const std::pair<double, const char *> candidates[] = {
      {rayleigh_fraction * limits.rayleigh, "Rayleigh (0.2 dt_R)"},
      {hertz_fraction * limits.hertz, "Hertz contact time (0.1 t_H)"},
      {bond_fraction * limits.bond, "bond stiffness (0.5 * 2/omega_max)"}};
    for (const auto &[value, name] : candidates)
      if (value < limits.bound)
        {
          limits.bound   = value;
          limits.binding = name;
        }
    return limits;
  }

  void
  TimeStepLimits::check(const double dt) const
  {
    require_positive("time_step", dt, "s");
    if (dt <= bound)
      return;
    std::ostringstream message;
    message << "parameter 'time_step' = " << dt << " s exceeds the stable bound " << bound
            << " s set by the " << binding << " limit (Rayleigh dt_R = " << rayleigh
            << " s, Hertz t_H = " << hertz << " s, bond 2/omega_max = " << bond
            << " s); use a time step in (0, " << bound << "] s";
    throw InputError(message.str());
  }
} // namespace floe::dem
