#include "structure/newmark.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floe::structure
{
  using namespace dealii;

  MassStiffnessProduct::MassStiffnessProduct(const TrilinosWrappers::SparseMatrix &mass,
                                             const TrilinosWrappers::SparseMatrix &stiffness)
  {
    const auto n = mass.m();
    if (stiffness.m() != n || stiffness.n_nonzero_elements() != mass.n_nonzero_elements())
      throw std::logic_error("MassStiffnessProduct: M and K differ in size or pattern");
    row_start_.reserve(n + 1);
    row_start_.push_back(0);
    diagonal_.assign(n, {0.0, 0.0});
    std::array<double, 2> largest{0.0, 0.0}; ///< of M's and of K's entries
    for (unsigned int row = 0; row < n; ++row)
      {
        // Each end() copies the next row out of Trilinos: take them once per row.
        const auto m_end = mass.end(row), k_end = stiffness.end(row);
        for (auto m = mass.begin(row), k = stiffness.begin(row); m != m_end; ++m, ++k)
          {
            if (k == k_end || k->column() != m->column())
              throw std::logic_error("MassStiffnessProduct: M and K differ in pattern in row " + std::to_string(row));
            largest = {std::max(largest[0], std::abs(m->value())), std::max(largest[1], std::abs(k->value()))};
            if (m->column() == row)
              diagonal_[row] = {m->value(), k->value()};
            else if (m->column() > row)
              {
                column_.push_back(m->column());
                value_.push_back({m->value(), k->value()});
              }
          }
        row_start_.push_back(static_cast<std::uint32_t>(column_.size()));
      }
    // The lower triangle is taken to mirror the upper one: check it does, on a vector of
    // pseudo-random entries in [-1, 1], against each matrix's own product (round-off of the
    // order of a row's entries times 1e-16; an asymmetry shows at the order of the entries).
    FeVector x(n), zero(n), fused(n), reference(n);
    for (unsigned int i = 0; i < n; ++i)
      x(i) = std::sin(1.0 + 12.9898 * i);
    for (const bool is_mass : {true, false})
      {
        (is_mass ? mass : stiffness).vmult(reference, x);
        vmult(fused, is_mass ? x : zero, is_mass ? zero : x);
        fused -= reference;
        if (fused.linfty_norm() > 1e-10 * largest[is_mass ? 0 : 1])
          throw std::logic_error(std::string("MassStiffnessProduct: ") + (is_mass ? "M" : "K") + " is not symmetric");
      }
  }

  void
  MassStiffnessProduct::vmult(FeVector &y, const FeVector &x_mass, const FeVector &x_stiffness) const
  {
    // One process: the local entries are all of them.
    double *const       out = y.begin();
    const double *const xm = x_mass.begin(), *const xk = x_stiffness.begin();
    const std::size_t   n  = diagonal_.size();
    for (std::size_t i = 0; i < n; ++i)
      out[i] = diagonal_[i][0] * xm[i] + diagonal_[i][1] * xk[i];
    for (std::size_t i = 0; i < n; ++i)
      {
        const double xm_i = xm[i], xk_i = xk[i];
        double       sum  = 0.0;
        for (std::uint32_t e = row_start_[i]; e < row_start_[i + 1]; ++e)
          {
            const std::uint32_t j = column_[e];
            const auto [m, k]     = value_[e];
            sum += m * xm[j] + k * xk[j];
            out[j] += m * xm_i + k * xk_i;
          }
        out[i] += sum;
      }
  }

  NewmarkIntegrator::NewmarkIntegrator(const ElasticModel &model, const double time_step,
                                       const double hht_alpha, const double mass_damping,
                                       const double stiffness_damping)
    : model_(model)
    , dt_(time_step)
    , alpha_(hht_alpha)
    , beta_(0.25 * (1.0 + hht_alpha) * (1.0 + hht_alpha))
    , gamma_(0.5 + hht_alpha)
    , mass_damping_(mass_damping)
    , stiffness_damping_(stiffness_damping)
    , mass_and_stiffness_(model.mass_matrix(), model.stiffness_matrix())
  {
    // K_eff = M / (beta dt^2) + (1 - alpha) (gamma / (beta dt) C + K), C = a M + b K.
    const double c0 = 1.0 / (beta_ * dt_ * dt_), c3 = gamma_ / (beta_ * dt_);
    TrilinosWrappers::SparseMatrix effective;
    effective.copy_from(model.mass_matrix());
    effective *= c0 + (1.0 - alpha_) * c3 * mass_damping_;
    effective.add((1.0 - alpha_) * (1.0 + c3 * stiffness_damping_), model.stiffness_matrix());
    solver_ = std::make_unique<SparseCholesky>(effective);
    if (alpha_ > 0.0)
      mass_solver_ = std::make_unique<SparseCholesky>(model.mass_matrix());
    for (FeVector *x : {&u_, &v_, &a_, &f_, &rhs_, &y_mass_, &y_stiffness_, &u_next_})
      *x = model.make_vector();
  }

  void
  NewmarkIntegrator::set_state(const FeVector &u, const FeVector &v, const FeVector &f)
  {
    u_ = u, v_ = v, f_ = f;
    if (alpha_ == 0.0)
      return; // the average acceleration's step needs no acceleration
    // M a = f - C v - K u.
    rhs_ = f;
    model_.stiffness_matrix().vmult(y_stiffness_, u);
    rhs_ -= y_stiffness_;
    if (mass_damping_ != 0.0 || stiffness_damping_ != 0.0)
      {
        model_.mass_matrix().vmult(y_mass_, v);
        rhs_.add(-mass_damping_, y_mass_);
        model_.stiffness_matrix().vmult(y_stiffness_, v);
        rhs_.add(-stiffness_damping_, y_stiffness_);
      }
    model_.constraints().set_zero(rhs_);
    mass_solver_->solve(a_, rhs_);
    model_.constraints().set_zero(a_);
  }

  void
  NewmarkIntegrator::hold_load(const FeVector &f)
  {
    // M (a+ - a) = f - f_n: the equation of motion at the step's start under the new load.
    rhs_.equ(1.0, f);
    rhs_.add(-1.0, f_);
    if (rhs_.linfty_norm() == 0.0)
      return;
    model_.constraints().set_zero(rhs_);
    FeVector &jump = u_next_;
    mass_solver_->solve(jump, rhs_);
    model_.constraints().set_zero(jump);
    a_ += jump;
    f_ = f;
  }

  void
  NewmarkIntegrator::advance(const FeVector &f)
  {
    if (alpha_ == 0.0)
      average_acceleration_step(f);
    else
      hht_step(f);
  }

  void
  NewmarkIntegrator::average_acceleration_step(const FeVector &f)
  {
    // The trapezoidal rule on M v' = f - C v - K u, u' = v: u_n+1 - u_n = dt (v_n + v_n+1) / 2 and
    // (4 M / dt^2 + 2 C / dt + K) u_n+1 = M (4 u_n / dt^2 + 4 v_n / dt) + 2 C u_n / dt - K u_n + 2 f.
    const double c0 = 4.0 / (dt_ * dt_), c1 = 4.0 / dt_, c3 = 2.0 / dt_;
    y_mass_.equ(c0 + c3 * mass_damping_, u_);
    y_mass_.add(c1, v_);
    y_stiffness_.equ(c3 * stiffness_damping_ - 1.0, u_);
    const FeVector &du = solve_step(f, 2.0);
    v_.sadd(-1.0, 2.0 / dt_, du);
    u_.swap(u_next_);
    f_ = f;
  }

  const FeVector &
  NewmarkIntegrator::solve_step(const FeVector &f, const double load_factor)
  {
    mass_and_stiffness_.vmult(rhs_, y_mass_, y_stiffness_);
    rhs_.add(load_factor, f);
    model_.constraints().set_zero(rhs_);
    solver_->solve(u_next_, rhs_);
    FeVector &du = y_mass_;
    du.equ(1.0, u_next_);
    du.add(-1.0, u_);
    external_work_ += f * du;
    return du;
  }

  void
  NewmarkIntegrator::hht_step(const FeVector &f)
  {
    hold_load(f);
    const double c0 = 1.0 / (beta_ * dt_ * dt_), c1 = 1.0 / (beta_ * dt_), c2 = 0.5 / beta_ - 1.0;
    const double c3 = gamma_ / (beta_ * dt_), c4 = 1.0 - gamma_ / beta_, c5 = dt_ * (1.0 - 0.5 * gamma_ / beta_);
    // The damping terms' known part w (C w enters the right-hand side), then
    // rhs = (1 - alpha) f_n+1 + alpha f_n + M y_M + K y_K.
    FeVector &w = u_next_;
    w.equ(c3, u_);
    w.add(-c4, v_, -c5, a_);
    w *= 1.0 - alpha_;
    w.add(-alpha_, v_);
    y_mass_.equ(c0, u_);
    y_mass_.add(c1, v_, c2, a_);
    y_mass_.add(mass_damping_, w);
    y_stiffness_.equ(stiffness_damping_, w);
    y_stiffness_.add(-alpha_, u_);
    const FeVector &du = solve_step(f, 1.0);

    // a_n+1 = c0 (u_n+1 - u_n) - c1 v_n - c2 a_n; v_n+1 = v_n + dt ((1 - gamma) a_n + gamma a_n+1).
    FeVector &a_next = y_stiffness_;
    a_next.equ(c0, du);
    a_next.add(-c1, v_, -c2, a_);
    v_.add(dt_ * (1.0 - gamma_), a_, dt_ * gamma_, a_next);
    a_ = a_next;
    u_.swap(u_next_);
  }

  std::vector<double>
  NewmarkIntegrator::state() const
  {
    std::vector<double> s;
    for (const FeVector *x : {&u_, &v_, &a_, &f_})
      s.insert(s.end(), x->begin(), x->end());
    s.push_back(external_work_);
    return s;
  }

  void
  NewmarkIntegrator::restore(const std::vector<double> &s)
  {
    const std::size_t n = u_.size();
    if (s.size() != 4 * n + 1)
      throw std::invalid_argument("a Newmark state of " + std::to_string(s.size()) + " values for " +
                                  std::to_string(n) + " degrees of freedom");
    auto from = s.begin();
    for (FeVector *x : {&u_, &v_, &a_, &f_})
      {
        std::copy(from, from + n, x->begin());
        from += n;
      }
    external_work_ = *from;
  }

  double
  NewmarkIntegrator::kinetic_energy() const
  {
    return 0.5 * quadratic_form(model_.mass_matrix(), v_);
  }

  double
  NewmarkIntegrator::strain_energy() const
  {
    return 0.5 * quadratic_form(model_.stiffness_matrix(), u_);
  }
} // namespace floe::structure
