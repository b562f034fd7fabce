#include "dem/bond/bond_frequency.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>

namespace floe::dem
{
  namespace
  {
    /// Degrees of freedom per particle: translation x, y, z, then rotation x, y, z.
    constexpr Eigen::Index dofs_per_particle = 6;
    /// The seed of the Lanczos start vector, fixed so that a scene always gets the same step.
    constexpr unsigned int start_seed = 20240611;
    /// Below this residual, relative to the Ritz value, the Krylov space is exhausted [-].
    constexpr double breakdown_tolerance = 1.0e-12;

    /// One intact bond linearised about its present configuration: the unit axis i -> j, the
    /// arms from each centre to the bond centre (as in ParallelBondModel::apply_one()) and the
    /// four stiffnesses kb_n A, kb_s A [N/m], kb_n I = kb_n A Rb^2 / 4, kb_s J = kb_s A Rb^2 / 2
    /// [N m/rad] (physics.md section 3).
    struct LinearBond
    {
      Vec3   normal;
      double arm_first, arm_second; ///< a_i, a_j [m]
      double axial, shear, bending, twisting;

      LinearBond(const ParticleStore &p, const BondStore &bonds, const std::size_t b)
      {
        const std::uint32_t i = bonds.first[b], j = bonds.second[b];
        const Vec3   separation = p.position[j] - p.position[i];
        const double distance   = separation.norm();
        const double half_gap   = 0.5 * (distance - p.radius[i] - p.radius[j]);
        const BondStiffness k = bonds.stiffness(b, p);
        const double rb_squared = k.radius * k.radius;
        normal     = separation / distance;
        arm_first  = p.radius[i] + half_gap;
        arm_second = p.radius[j] + half_gap;
        axial      = k.axial;
        shear      = k.shear;
        bending    = 0.25 * axial * rb_squared;
        twisting   = 0.5 * shear * rb_squared;
      }
    };

    /// The scaling M^-1/2 of the degrees of freedom: 1/sqrt(m) for translation, 1/sqrt(I) for
    /// rotation, particle by particle.
    Eigen::VectorXd
    inverse_square_root_mass(const ParticleStore &p)
    {
      Eigen::VectorXd scale(dofs_per_particle * p.size());
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          scale.segment<3>(dofs_per_particle * i).setConstant(std::sqrt(p.inverse_mass[i]));
          scale.segment<3>(dofs_per_particle * i + 3).setConstant(std::sqrt(p.inverse_inertia[i]));
        }
      return scale;
    }

    /// y += K_b x for one bond: the gradient of the strain energy in the header, with
    /// s = kb_s A (P du + n x (a_i th_i + a_j th_j)) the shear force of the bond centre and
    /// m = kb_n I P dth + kb_s J (n.dth) n its moment; the shear's torque about each centre is
    /// a s x n.
    void
    add_bond_product(const LinearBond &bond, const std::uint32_t i, const std::uint32_t j,
                     const Eigen::VectorXd &x, Eigen::VectorXd &y)
    {
      const Eigen::Index ui = dofs_per_particle * i, uj = dofs_per_particle * j;
      const Vec3 u_i = x.segment<3>(ui), th_i = x.segment<3>(ui + 3);
      const Vec3 u_j = x.segment<3>(uj), th_j = x.segment<3>(uj + 3);
      const Vec3 &n  = bond.normal;
      const Vec3  du = u_j - u_i, dth = th_j - th_i;
      const double stretch = n.dot(du), twist = n.dot(dth);
      const Vec3 shear = bond.shear * (du - stretch * n +
                                       n.cross(bond.arm_first * th_i + bond.arm_second * th_j));
      const Vec3 force  = bond.axial * stretch * n + shear;
      const Vec3 moment = bond.bending * (dth - twist * n) + bond.twisting * twist * n;
      const Vec3 shear_torque = shear.cross(n);
      y.segment<3>(ui) -= force;
      y.segment<3>(uj) += force;
      y.segment<3>(ui + 3) += bond.arm_first * shear_torque - moment;
      y.segment<3>(uj + 3) += bond.arm_second * shear_torque + moment;
    }

    /// The matrix-free product M^-1/2 K M^-1/2 x over the intact bonds; @p scale from
    /// inverse_square_root_mass().
    Eigen::VectorXd
    scaled_stiffness_product(const ParticleStore &p, const BondStore &bonds,
                             const Eigen::VectorXd &scale, const Eigen::VectorXd &x)
    {
      const Eigen::VectorXd scaled = scale.cwiseProduct(x);
      Eigen::VectorXd       y      = Eigen::VectorXd::Zero(x.size());
      for (std::size_t b = 0; b < bonds.size(); ++b)
        if (bonds.state[b] == BondState::intact)
          add_bond_product(LinearBond(p, bonds, b), bonds.first[b], bonds.second[b], scaled, y);
      return y.cwiseProduct(scale);
    }

