#pragma once
// A sparse symmetric positive definite matrix factorized once (supernodal Cholesky, CHOLMOD
// through Eigen) and solved many times: the effective matrix of the time integration, the mass
// matrix for the initial acceleration, the stiffness for the modes' shift-invert. On the default
// cone (8,928 DoFs, Q2) one solve takes 1.6 ms where Trilinos Amesos KLU took 7.7 ms.
#include "structure/elastic_model.h"

#include <memory>

namespace floe::structure
{
  class SparseCholesky
  {
  public:
    /// Factorizes @p matrix (symmetric positive definite); std::runtime_error if it is not.
    explicit SparseCholesky(const dealii::TrilinosWrappers::SparseMatrix &matrix);
    ~SparseCholesky();

    /// x = A^-1 b.
    void solve(FeVector &x, const FeVector &b) const;
    void vmult(FeVector &x, const FeVector &b) const { solve(x, b); } ///< A^-1 as an operator

    double factorization_seconds() const { return factorization_seconds_; }

  private:
    struct Factor;
    std::unique_ptr<Factor> factor_;
    double                  factorization_seconds_ = 0.0;
  };
} // namespace floe::structure
