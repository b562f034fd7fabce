#pragma once
// response.csv, for an elastic or modal structure: every Run/force interval, the displacement
// [m] and velocity [m/s] of the surface vertex at the ice side of the waterline, the
// displacement of the one at the ice side of the top, the structure's kinetic and strain energy
// [J] and the ice's work on it seen from the DEM [J].
#include "cases/monitors/csv_series.h"
#include "structure/cone_geometry.h"

#include <vector>

namespace floe::cases
{
  class ResponseSeries : public CsvSeries
  {
  public:
    /// @p simulation must have a flexible structure.
    ResponseSeries(const Simulation &simulation, const structure::ConeGeometry &cone,
                   const std::filesystem::path &folder, double interval);

  private:
    std::vector<double> row() override;

    const structure::Structure &structure_;
    std::size_t                 at_waterline_, at_top_; ///< the probes' surface vertices
    std::vector<dem::Vec3>      displacement_, velocity_;
  };
} // namespace floe::cases
