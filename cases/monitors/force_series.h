#pragma once
// forces.csv: the force [N] of the ice on the structure against time, its moment [N m] about the
// cone's axis at the waterline and about the foundation (the axis at the shaft's bottom, what a
// designer checks the foundation for), with the broken bonds and the particles left, every
// Run/force interval. The force is the one on the structure, +x the drift direction, +z up. Its
// statistics are the load analysis's (load_analysis.h), over every step of the window.
#include "cases/monitors/csv_series.h"
#include "structure/cone_geometry.h"

namespace floe::cases
{
  class ForceSeries : public CsvSeries
  {
  public:
    ForceSeries(const Simulation &simulation, const structure::ConeGeometry &cone,
                const std::filesystem::path &folder, double interval);

  private:
    std::vector<double> row() override;

    dem::Vec3 waterline_, foundation_; ///< the moments' reference points [m]
  };
} // namespace floe::cases
