#pragma once
// forces.csv: the force [N] and moment [N m] of the ice on the structure against time, with the
// broken bonds and the particles left, every Run/force interval; and the running statistics of
// the force (max, min, mean, standard deviation) for summary.json. The moment is about the
// global origin, which lies on the cone's axis at the waterline (the cone's centre is (0, 0));
// the force is the one on the structure, +x the drift direction, +z up.
#include "cases/monitors/csv_series.h"

#include <cmath>

namespace floe::cases
{
  /// Running max, min, mean and standard deviation of one quantity.
  struct RunningStatistics
  {
    double max = -HUGE_VAL, min = HUGE_VAL, sum = 0.0, sum_squares = 0.0;
    long   n = 0;

    void   add(double x);
    double mean() const;
    double standard_deviation() const;
  };

  class ForceSeries : public CsvSeries
  {
  public:
    ForceSeries(const Simulation &simulation, const std::filesystem::path &folder, double interval);

    void finish(nlohmann::ordered_json &summary) override;

  private:
    std::vector<double> row() override;
    void                archive_extra(dem::StateArchive &archive) override { archive(force_); }

    RunningStatistics force_[3];
  };
} // namespace floe::cases
