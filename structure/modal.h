#pragma once
// Natural modes of the elastic model and the reduced (modal) model built on them. The modes solve
// K phi = omega^2 M phi for the lowest frequencies (ARPACK through deal.II, shift-invert with a
// sparse direct factorization of K) and are scaled to unit modal mass. The modal model keeps the
// first N modes; each modal coordinate q obeys q'' + 2 zeta omega q' + omega^2 q = phi^T f and is
// advanced exactly over a step in which the load is constant (the transition of the linear
// oscillator, from a matrix exponential), so it has no time-step limit and no numerical damping.
#include "structure/elastic_model.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace floe::structure
{
  /// The lowest modes, in ascending frequency.
  struct Modes
  {
    std::vector<double>   omega;  ///< circular frequencies [rad/s]
    std::vector<FeVector> shapes; ///< phi with phi^T M phi = 1

    std::vector<double> frequencies_hz() const;
  };

  /// Which mass matrix the modes solve with: M as the dynamics use it (with the water's added
  /// mass, where the model has one), or M without the water (the structure in air).
  enum class ModeMass
  {
    in_water,
    in_air
  };

  class SparseCholesky;

  /// The @p n_modes lowest modes of a clamped or sprung model (K must be positive definite).
  /// @p stiffness_inverse: K's factorization where the caller has one (else it is made here).
  Modes compute_modes(const ElasticModel &model, unsigned int n_modes, ModeMass mass = ModeMass::in_water,
                      const SparseCholesky *stiffness_inverse = nullptr);

  /// The reduced model: modal coordinates q and q' advanced exactly under a load constant over
  /// each step of length dt.
  class ModalIntegrator
  {
  public:
    /// @p damping_ratios: zeta per mode [-], in [0, 1); @p time_step [s].
    ModalIntegrator(const std::vector<double> &omega, const std::vector<double> &damping_ratios,
                    double time_step);

    /// One step under the modal forces @p modal_force (phi_i^T f) [N], constant over the step.
    void advance(const std::vector<double> &modal_force);

    std::size_t                 n_modes() const { return q_.size(); }
    /// Sets q and q' (a checkpoint).
    void restore(const std::vector<double> &coordinates, const std::vector<double> &rates);
    const std::vector<double>  &coordinates() const { return q_; }
    const std::vector<double>  &rates() const { return q_rate_; }
    double                      kinetic_energy() const; ///< sum q'^2 / 2 [J]
    double                      strain_energy() const;  ///< sum omega^2 q^2 / 2 [J]

  private:
    /// Per mode: [q, q']_next = A [q, q'] + B F.
    std::vector<Eigen::Matrix2d> transition_;
    std::vector<Eigen::Vector2d> load_response_;
    std::vector<double>          omega_, q_, q_rate_;
  };
} // namespace floe::structure
