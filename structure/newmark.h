#pragma once
// Implicit time integration of M u'' + C u' + K u = f (physics.md section 7) with the HHT-alpha
// method; alpha = 0 is Newmark's average acceleration (unconditionally stable, no numerical
// damping: the free undamped system keeps its energy exactly), alpha in (0, 1/3] damps the
// highest frequencies. C = a M + b K (Rayleigh). The load is held over each step, as the coupling
// gives it (the mean load of the DEM steps the step spans: the DEM's impulse over them and its work
// on the surface, whose motion the DEM takes as linear between the step's ends): where it changes from one step
// to the next, the acceleration jumps by M^-1 (f_n+1 - f_n) at the step's start, and the loads'
// work over the step is f_n+1 . (u_n+1 - u_n), the DEM's. (Taking the window's mean as the end
// value of a ramp from the last window's instead lags the load by half a window, and a light
// structure that follows its load then takes more work than the ice gave: the elastic light cone
// exchanging every 10 steps made 35 % less mean load than every step's.) For alpha = 0 the step
// is the trapezoidal rule in u and v, the same scheme, which needs no acceleration and so no
// M^-1. The time step is fixed, so the effective matrix (and for HHT the mass matrix) is
// constant: factorized once (sparse Cholesky); every step costs one fused product with M and K
// (MassStiffnessProduct) and one pair of triangular solves (HHT: two where the load changed).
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

    /// One step to t + dt under the load @p f held over the step.
    void advance(const FeVector &f);

    const FeVector &displacement() const { return u_; }
    const FeVector &velocity() const { return v_; }
    double time_step() const { return dt_; }

    /// u, v, a (HHT's; unused for alpha = 0), f and the work so far, one after the other (a
    /// checkpoint); restore() takes them back (std::invalid_argument for another size).
    std::vector<double> state() const;
    void                restore(const std::vector<double> &state);

    double kinetic_energy() const; ///< v^T M v / 2 [J]
    double strain_energy() const;  ///< u^T K u / 2 [J]
    /// Work of the loads so far, sum of f_n+1 . (u_n+1 - u_n) [J] (each step's held load).
    double external_work() const { return external_work_; }
    double factorization_seconds() const { return solver_->factorization_seconds(); }

  private:
    /// alpha = 0: the trapezoidal rule in u and v, which needs neither the acceleration nor M^-1.
    void average_acceleration_step(const FeVector &f);
    /// alpha > 0: HHT's step from the acceleration, which jumps with the load (hold_load()).
    void hht_step(const FeVector &f);
    /// u_n+1 = K_eff^-1 (M y_M + K y_K + @p load_factor f), and the loads' work f . du; returns
    /// du = u_n+1 - u_n (held in y_M).
    const FeVector &solve_step(const FeVector &f, double load_factor);
    /// f_n := @p f, and the acceleration with it: a_n += M^-1 (f - f_n).
    void hold_load(const FeVector &f);

    const ElasticModel &model_;
    double dt_, alpha_, beta_, gamma_, mass_damping_, stiffness_damping_;
    std::unique_ptr<SparseCholesky> solver_;      ///< of the effective matrix
    std::unique_ptr<SparseCholesky> mass_solver_; ///< of M (HHT only): the acceleration's jump where the load does
    MassStiffnessProduct            mass_and_stiffness_;
    FeVector u_, v_, a_, f_, rhs_, y_mass_, y_stiffness_, u_next_;
    double   external_work_ = 0.0;
  };
} // namespace floe::structure
