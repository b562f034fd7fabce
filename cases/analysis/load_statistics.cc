#include "cases/analysis/load_statistics.h"

#include <algorithm>

namespace floe::cases::analysis
{
  void
  StepSums::add(const double x)
  {
    sum += x, sum_squares += x * x, max = std::max(max, x), min = std::min(min, x), ++n;
  }

  void
  StepSums::merge(const StepSums &other)
  {
    sum += other.sum, sum_squares += other.sum_squares, n += other.n;
    max = std::max(max, other.max), min = std::min(min, other.min);
  }

  double
  StepSums::mean() const
  {
    return n ? sum / n : 0.0;
  }

  double
  StepSums::standard_deviation() const
  {
    return n ? std::sqrt(std::max(0.0, sum_squares / n - mean() * mean())) : 0.0;
  }

  Estimate
  mean_and_error(const std::vector<double> &values)
  {
    const std::size_t n = values.size();
    Estimate          e;
    if (n == 0)
      return e;
    for (const double v : values)
      e.value += v / n;
    if (n < 2)
      return e;
    double squares = 0.0;
    for (const double v : values)
      squares += (v - e.value) * (v - e.value);
    e.uncertainty = std::sqrt(squares / (n - 1) / n);
    return e;
  }

  namespace
  {
    /// The sample standard deviation of @p values (0 for fewer than two).
    double
    spread(const std::vector<double> &values)
    {
      return mean_and_error(values).uncertainty * std::sqrt(static_cast<double>(values.size()));
    }
  } // namespace

  SeriesStatistics
  batch_statistics(const std::vector<StepSums> &bins, const int n_batches)
  {
    SeriesStatistics s;
    StepSums         all;
    for (const StepSums &b : bins)
      all.merge(b);
    s.n_steps                  = all.n;
    s.max.value                = all.max;
    s.min.value                = all.min;
    s.mean.value               = all.mean();
    s.standard_deviation.value = all.standard_deviation();

    const int n = std::min<int>(n_batches, bins.size());
    if (n < 2)
      return s;
    s.n_batches = n;
    std::vector<double> maxima, minima, means, deviations;
    for (int k = 0; k < n; ++k)
      {
        StepSums batch;
        for (std::size_t i = bins.size() * k / n; i < bins.size() * (k + 1) / n; ++i)
          batch.merge(bins[i]);
        maxima.push_back(batch.max), minima.push_back(batch.min);
        means.push_back(batch.mean()), deviations.push_back(batch.standard_deviation());
      }
    s.max.uncertainty                = spread(maxima);
    s.min.uncertainty                = spread(minima);
    s.mean.uncertainty               = mean_and_error(means).uncertainty;
    s.standard_deviation.uncertainty = mean_and_error(deviations).uncertainty;
    return s;
  }
} // namespace floe::cases::analysis
