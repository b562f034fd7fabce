#include "structure/modal.h"

#include "structure/parameter_error.h"
#include "structure/sparse_cholesky.h"

#include <deal.II/lac/arpack_solver.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

namespace floe::structure
{
  using namespace dealii;

  std::vector<double>
  Modes::frequencies_hz() const
  {
    std::vector<double> f(omega.size());
    std::transform(omega.begin(), omega.end(), f.begin(), [](double w) { return w / (2.0 * M_PI); });
    return f;
  }

  Modes
  compute_modes(const ElasticModel &model, const unsigned int n_modes, const ModeMass mass,
                const SparseCholesky *stiffness_inverse)
  {
    TrilinosWrappers::SparseMatrix dry_mass;
    if (mass == ModeMass::in_air && model.has_added_mass())
      {
        dry_mass.copy_from(model.mass_matrix());
        dry_mass.add(-1.0, model.added_mass_matrix());
      }
    const TrilinosWrappers::SparseMatrix &m = dry_mass.m() > 0 ? dry_mass : model.mass_matrix();
    if (n_modes + 2 >= model.n_dofs())
      throw ParameterError("parameter 'Structure/modes' = " + std::to_string(n_modes) +
                           " needs a finer mesh (the model has " + std::to_string(model.n_dofs()) +
                           " degrees of freedom)");
    std::optional<SparseCholesky> own_inverse;
    if (!stiffness_inverse)
      stiffness_inverse = &own_inverse.emplace(model.stiffness_matrix());
    const SparseCholesky &inverse = *stiffness_inverse; // shift-invert about 0
    SolverControl control(10000, 1e-10);
    const unsigned int n_arnoldi = std::min<unsigned int>(std::max(2 * n_modes + 2, 20u), model.n_dofs() - 1);
    ArpackSolver solver(control, ArpackSolver::AdditionalData(n_arnoldi, ArpackSolver::largest_magnitude, true));
    std::vector<std::complex<double>> eigenvalues(n_modes);
    std::vector<FeVector> vectors(n_modes, model.make_vector());
    solver.solve(model.stiffness_matrix(), m, inverse, eigenvalues, vectors, n_modes);

    std::vector<unsigned int> order(n_modes);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) { return eigenvalues[a].real() < eigenvalues[b].real(); });
    Modes modes;
    FeVector m_phi = model.make_vector();
    for (const unsigned int k : order)
      {
        FeVector phi = vectors[k];
        model.constraints().set_zero(phi);
        m.vmult(m_phi, phi);
        phi /= std::sqrt(phi * m_phi);
        // ARPACK's own failures are reported only in debug builds of deal.II: check each pair.
        const double lambda = eigenvalues[k].real();
        FeVector k_phi = model.make_vector(), residual = model.make_vector();
        model.stiffness_matrix().vmult(k_phi, phi);
        m.vmult(residual, phi);
        residual.sadd(-lambda, 1.0, k_phi);
        model.constraints().set_zero(residual);
        if (!(lambda > 0.0) || residual.l2_norm() > 1e-6 * k_phi.l2_norm())
          throw std::runtime_error("the modal analysis did not converge (mode " + std::to_string(modes.omega.size() + 1) +
                                   "); try fewer 'Structure/modes' or another mesh");
        modes.omega.push_back(std::sqrt(lambda));
        modes.shapes.push_back(std::move(phi));
      }
    return modes;
  }

  ModalIntegrator::ModalIntegrator(const std::vector<double> &omega,
                                   const std::vector<double> &damping_ratios,
                                   const double               time_step)
    : omega_(omega)
    , q_(omega.size(), 0.0)
    , q_rate_(omega.size(), 0.0)
  {
    for (std::size_t i = 0; i < omega.size(); ++i)
      {
        // d/dt [q, q', F] = [[0, 1, 0], [-w^2, -2 zeta w, 1], [0, 0, 0]] [q, q', F]: its
        // exponential over one step holds the exact transition and the response to a constant F.
        Eigen::Matrix3d system = Eigen::Matrix3d::Zero();
        system(0, 1) = 1.0;
        system(1, 0) = -omega[i] * omega[i];
        system(1, 1) = -2.0 * damping_ratios[i] * omega[i];
        system(1, 2) = 1.0;
        const Eigen::Matrix3d exact = (system * time_step).exp();
        transition_.push_back(exact.topLeftCorner<2, 2>());
        load_response_.push_back(exact.block<2, 1>(0, 2));
      }
  }

  void
  ModalIntegrator::advance(const std::vector<double> &modal_force)
  {
    for (std::size_t i = 0; i < q_.size(); ++i)
      {
        const Eigen::Vector2d next =
          transition_[i] * Eigen::Vector2d(q_[i], q_rate_[i]) + load_response_[i] * modal_force[i];
        q_[i] = next[0], q_rate_[i] = next[1];
      }
  }

  void
  ModalIntegrator::restore(const std::vector<double> &coordinates, const std::vector<double> &rates)
  {
    if (coordinates.size() != q_.size() || rates.size() != q_.size())
      throw std::invalid_argument("a modal state of another number of modes");
    q_ = coordinates, q_rate_ = rates;
  }

  double
  ModalIntegrator::kinetic_energy() const
  {
    double e = 0.0;
    for (const double r : q_rate_)
      e += 0.5 * r * r;
    return e;
  }

  double
  ModalIntegrator::strain_energy() const
  {
    double e = 0.0;
    for (std::size_t i = 0; i < q_.size(); ++i)
      e += 0.5 * omega_[i] * omega_[i] * q_[i] * q_[i];
    return e;
  }
} // namespace floe::structure
