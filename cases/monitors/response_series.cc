#include "cases/monitors/response_series.h"

namespace floe::cases
{
  using dem::Vec3;

  namespace
  {
    const std::vector<std::string> columns{"t_s",         "waterline_ux_m",   "waterline_uy_m",   "waterline_uz_m",
                                           "waterline_vx_m_s", "waterline_vy_m_s", "waterline_vz_m_s", "top_ux_m",
                                           "top_uy_m",    "top_uz_m",         "kinetic_J",        "strain_J",
                                           "work_by_ice_J"};

    /// The surface vertex nearest to @p point.
    std::size_t
    nearest_vertex(const std::vector<Vec3> &vertices, const Vec3 &point)
    {
      std::size_t best = 0;
      for (std::size_t v = 1; v < vertices.size(); ++v)
        if ((vertices[v] - point).squaredNorm() < (vertices[best] - point).squaredNorm())
          best = v;
      return best;
    }
  } // namespace

  ResponseSeries::ResponseSeries(const Simulation &simulation, const structure::ConeGeometry &cone,
                                 const std::filesystem::path &folder, const double interval)
    : CsvSeries(simulation, folder / "response.csv", columns, interval)
    , structure_(*simulation.flexible_structure())
  {
    // The probes: the ice side (-x) of the waterline and of the top ring.
    const Vec3   axis(cone.centre.x(), cone.centre.y(), 0.0);
    const double top = cone.height_above_waterline;
    at_waterline_ = nearest_vertex(structure_.surface_vertices(), axis - Vec3(cone.radius_at(0.0), 0.0, 0.0));
    at_top_       = nearest_vertex(structure_.surface_vertices(), axis + Vec3(-cone.radius_at(top), 0.0, top));
  }

  std::vector<double>
  ResponseSeries::row()
  {
    structure_.surface_motion(displacement_, velocity_);
    const Vec3 &u = displacement_[at_waterline_], &v = velocity_[at_waterline_], &top = displacement_[at_top_];
    const coupling::InterfaceEnergy e = simulation_.loop->energy();
    return {simulation_.system->time(), u.x(), u.y(), u.z(), v.x(), v.y(), v.z(), top.x(), top.y(), top.z(),
            e.structure_kinetic, e.structure_strain, e.work_by_ice_dem_side};
  }
} // namespace floe::cases
