#include "cases/monitors/refused_bond_series.h"

#include <cmath>

namespace floe::cases
{
  namespace
  {
    const std::vector<std::string> columns{"t_s",        "x_m",        "y_m",        "z_m",
                                           "particle_a", "particle_b", "gap_strain", "reason"};

    const char *
    reason(const dem::RefusedBond &r)
    {
      if (std::isnan(r.gap_strain))
        return "missing";
      return r.gap_strain > 0.0 ? "apart" : "overlapping";
    }

    ListRows<dem::RefusedBond>::Cells
    cells(const dem::RefusedBond &r)
    {
      return {r.time,
              r.position.x(),
              r.position.y(),
              r.position.z(),
              static_cast<double>(r.particle_id_a),
              static_cast<double>(r.particle_id_b),
              r.gap_strain,
              reason(r)};
    }
  } // namespace

  RefusedBondSeries::RefusedBondSeries(const Simulation &simulation, const std::filesystem::path &folder,
                                       const double row_interval)
    : simulation_(simulation)
    , row_times_(row_interval, row_interval, simulation.system->time_step())
    , rows_(folder / "refused_bonds.csv", columns, cells)
  {}

  void
  RefusedBondSeries::start()
  {
    rows_.start();
    rows_.write_new(simulation_.system->refused_bonds());
  }

  void
  RefusedBondSeries::sample()
  {
    if (row_times_.due(simulation_.system->time()))
      rows_.write_new(simulation_.system->refused_bonds());
  }

  void
  RefusedBondSeries::archive_state(dem::StateArchive &archive)
  {
    rows_.archive_state(archive);
    row_times_.archive_state(archive);
  }

  void
  RefusedBondSeries::flush()
  {
    rows_.flush();
  }

  void
  RefusedBondSeries::finish(nlohmann::ordered_json &)
  {
    rows_.write_new(simulation_.system->refused_bonds());
    rows_.flush();
  }
} // namespace floe::cases
