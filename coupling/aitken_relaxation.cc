#include "coupling/aitken_relaxation.h"

#include <algorithm>
#include <cmath>

namespace floe::coupling
{
  AitkenRelaxation::AitkenRelaxation(const double initial_relaxation)
    : initial_relaxation_(initial_relaxation)
    , relaxation_(initial_relaxation)
  {}

  void
  AitkenRelaxation::begin_window()
  {
    last_residual_.resize(0);
  }

  Eigen::VectorXd
  AitkenRelaxation::next_input(const Eigen::VectorXd &input, const Eigen::VectorXd &answer)
  {
    const Eigen::VectorXd residual = answer - input;
    if (last_residual_.size() == 0)
      relaxation_ = std::copysign(std::min(initial_relaxation_, std::abs(relaxation_)), relaxation_);
    else
      {
        const Eigen::VectorXd change = residual - last_residual_;
        const double          squared = change.squaredNorm();
        if (squared > 0.0)
          relaxation_ = -relaxation_ * last_residual_.dot(change) / squared;
      }
    last_residual_ = residual;
    return input + relaxation_ * residual;
  }
} // namespace floe::coupling
