#include "cases/monitors/force_series.h"

#include <cmath>

namespace floe::cases
{
  namespace
  {
    const std::vector<std::string> columns{"t_s",   "Fx_N",   "Fy_N",         "Fz_N",     "Mx_Nm",
                                           "My_Nm", "Mz_Nm", "broken_bonds", "particles"};
  }

  void
  RunningStatistics::add(const double x)
  {
    max = std::max(max, x), min = std::min(min, x), sum += x, sum_squares += x * x, ++n;
  }

  double
  RunningStatistics::mean() const
  {
    return n ? sum / n : 0.0;
  }

  double
  RunningStatistics::standard_deviation() const
  {
    return n ? std::sqrt(std::max(0.0, sum_squares / n - mean() * mean())) : 0.0;
  }

  ForceSeries::ForceSeries(const Simulation &simulation, const std::filesystem::path &folder, const double interval)
    : CsvSeries(simulation, folder / "forces.csv", columns, interval)
  {}

  std::vector<double>
  ForceSeries::row()
  {
    const dem::System           &system = *simulation_.system;
    const dem::TriangleMeshWall &wall   = simulation_.wall();
    const dem::Vec3 f = wall.total_force(), m = wall.total_moment();
    for (int k = 0; k < 3; ++k)
      force_[k].add(f[k]);
    return {system.time(), f.x(), f.y(), f.z(), m.x(), m.y(), m.z(),
            static_cast<double>(system.broken_bonds().size()),
            static_cast<double>(system.particles().size())};
  }

  void
  ForceSeries::finish(nlohmann::ordered_json &summary)
  {
    CsvSeries::finish(summary);
    const char *names[] = {"Fx", "Fy", "Fz"};
    for (int k = 0; k < 3; ++k)
      summary["forces"][names[k]] = {{"max", force_[k].max},
                                     {"min", force_[k].min},
                                     {"mean", force_[k].mean()},
                                     {"std", force_[k].standard_deviation()}};
  }
} // namespace floe::cases