    /// The largest eigenvalue of the symmetric tridiagonal matrix with diagonal @p alpha and
    /// off-diagonal @p beta (one shorter).
    double
    largest_tridiagonal_eigenvalue(const std::vector<double> &alpha,
                                   const std::vector<double> &beta)
    {
      const Eigen::Index n = alpha.size();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
      solver.computeFromTridiagonal(Eigen::Map<const Eigen::VectorXd>(alpha.data(), n),
                                    Eigen::Map<const Eigen::VectorXd>(beta.data(), n - 1),
                                    Eigen::EigenvaluesOnly);
      return solver.eigenvalues()(n - 1);
    }

    /// The largest eigenvalue of one bond's 12 x 12 M^-1/2 K_b M^-1/2, in closed form. K_b splits
    /// by the symmetry about the axis into: stretch (kb_n A (1/m_i + 1/m_j)); twist
    /// (kb_s J (1/I_i + 1/I_j)); and, twice, the shear and bending in a plane through the axis, a
    /// rank-2 4 x 4 block kb_s A g g^T + kb_n I h h^T over (v_i, phi_i, v_j, phi_j), scaled
    /// g = (-1/sqrt(m_i), -a_i/sqrt(I_i), 1/sqrt(m_j), -a_j/sqrt(I_j)),
    /// h = (0, -1/sqrt(I_i), 0, 1/sqrt(I_j)), whose eigenvalues are those of the 2 x 2 Gram
    /// matrix [[kb_s A g.g, c g.h], [c g.h, kb_n I h.h]], c = sqrt(kb_s A kb_n I).
    double
    bond_eigenvalue(const ParticleStore &p, const BondStore &bonds, const std::size_t b)
    {
      const LinearBond    bond(p, bonds, b);
      const std::uint32_t i = bonds.first[b], j = bonds.second[b];
      const double inv_m = p.inverse_mass[i] + p.inverse_mass[j];
      const double inv_I = p.inverse_inertia[i] + p.inverse_inertia[j];
      const double gg = inv_m + bond.arm_first * bond.arm_first * p.inverse_inertia[i] +
                        bond.arm_second * bond.arm_second * p.inverse_inertia[j];
      const double gh =
        bond.arm_first * p.inverse_inertia[i] - bond.arm_second * p.inverse_inertia[j];
      const double shear_term = bond.shear * gg, bending_term = bond.bending * inv_I;
      const double half_difference = 0.5 * (shear_term - bending_term);
      const double shear_bending   = 0.5 * (shear_term + bending_term) +
                                   std::sqrt(half_difference * half_difference +
                                             bond.shear * bond.bending * gh * gh);
      return std::max({bond.axial * inv_m, bond.twisting * inv_I, shear_bending});
    }
  } // namespace

  // Lanczos three-term recurrence w = A q_k - alpha_k q_k - beta_(k-1) q_(k-1); the Ritz values
  // are the eigenvalues of the tridiagonal (alpha, beta). It stops on convergence, at the
  // iteration limit, or when the Krylov space is exhausted (beta ~ 0: the Ritz value is exact).
  double
  estimate_bond_frequency(const ParticleStore &p, const BondStore &bonds)
  {
    if (bonds.n_intact() == 0)
      return 0.0;
    const Eigen::VectorXd scale = inverse_square_root_mass(p);
    std::mt19937 random(start_seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    Eigen::VectorXd q = Eigen::VectorXd::NullaryExpr(scale.size(), [&] { return uniform(random); });
    q.normalize();
    Eigen::VectorXd     q_previous = Eigen::VectorXd::Zero(q.size());
    std::vector<double> alpha, beta;
    double              ritz = 0.0;
    for (int k = 0; k < bond_frequency_max_iterations; ++k)
      {
        Eigen::VectorXd w = scaled_stiffness_product(p, bonds, scale, q);
        alpha.push_back(q.dot(w));
        w -= alpha.back() * q + (beta.empty() ? 0.0 : beta.back()) * q_previous;
        const double previous = ritz;
        ritz = largest_tridiagonal_eigenvalue(alpha, beta);
        const double norm = w.norm();
        if (std::abs(ritz - previous) < bond_frequency_tolerance * ritz ||
            norm <= breakdown_tolerance * ritz)
          break;
        beta.push_back(norm);
        q_previous = std::move(q);
        q          = w / norm;
      }
    return std::sqrt(ritz);
  }

  double
  bond_frequency_bound(const ParticleStore &p, const BondStore &bonds)
  {
    std::vector<double> sum(p.size(), 0.0);
    for (std::size_t b = 0; b < bonds.size(); ++b)
      if (bonds.state[b] == BondState::intact)
        {
          const double lambda = bond_eigenvalue(p, bonds, b);
          sum[bonds.first[b]] += lambda;
          sum[bonds.second[b]] += lambda;
        }
    double largest = 0.0;
    for (const double s : sum)
      largest = std::max(largest, s);
    return std::sqrt(largest);
  }
} // namespace floe::dem
