#include "cases/monitors/force_series.h"

namespace floe::cases
{
  namespace
  {
    const std::vector<std::string> columns{
      "t_s",   "Fx_N",  "Fy_N",  "Fz_N",           "Mx_waterline_Nm", "My_waterline_Nm", "Mz_Nm", "Mx_foundation_Nm",
      "My_foundation_Nm", "broken_bonds", "particles"};
  }

  ForceSeries::ForceSeries(const Simulation &simulation, const structure::ConeGeometry &cone,
                           const std::filesystem::path &folder, const double interval)
    : CsvSeries(simulation, folder / "forces.csv", columns, interval)
    , waterline_(cone.centre.x(), cone.centre.y(), 0.0)
    , foundation_(cone.centre.x(), cone.centre.y(), -cone.shaft_depth)
  {}

  // The wall's moment is about the global origin; about a point p it is M - p x F.
  std::vector<double>
  ForceSeries::row()
  {
    const dem::System           &system = *simulation_.system;
    const dem::TriangleMeshWall &wall   = simulation_.wall();
    const dem::Vec3 f = wall.total_force(), m = wall.total_moment();
    const dem::Vec3 at_waterline = m - waterline_.cross(f), at_foundation = m - foundation_.cross(f);
    return {system.time(),     f.x(),           f.y(),           f.z(),
            at_waterline.x(),  at_waterline.y(), at_waterline.z(), at_foundation.x(),
            at_foundation.y(), static_cast<double>(system.broken_bonds().size()),
            static_cast<double>(system.particles().size())};
  }
} // namespace floe::cases
