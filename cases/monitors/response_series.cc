#include "cases/monitors/response_series.h"

namespace floe::cases
{
  using dem::Vec3;

  namespace
  {
    const std::vector<std::string> columns{"t_s",         "waterline_ux_m",   "waterline_uy_m",   "waterline_uz_m",
                                           "waterline_vx_m_s", "waterline_vy_m_s", "waterline_vz_m_s", "top_ux_m",
                                           "top_uy_m",    "top_uz_m",         "top_vx_m_s",       "top_vy_m_s",
                                           "top_vz_m_s",  "kinetic_J",        "strain_J",         "work_by_ice_J"};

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

  ResponseProbes
  find_response_probes(const structure::Structure &structure, const structure::ConeGeometry &cone)
  {
    const Vec3   axis(cone.centre.x(), cone.centre.y(), 0.0);
    const double top = cone.height_above_waterline;
    return {nearest_vertex(structure.surface_vertices(), axis - Vec3(cone.radius_at(0.0), 0.0, 0.0)),
            nearest_vertex(structure.surface_vertices(), axis + Vec3(-cone.radius_at(top), 0.0, top))};
  }

  ResponseSeries::ResponseSeries(const Simulation &simulation, const structure::ConeGeometry &cone,
                                 const std::filesystem::path &folder, const double interval)
    : CsvSeries(simulation, folder / "response.csv", columns, interval)
    , structure_(*simulation.flexible_structure())
    , probes_(find_response_probes(structure_, cone))
  {}

  std::vector<double>
  ResponseSeries::row()
  {
    structure_.surface_motion(displacement_, velocity_);
    const Vec3 &u = displacement_[probes_.at_waterline], &v = velocity_[probes_.at_waterline];
    const Vec3 &u_top = displacement_[probes_.at_top], &v_top = velocity_[probes_.at_top];
    const coupling::InterfaceEnergy e = simulation_.loop->energy();
    return {simulation_.system->time(), u.x(), u.y(), u.z(), v.x(), v.y(), v.z(), u_top.x(), u_top.y(), u_top.z(),
            v_top.x(), v_top.y(), v_top.z(), e.structure_kinetic, e.structure_strain, e.work_by_ice_dem_side};
  }
} // namespace floe::cases
