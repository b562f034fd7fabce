#include "cases/bending/calibration.h"

#include "dem/input_error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace floe::cases::bending
{
  namespace
  {
    /// How far past the target a bracketing guess aims, in tolerances [-]: the curve is nearly a
    /// power law locally, so a guess aimed this far beyond the target lands on its other side
    /// unless the curve bends away more than that.
    constexpr double overshoot_in_tolerances = 2.0;
    /// Bracketing runs after the first before the search gives up [-]: a curve anywhere near a
    /// power law is bracketed in one or two.
    constexpr unsigned int max_bracketing_runs = 6;

    /// The runs so far and the evaluation of one more.
    class Search
    {
    public:
      Search(const PeakStrength &peak_strength, const CalibrationTarget &target)
        : peak_strength_(peak_strength)
        , target_(target)
      {}

      /// Runs at @p bond_strength; false when the result is unusable or the runs are spent.
      bool
      evaluate(const double bond_strength)
      {
        const double sigma = peak_strength_(bond_strength);
        result_.runs.push_back({bond_strength, sigma, (sigma - target_.flexural_strength) / target_.flexural_strength});
        if (!(std::isfinite(sigma) && sigma > 0.0))
          return stop(describe("gave no positive finite peak flexural strength", last()));
        if (!best() || std::abs(last().relative_error) < std::abs(best()->relative_error))
          best_index_ = result_.runs.size() - 1;
        if (std::abs(last().relative_error) <= target_.tolerance)
          {
            result_.converged = true;
            return stop(describe("reached the target within the tolerance", last()));
          }
        if (result_.runs.size() >= target_.max_runs)
          return stop("no bond strength within the tolerance after " + std::to_string(target_.max_runs) + " runs");
        return true;
      }

      const CalibrationRun &last() const { return result_.runs.back(); }

      /// Ends the search unconverged with @p why; returns false.
      bool
      stop(const std::string &why)
      {
        result_.message = why;
        return false;
      }

      CalibrationResult
      result()
      {
        if (best())
          {
            result_.bond_strength     = best()->bond_strength;
            result_.flexural_strength = best()->flexural_strength;
          }
        return result_;
      }

      std::string
      describe(const std::string &what, const CalibrationRun &run) const
      {
        std::ostringstream s;
        s << "the run at bond strength " << run.bond_strength << " Pa " << what << " (peak flexural strength "
          << run.flexural_strength << " Pa, target " << target_.flexural_strength << " Pa)";
        return s.str();
      }

    private:
      const CalibrationRun *best() const { return result_.runs.empty() ? nullptr : &result_.runs[best_index_]; }

      const PeakStrength      &peak_strength_;
      const CalibrationTarget &target_;
      CalibrationResult        result_;
      std::size_t              best_index_ = 0;
    };

    /// The local exponent p of the curve sigma_f ~ x^p between runs @p a and @p b, kept within
    /// [1/5, 5] so that a noisy pair of runs cannot throw the next guess far off [-].
    double
    local_exponent(const CalibrationRun &a, const CalibrationRun &b)
    {
      const double p = std::log(b.flexural_strength / a.flexural_strength) / std::log(b.bond_strength / a.bond_strength);
      return std::isfinite(p) ? std::clamp(p, 0.2, 5.0) : 1.0;
    }

    /// The next bracketing guess from @p run: the bond strength that reaches the target if the
    /// curve goes as x^p through the run (p = @p exponent; 1, proportional, before two runs),
    /// pushed past the target by the overshoot.
    double
    bracketing_guess(const CalibrationRun &run, const double exponent, const CalibrationTarget &target)
    {
      const double push = 1.0 + std::copysign(overshoot_in_tolerances * target.tolerance, -run.relative_error);
      return run.bond_strength * std::pow(target.flexural_strength / run.flexural_strength * push, 1.0 / exponent);
    }

    /// The Illinois method between @p low and @p high, whose errors have opposite signs.
    void
    illinois(Search &search, CalibrationRun a, CalibrationRun b)
    {
      double fa = a.relative_error, fb = b.relative_error;
      for (;;)
        {
          const double x = b.bond_strength - fb * (b.bond_strength - a.bond_strength) / (fb - fa);
          if (!search.evaluate(x))
            return;
          const CalibrationRun c = search.last();
          if ((c.relative_error > 0.0) != (fb > 0.0))
            a = b, fa = fb; // the bracket's far end moves: plain regula falsi
          else
            fa *= 0.5; // the same end stays: Illinois halves its weight
          b = c, fb = c.relative_error;
        }
    }
  } // namespace

  void
  CalibrationTarget::check() const
  {
    dem::require_positive("--target-flexural-strength", flexural_strength, "Pa");
    dem::require_in_range("--tolerance", tolerance, "", 0.0, dem::Bound::open, 0.5, dem::Bound::open);
    dem::require_positive("bond strength of the first run", first_guess, "Pa");
    dem::require_in_range("calibration runs", max_runs, "", 2.0, dem::Bound::closed, HUGE_VAL, dem::Bound::open);
  }

  CalibrationResult
  calibrate_bond_strength(const PeakStrength &peak_strength, const CalibrationTarget &target)
  {
    target.check();
    Search search(peak_strength, target);
    if (!search.evaluate(target.first_guess))
      return search.result();
    // Bracket: guesses along the curve's local power law (proportional at first), each aimed a
    // little past the target, until two runs lie on either side of it. A guess that does not
    // come closer means the curve is not monotone increasing.
    CalibrationRun previous = search.last();
    double         exponent = 1.0;
    for (unsigned int n = 0;; ++n)
      {
        if (n == max_bracketing_runs)
          {
            search.stop(search.describe("came no closer than this: no bracket after " +
                                          std::to_string(max_bracketing_runs) +
                                          " guesses (is the target within reach?)",
                                        previous));
            return search.result();
          }
        if (!search.evaluate(bracketing_guess(previous, exponent, target)))
          return search.result();
        const CalibrationRun run = search.last();
        exponent                 = local_exponent(previous, run);
        if ((run.relative_error > 0.0) != (previous.relative_error > 0.0))
          {
            illinois(search, previous, run);
            return search.result();
          }
        if (std::abs(run.relative_error) >= std::abs(previous.relative_error))
          {
            search.stop(search.describe("came no closer to the target than the one before it: no bracket (the "
                                        "peak strength does not grow towards the target: is it monotone in the "
                                        "bond strength, the target within its reach?)",
                                        run));
            return search.result();
          }
        previous = run;
      }
  }
} // namespace floe::cases::bending
