#pragma once
// The time-step limits of physics.md section 6, computed from the scene, and the rules that turn
// them into the bound of which the default step is a fraction, and the largest step a scene may
// give (past the bound only for a time-step ladder).
#include "dem/bond/parallel_bond.h"
#include "dem/material_table.h"
#include "dem/particles.h"
#include "dem/wall/wall.h"

#include <string>

namespace floe::dem
{
  /// Fractions of each limit that the bound allows. The Rayleigh fraction is the study's rule
  /// (dt <= 0.2 dt_R); the contact-time fraction is LIGGGHTS's check (10 % of the Hertz contact
  /// time), applied to the contact time of the scene's law (for Hooke, 10 % of
  /// t_c = pi / sqrt(k_n/m* - gamma^2): ten steps per collision, as for Hertz); the
  /// bond limit is the linear stability limit 2 / omega_max of velocity Verlet
  /// (dem/bond/bond_frequency.h), so a fraction of 1 is the edge of stability of the undamped
  /// lattice. 0.75 of it makes the default step (0.8 of the bound) 0.6 x 2/omega_max: the step
  /// that held on the study's walled sheet at all four speeds and gave the loads of 0.25 x and
  /// 0.4 x in the time-step ladders (validation/time_step_ladder_1m_0.20, _1m_walls_0.08) and
  /// the bending calibration's peak within 0.07 %; 0.8 x broke a walled window's back
  /// (validation/still_water_2m_0.20_dt08), so a fraction of the bound above 0.8 is untested.
  constexpr double rayleigh_fraction    = 0.2;
  constexpr double contact_time_fraction = 0.1;
  constexpr double bond_fraction        = 0.75;
  /// omega_max is the Lanczos estimate times this factor [-] (it approaches the true value from
  /// below, within 1 % when it stops), capped by the rigorous bond-by-bond bound.
  constexpr double bond_frequency_safety = 1.05;
  /// The default step is this fraction of the bound.
  constexpr double default_step_fraction = 0.8;

  struct TimeStepLimits
  {
    double rayleigh = HUGE_VAL; ///< dt_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), smallest [s]
    /// The contact time of the scene's law, smallest over the particle–particle pairs of a kind
    /// (m* = m/2, R* = R/2) and the particle–wall pairs (m* = m, R* = R) [s]: for Hertz
    /// t_H = 2.87 (m*^2 / (R* Y*^2 v_max))^0.2, for Hooke t_c = pi / sqrt(k_n/m* - gamma^2)
    double contact  = HUGE_VAL;
    std::string contact_time_name = "Hertz t_H"; ///< the law and the symbol of `contact`
    /// 2 / omega_max of the bonded lattice, omega_max 1.05 x the Lanczos estimate and at most the
    /// bond-by-bond bound (dem/bond/bond_frequency.h), times sqrt(1 + z^2) - z for damped bonds
    /// (z the top mode's damping ratio, zeta omega_max / omega_b: time_step.cc) [s]; infinite
    /// without intact bonds
    double bond     = HUGE_VAL;
    double bound    = HUGE_VAL; ///< the step of a fraction of 1 (`time_step_fraction`) [s]
    std::string binding;        ///< which limit sets the bound
    /// The largest step a scene may give in seconds: the bound with the bond limit at 2/omega_max
    /// itself, the edge of stability of the undamped lattice, so that a time-step ladder can
    /// measure what the steps between the bound and that edge do to a result [s].
    double largest  = HUGE_VAL;

    /// One line for a run's plan: the step @p dt [s], every limit, the bound and what sets it,
    /// and the largest step; a step past the bound is marked as such.
    std::string describe(double dt) const;

    /// Throws InputError, giving every limit, the bound and the largest step, when @p dt (the
    /// scene's @p parameter) exceeds the largest step, and where the bound itself is not a
    /// positive number (a material beyond the arithmetic).
    void check(double dt, const std::string &parameter = "time_step") const;
  };

  /// Computes every limit for the particles, their materials, (optionally, may be null) their
  /// bonds and the walls, prepared (their coefficients against the particle materials set);
  /// @p max_impact_speed [m/s] is the largest relative speed expected in a contact.
  TimeStepLimits compute_time_step_limits(const ParticleStore &particles,
                                          const MaterialTable &materials, const BondStore *bonds,
                                          const std::vector<Wall> &walls, double max_impact_speed);
} // namespace floe::dem
