#pragma once
// The analysis of the ice load, computed by the run itself so that summary.json carries it
// (physics.md section 8, cases.md section 2): over a window that leaves out the approach and the
// start-up, the statistics of Fx, Fy, Fz in the study's Table-4 form with their uncertainties;
// the Welch spectra and the dominant ice-load frequency with its resolution; the breaking
// events (the peaks of the saw-tooth) and their mean period; the horizontal-to-vertical ratio
// against ISO 19906's; the depth and polar profiles of the force and the pressure map over the
// surface's triangles.
//
// The window. Before the first contact the ice only approaches; the first cycles after it load
// an edge with no rubble under it yet. The window opens at Analysis/start time, by default at
// the first contact plus a settling time: the time the ice needs to advance by the length of the
// cone's submerged face (waterline to neck, neck_depth / sin(angle)) at the drift speed, after
// which the first broken pieces have been pushed down the face past the neck by the ice behind
// them and the rubble under the cone is in the state that recurs (0.82 s at 0.2 m/s).
//
// Every DEM step of the window is added: its force to the bin of Analysis/bin interval it falls
// in (sums, squares and extremes: the statistics are those of every step, the spectra and the
// breaking events those of the bins' means, which filter what lies above the bins' Nyquist
// frequency instead of aliasing it), and its triangle forces to the profiles. What it writes:
// spectrum.csv, breaking_events.csv, profile_depth.csv, profile_polar.csv and pressure_map.vtp
// (the surface at rest with the mean and maximum pressure per triangle), and the summary's
// "forces" and "analysis".
#include "cases/analysis/breaking_events.h"
#include "cases/analysis/load_profiles.h"
#include "cases/analysis/load_statistics.h"
#include "cases/monitor.h"
#include "cases/parameters/analysis_parameters.h"
#include "cases/simulation.h"
#include "structure/cone_geometry.h"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace floe::cases
{
  /// An estimate as summary.json holds it: {"value", "uncertainty"}.
  nlohmann::ordered_json to_json(const analysis::Estimate &e);
  /// Statistics as summary.json holds them: max, min, mean, std (estimates), steps, batches.
  nlohmann::ordered_json to_json(const analysis::SeriesStatistics &s);
  /// Writes a CSV file of @p header and the rows of @p columns (of equal lengths).
  void write_csv(const std::filesystem::path &path, const std::string &header,
                 const std::vector<std::vector<double>> &columns);

  /// The settling time [s] of @p parameters after a first contact at @p contact [s]: theirs,
  /// or (auto) the time the ice takes by @p drift to drift the cone's submerged face length
  /// neck_depth / sin(angle) (see above): that length over the drift speed once the ramp is over.
  double settling_time(const AnalysisParameters &parameters, const structure::ConeGeometry &cone,
                       const dem::DriftSchedule &drift, double contact);

  class LoadAnalysis : public Monitor
  {
  public:
    /// The analysis of the load on the structure of @p simulation round the axis of @p cone, for
    /// ice drifting by @p drift with friction @p friction [-] on the structure, written into
    /// @p folder.
    LoadAnalysis(const Simulation &simulation, const AnalysisParameters &parameters,
                 const structure::ConeGeometry &cone, const dem::DriftSchedule &drift, double friction,
                 std::filesystem::path folder);

    void sample() override;
    void archive_state(dem::StateArchive &archive) override;
    void finish(nlohmann::ordered_json &summary) override;

    /// The bin that time @p t [s] falls in; none before the window opens.
    std::optional<std::size_t> bin_of(double t) const;
    /// The means of the complete bins of component @p k (0 Fx, 1 Fy, 2 Fz) [N].
    std::vector<double> bin_means(int k) const;
    const AnalysisParameters &parameters() const { return parameters_; }

  private:
    using ComponentSums = std::array<analysis::StepSums, 3>; ///< Fx, Fy, Fz [N]

    nlohmann::ordered_json window() const;
    nlohmann::ordered_json spectra();
    /// Finds the breaking events (into events_) and writes them.
    nlohmann::ordered_json breaking_events(double fx_standard_deviation);
    nlohmann::ordered_json horizontal_to_vertical(const analysis::SeriesStatistics &fx,
                                                  const analysis::SeriesStatistics &fz) const;
    nlohmann::ordered_json profiles() const;

    const Simulation     &simulation_;
    AnalysisParameters    parameters_;
    structure::ConeGeometry cone_;
    dem::DriftSchedule    drift_;
    double                friction_;
    std::filesystem::path folder_;
    std::vector<dem::Vec3> rest_vertices_; ///< of the surface at t = 0 [m], for the map
    analysis::LoadProfiles profiles_;

    double                     first_contact_ = -1.0; ///< [s]; < 0: none yet
    double                     start_         = -1.0; ///< of the window [s]; < 0: not known yet
    std::vector<ComponentSums> bins_;
    analysis::BreakingEvents   events_; ///< at the end, from breaking_events()
  };
} // namespace floe::cases
