#pragma once
// Aitken's dynamic relaxation of the implicit exchange's fixed point (Irons and Tuck 1969;
// Kuettler and Wall 2008; preCICE's "aitken" acceleration). A window maps the surface's motion the
// DEM is given at the window's end, x~, to the structure's answer under the window's load,
// x = S(x~); the window has converged where the residual r = x - x~ vanishes. Plain
// substitution (x~ <- x) diverges where the ice in contact outweighs what the structure moves
// with (the added-mass effect the explicit bound guards against); a relaxed step x~ <- x~ + w r
// converges for a small enough w, and Aitken's w, taken from the last two residuals as the
// secant of the map along them, -w' r'.(r - r') / |r - r'|^2, makes it converge as fast as a
// secant method does on the worst direction. Each window's first step is relaxed by the initial
// factor, or by the last window's last factor where that is smaller (its sign kept).
#include "dem/checkpoint.h"

#include <Eigen/Core>

namespace floe::coupling
{
  class AitkenRelaxation
  {
  public:
    /// @p initial_relaxation: the first step's factor, in (0, 1].
    explicit AitkenRelaxation(double initial_relaxation);

    /// A new window: its first step is relaxed by the initial factor (or less, see above).
    void begin_window();

    /// The next input of the map after it answered @p answer to @p input.
    Eigen::VectorXd next_input(const Eigen::VectorXd &input, const Eigen::VectorXd &answer);

    /// The factor of the last step [-].
    double relaxation() const { return relaxation_; }

    /// The last factor (which bounds the next window's first), for a checkpoint between windows.
    void archive_state(dem::StateArchive &archive) { archive(relaxation_); }

  private:
    double          initial_relaxation_;
    double          relaxation_;
    Eigen::VectorXd last_residual_; ///< empty at a window's first step
  };
} // namespace floe::coupling
