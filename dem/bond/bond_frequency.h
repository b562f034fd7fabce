#pragma once
// The highest angular frequency omega_max of a bonded lattice (physics.md section 6), which sets
// the stability limit dt < 2 / omega_max of velocity Verlet. Linearised about the unstrained
// configuration, the intact parallel bonds (parallel_bond.h) make the quadratic strain energy
//   1/2 sum_b [ kb_n A (n.du)^2 + kb_s A |P du + n x (a_i th_i + a_j th_j)|^2
//               + kb_n I |P dth|^2 + kb_s J (n.dth)^2 ]
// over the 6 degrees of freedom per particle (translation u, rotation th), with du = u_j - u_i,
// dth = th_j - th_i, n the unit axis i -> j, P = 1 - n n^T and a_i, a_j the arms from each
// centre to the bond centre: the shear of the bond centre couples translation and rotation.
// Its Hessian K and the masses and moments of inertia M give omega_max^2 = lambda_max(M^-1/2 K
// M^-1/2). This file estimates that eigenvalue by Lanczos with a matrix-free product over the
// bonds (sharp, from below) and bounds it from above bond by bond (rigorous, coarse). The bonds'
// current state (a loaded lattice's pre-stress) and the contacts are not part of K.
#include "dem/bond/parallel_bond.h"
#include "dem/particles.h"

namespace floe::dem
{
  /// Lanczos iterations of estimate_bond_frequency() at most [-].
  constexpr int bond_frequency_max_iterations = 200;
  /// Lanczos stops once the largest Ritz value changes by less than this, relatively, in one
  /// iteration [-].
  constexpr double bond_frequency_tolerance = 1.0e-4;

  /// An estimate of omega_max [rad/s] of the intact bonds of @p bonds on @p particles: the
  /// largest Ritz value of a Lanczos run (no reorthogonalisation, which does not disturb the
  /// extreme Ritz value) on M^-1/2 K M^-1/2 from a fixed pseudo-random start, so that a scene
  /// always gets the same value. The Ritz value approaches lambda_max from below; it converges
  /// to well within 1 % before the iterations stop (tests/dem/test_bond_frequency.cc). Every
  /// particle counts as free (a prescribed one too), which can only raise the value. 0 without
  /// intact bonds.
  double estimate_bond_frequency(const ParticleStore &particles, const BondStore &bonds);

  /// An upper bound of omega_max [rad/s]: K is the sum of the bonds' PSD terms K_b, so
  /// lambda_max(M^-1/2 K M^-1/2) <= max over particles i of sum over i's bonds of
  /// lambda_max(M^-1/2 K_b M^-1/2), each bond's own eigenvalue in closed form. This
  /// Gershgorin-type bound is exact for one bond and 30 to 40 % too high in omega for an HCP
  /// sheet. 0 without intact bonds.
  double bond_frequency_bound(const ParticleStore &particles, const BondStore &bonds);
} // namespace floe::dem
