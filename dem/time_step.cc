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

    /// The shortest contact time of particle @p i by the law of @p contact (the particle
    /// materials' pairs): against a particle of its own kind (m* = m/2, R* = R/2) and against
    /// each wall (m* = m, R* = R, dem/wall/wall_contact.h), with the coefficients of each pair.
    template <class Law>
    double
    shortest_contact_time(const ParticleStore &p, const std::size_t i,
                          const LawTable<Law> &contact, const std::vector<Wall> &walls,
                          const double speed)
    {
      const unsigned int m = p.material[i];
      double shortest = contact.law.contact_time(contact(m, m), 0.5 * p.mass[i], 0.5 * p.radius[i],
                                                 speed);
      for (const Wall &wall : walls)
        {
          const auto &against_wall =
            std::get<LawTable<Law>>(std::visit([](const auto &w) -> const ContactTable & {
              return w.coefficients();
            }, wall));
          shortest = std::min(shortest, contact.law.contact_time(against_wall(m, 0), p.mass[i],
                                                                 p.radius[i], speed));
        }
      return shortest;
    }

    /// The edge of velocity Verlet moves from omega dt = 2 to 2 (sqrt(1 + z^2) - z) for a mode of
    /// damping ratio z (Belytschko). The bonds' dashpots, 2 zeta sqrt(k m*) beside each spring
    /// k, are nearly stiffness-proportional (C = beta K with beta = 2 zeta / omega_b, omega_b =
    /// sqrt(k / m*) a spring's own frequency), so a mode omega is damped at about zeta omega /
    /// omega_b: the top mode most. Taken with the shear's omega_b, the lowest of a bond's four
    /// springs, over the intact bonds, z bounds the top mode's ratio. Returns the factor
    /// sqrt(1 + z^2) - z [-] (1 without damping).
    double
    damped_edge_factor(const ParticleStore &p, const BondStore &bonds, const double omega_max)
    {
      const double zeta = bonds.parameters().damping_ratio;
      if (zeta == 0.0)
        return 1.0;
      double slowest = 0.0; // the largest 1 / omega_b = sqrt(m* / k_s) [s]
      for (std::size_t b = 0; b < bonds.size(); ++b)
        if (bonds.state[b] == BondState::intact)
          {
            const double reduced_mass = 1.0 / (p.inverse_mass[bonds.first[b]] + p.inverse_mass[bonds.second[b]]);
            slowest = std::max(slowest, std::sqrt(reduced_mass / bonds.stiffness(b, p).shear));
          }
      const double z = zeta * omega_max * slowest;
      return std::sqrt(1.0 + z * z) - z;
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
    std::string    contact_name;
    std::visit(
      [&](const auto &contact) {
        for (std::size_t i = 0; i < p.size(); ++i)
          {
            const Material &m = materials.material(p.material[i]);
            limits.rayleigh   = std::min(limits.rayleigh, rayleigh_time(p.radius[i], m));
            limits.contact    = std::min(limits.contact, shortest_contact_time(p, i, contact, walls,
                                                                               max_impact_speed));
          }
        const std::string law = contact.law.name, symbol = contact.law.contact_time_symbol;
        limits.contact_time_name = law + " " + symbol;
        contact_name             = law + " contact time (0.1 " + symbol + ")";
      },
      materials.pairs());
    if (bonds && bonds->n_intact() > 0)
      {
        const double omega_max = bond_frequency(p, *bonds);
        limits.bond            = 2.0 * damped_edge_factor(p, *bonds, omega_max) / omega_max;
      }

    const std::pair<double, std::string> candidates[] = {
      {rayleigh_fraction * limits.rayleigh, "Rayleigh (0.2 dt_R)"},
      {contact_time_fraction * limits.contact, contact_name},
      {bond_fraction * limits.bond, "bond stiffness (0.75 * the edge 2/omega_max)"}};
    for (const auto &[value, name] : candidates)
      if (value < limits.bound)
        {
          limits.bound   = value;
          limits.binding = name;
        }
    // The rules' limits as in the bound, the bonds' at the lattice's edge itself (the damped
    // edge where the bonds have dashpots).
    limits.largest = std::min({rayleigh_fraction * limits.rayleigh, contact_time_fraction * limits.contact,
                               limits.bond});
    return limits;
  }

  std::string
  TimeStepLimits::describe(const double dt) const
  {
    std::ostringstream line;
    line.precision(4);
    line << "time step " << dt << " s (limits: Rayleigh " << rayleigh << " s, " << contact_time_name
         << " " << contact << " s, bond edge 2/omega_max " << bond << " s; bound " << bound << " s from the "
         << binding << " limit; a step in seconds may go up to " << largest << " s)";
    if (dt > bound)
      line << "\nwarning: the time step is past the bound, closer to the edge of stability "
              "2/omega_max than the default allows: for a time-step ladder; the run may become unstable";
    return line.str();
  }

  void
  TimeStepLimits::check(const double dt, const std::string &parameter) const
  {
    if (!(bound > 0.0) || !std::isfinite(bound))
      {
        std::ostringstream message;
        message << "the stable bound of the time step is " << bound << " s (Rayleigh " << rayleigh << " s, "
                << contact_time_name << " " << contact << " s, bond edge 2/omega_max " << bond
                << " s): a material's stiffness or density is beyond what the arithmetic holds";
        throw InputError(message.str());
      }
    require_positive(parameter, dt, "s");
    if (dt <= largest)
      return;
    std::ostringstream message;
    message << "parameter '" << parameter << "' = " << dt << " s exceeds the largest step " << largest
            << " s (Rayleigh dt_R = " << rayleigh << " s, " << contact_time_name << " = " << contact
            << " s, bond edge 2/omega_max = " << bond << " s; the default steps are fractions of the bound "
            << bound << " s set by the " << binding << " limit); use a time step in (0, " << largest
            << "] s";
    throw InputError(message.str());
  }
} // namespace floe::dem
