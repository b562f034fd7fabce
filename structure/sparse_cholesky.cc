#include "structure/sparse_cholesky.h"

#include <deal.II/base/timer.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>

#include <stdexcept>

// OpenBLAS, where it is the BLAS that CHOLMOD calls, would start its own threads on the cores
// the DEM's threads use; its triangular solves on this problem's supernodes gain nothing from
// them. The symbol is weak: with another BLAS it is absent and nothing is called.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace floe::structure
{
  struct SparseCholesky::Factor
  {
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> llt;
  };

  SparseCholesky::SparseCholesky(const dealii::TrilinosWrappers::SparseMatrix &matrix)
    : factor_(std::make_unique<Factor>())
  {
    dealii::Timer timer;
    if (openblas_set_num_threads)
      openblas_set_num_threads(1);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(matrix.n_nonzero_elements());
    for (auto entry = matrix.begin(); entry != matrix.end(); ++entry)
      entries.emplace_back(entry->row(), entry->column(), entry->value());
    Eigen::SparseMatrix<double> a(matrix.m(), matrix.n());
    a.setFromTriplets(entries.begin(), entries.end());
    factor_->llt.compute(a);
    if (factor_->llt.info() != Eigen::Success)
      throw std::runtime_error("the structure's matrix is not positive definite (is the structure held?)");
    factorization_seconds_ = timer.wall_time();
  }

  SparseCholesky::~SparseCholesky() = default;

  void
  SparseCholesky::solve(FeVector &x, const FeVector &b) const
  {
    const auto n = static_cast<Eigen::Index>(b.size());
    Eigen::Map<Eigen::VectorXd>(x.begin(), n) = factor_->llt.solve(Eigen::Map<const Eigen::VectorXd>(b.begin(), n));
  }
} // namespace floe::structure
