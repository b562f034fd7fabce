#pragma once
// The statistics of a load series in the study's Table-4 form (max, min, mean, standard
// deviation), each with its uncertainty. DEM loads are chaotic: two runs of the same scene, or a
// run and the study, differ by more than rounding, so a statistic is worth only as much as its
// uncertainty. The series arrives as consecutive bins of StepSums (the sums of every DEM step in
// the bin, so that max and min are those of every step, not of sampled rows); the uncertainty is
// that of batch means: the window is cut into a few batches of consecutive bins, each batch gives
// its own statistic, and the spread of those estimates over sqrt(number of batches) is the
// standard error of the whole window's (exact for batches longer than the series' correlation
// time, a load cycle or two). For max and min, which do not average, the uncertainty given is
// the spread of the batch maxima (minima) itself: how much the extreme of a window as long as a
// batch varies.
#include <cmath>
#include <cstdint>
#include <vector>

namespace floe::cases::analysis
{
  /// A value with its uncertainty (one standard error, or a spread; see the header).
  struct Estimate
  {
    double value       = 0.0;
    double uncertainty = 0.0;
  };

  /// The sums of one quantity over consecutive steps: enough for their mean, standard
  /// deviation and extremes, and for merging stretches.
  struct StepSums
  {
    double        sum = 0.0, sum_squares = 0.0, max = -HUGE_VAL, min = HUGE_VAL;
    std::uint64_t n = 0;

    void   add(double x);
    void   merge(const StepSums &other);
    double mean() const;
    double standard_deviation() const; ///< of the population of steps
  };

  /// max, min, mean and standard deviation, each with its uncertainty.
  struct SeriesStatistics
  {
    Estimate max, min, mean, standard_deviation;
    std::uint64_t n_steps   = 0;
    int           n_batches = 0; ///< that the uncertainties come from
  };

  /// The statistics of the steps in @p bins, with batch-means uncertainties from @p n_batches
  /// batches of consecutive bins (fewer when there are fewer bins; none below 2: uncertainties 0).
  SeriesStatistics batch_statistics(const std::vector<StepSums> &bins, int n_batches);

  /// Mean and the standard error of the mean of @p values (0 error for fewer than two).
  Estimate mean_and_error(const std::vector<double> &values);
} // namespace floe::cases::analysis
