#pragma once
// Implicit time integration of M u'' + C u' + K u = f (physics.md section 7) with the HHT-alpha
// method; alpha = 0 is Newmark's average acceleration (unconditionally stable, no numerical
// damping: the free undamped system keeps its energy exactly), alpha in (0, 1/3] damps the
// highest frequencies. C = a M + b K (Rayleigh). The time step is fixed, so the effective matrix
// is constant: it is factorized once (sparse Cholesky) and every step costs one fused product with
// M and K (MassStiffnessProduct) and one pair of triangular solves.
#include "structure/elastic_model.h"
#include "structure/sparse_cholesky.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace floe::structure
{
  /// y = M x_M + K x_K for the symmetric mass and stiffness matrices of one sparsity pattern, in
  /// one pass over the upper triangle with both values side by side: a third of the memory two
  /// separate products stream through, which is what bounds them. The integrator's right-hand
  /// side, once a step.
  class MassStiffnessProduct
  {
  public:
    /// std::logic_error unless @p mass and @p stiffness share their pattern and are symmetric.
    MassStiffnessProduct(const dealii::TrilinosWrappers::SparseMatrix &mass,
                         const dealii::TrilinosWrappers::SparseMatrix &stiffness);

    void vmult(FeVector &y, const FeVector &x_mass, const FeVector &x_stiffness) const;

  private:
    std::vector<std::uint32_t>         row_start_; ///< of the entries right of the diagonal
    std::vector<std::uint32_t>         column_;
    std::vector<std::array<double, 2>> value_;    ///< (M_ij, K_ij), j > i
    std::vector<std::array<double, 2>> diagonal_; ///< (M_ii, K_ii)
  };

  class NewmarkIntegrator
  {
  public:
    /// @p time_step [s]; @p hht_alpha in [0, 1/3]; Rayleigh @p mass_damping a [1/s] and
    /// @p stiffness_damping b [s].
    NewmarkIntegrator(const ElasticModel &model, double time_step, double hht_alpha,
                      double mass_damping, double stiffness_damping);

    /// Starts from u, v under the load f (the acceleration follows from the equation of motion).
    void set_state(const FeVector &u, const FeVector &v, const FeVector &f);

    /// One step to t + dt with the load @p f_next at the end of the step.
    void advance(const FeVector &f_next);

    const FeVector &displacement() const { return u_; }
    const FeVector &velocity() const { return v_; }
    double time_step() const { return dt_; }

    /// u, v, a, f and the work so far, one after the other (a checkpoint); restore() takes
    /// them back (std::invalid_argument for another size).
    std::vector<double> state() const;
    void                restore(const std::vector<double> &state);

    double kinetic_energy() const; ///< v^T M v / 2 [J]
    double strain_energy() const;  ///< u^T K u / 2 [J]
    /// Work of the loads so far, sum of (f_n + f_n+1)/2 . (u_n+1 - u_n) [J].
    double external_work() const { return external_work_; }
    double factorization_seconds() const { return solver_->factorization_seconds(); }

  private:
    const ElasticModel &model_;
    double dt_, alpha_, beta_, gamma_, mass_damping_, stiffness_damping_;
    std::unique_ptr<SparseCholesky> solver_; ///< of the effective matrix
    MassStiffnessProduct            mass_and_stiffness_;
    FeVector u_, v_, a_, f_, rhs_, y_mass_, y_stiffness_, u_next_;
    double   external_work_ = 0.0;
  };
} // namespace floe::structure
