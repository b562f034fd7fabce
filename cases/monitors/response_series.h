#pragma once
// response.csv, for an elastic or modal structure: every Run/force interval, the displacement
// [m] and velocity [m/s] of the surface vertex at the ice side of the waterline and of the one at
// the ice side of the top, the structure's kinetic and strain energy [J] and the ice's work on it
// seen from the DEM [J].
#include "cases/monitors/csv_series.h"
#include "structure/cone_geometry.h"

#include <vector>

namespace floe::cases
{
  /// The surface vertices where the response is watched: those nearest to the ice side (-x) of
  /// the cone's waterline and of its top.
  struct ResponseProbes
  {
    std::size_t at_waterline = 0, at_top = 0;
  };
  ResponseProbes find_response_probes(const structure::Structure &structure, const structure::ConeGeometry &cone);

  class ResponseSeries : public CsvSeries
  {
  public:
    /// @p simulation must have a flexible structure.
    ResponseSeries(const Simulation &simulation, const structure::ConeGeometry &cone,
                   const std::filesystem::path &folder, double interval);

  private:
    std::vector<double> row() override;

    const structure::Structure &structure_;
    ResponseProbes              probes_;
    std::vector<dem::Vec3>      displacement_, velocity_;
  };
} // namespace floe::cases
