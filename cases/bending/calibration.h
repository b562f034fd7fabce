#pragma once
// The search for the bond strength that makes a bending test reach a target flexural strength
// (cases.md section 1). The peak flexural strength of a beam grows monotonically with its bond
// strength sigma_max = tau_max, and nearly in proportion: the search brackets the target with
// guesses along the curve's local power law (proportional at first), then closes the bracket by
// the Illinois method (regula falsi, halving the
// weight of an end that stays put twice, so that it converges superlinearly). It sees the test
// only as a function from bond strength to peak flexural strength, so that it can be tested on
// a synthetic curve without any DEM; one evaluation is one bending run.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace floe::cases::bending
{
  /// What the search is asked (SI units).
  struct CalibrationTarget
  {
    double       flexural_strength;   ///< the target sigma_f [Pa], > 0
    double       tolerance  = 0.02;   ///< stop when |sigma_f - target| <= tolerance * target [-], in (0, 0.5)
    double       first_guess;         ///< the bond strength of the first run [Pa], > 0
    unsigned int max_runs   = 16;     ///< give up after this many runs [-], >= 2

    /// Throws dem::InputError naming the option (--target-flexural-strength, --tolerance) or the
    /// bond strength.
    void check() const;
  };

  /// One run of the search.
  struct CalibrationRun
  {
    double bond_strength;     ///< sigma_max = tau_max [Pa]
    double flexural_strength; ///< the run's peak sigma_f [Pa]
    double relative_error;    ///< (sigma_f - target) / target [-]
  };

  struct CalibrationResult
  {
    bool                        converged = false;
    double                      bond_strength = 0.0;     ///< the best run's [Pa]
    double                      flexural_strength = 0.0; ///< the best run's [Pa]
    std::vector<CalibrationRun> runs;                    ///< in the order they ran
    std::string                 message;                 ///< how it ended, for the user
  };

  /// The peak flexural strength [Pa] of a bending run at a bond strength [Pa].
  using PeakStrength = std::function<double(double bond_strength)>;

  /// Searches for the bond strength that gives @p target's flexural strength within its
  /// tolerance, calling @p peak_strength once per run. Ends unconverged (with a message saying
  /// why, and the best run) when a run gives no positive finite strength, when no bracket is
  /// found, or after max_runs runs.
  CalibrationResult calibrate_bond_strength(const PeakStrength &peak_strength, const CalibrationTarget &target);
} // namespace floe::cases::bending
