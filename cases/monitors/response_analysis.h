#pragma once
// The analysis of a flexible structure's response, beside the load analysis and over its window
// (cases.md section 3): at every structural step in the window, the drift-direction (x)
// displacement and velocity of the waterline probe and the displacement of the top probe
// (ResponseProbes) go into the load analysis's bins. At the end it writes their statistics with
// their batch-means uncertainties, their Welch spectra (response_spectrum.csv, on the load
// spectrum's frequencies, with the waterline's acceleration spectrum, (2 pi f)^2 times the
// velocity's), the response's dynamic amplification, and the lock-in indicator of the load
// against the first natural frequency in water (from one segment over the whole window, the
// finest resolution), into the summary's "analysis" / "response".
//
// The dynamic amplification is the response's standard deviation over that of the quasi-static
// response to the same load: std(u_x) / (std(F_x) / k), with k = mean(F_x) / mean(u_x) the
// structure's stiffness under the load's mean distribution, as the run itself shows it (1 for a
// load slow against the structure, above 1 near resonance, below 1 above it).
#include "cases/analysis/load_statistics.h"
#include "cases/monitors/load_analysis.h"
#include "cases/monitors/response_series.h"

#include <array>
#include <filesystem>
#include <vector>

namespace floe::cases
{
  class ResponseAnalysis : public Monitor
  {
  public:
    /// The response of the flexible structure of @p simulation over the window of @p load, at the
    /// probes of @p cone, in ice drifting at @p drift_speed [m/s], written into @p folder.
    ResponseAnalysis(const Simulation &simulation, const LoadAnalysis &load, const structure::ConeGeometry &cone,
                     double drift_speed, std::filesystem::path folder);

    void sample() override;
    void archive_state(dem::StateArchive &archive) override;
    void finish(nlohmann::ordered_json &summary) override;

  private:
    /// waterline u_x [m], waterline v_x [m/s], top u_x [m]
    using ResponseSums = std::array<analysis::StepSums, 3>;

    std::vector<double>    bin_means(int k) const;
    nlohmann::ordered_json spectra(const std::vector<std::vector<double>> &series);
    nlohmann::ordered_json amplification(const std::vector<double> &waterline_ux) const;

    const Simulation           &simulation_;
    const structure::Structure &structure_;
    const LoadAnalysis         &load_;
    ResponseProbes              probes_;
    double                      drift_speed_;
    std::filesystem::path       folder_;
    std::vector<dem::Vec3>      displacement_, velocity_;

    double                    sampled_time_ = -1.0; ///< the structure's time last sampled [s]
    std::vector<ResponseSums> bins_;
  };
} // namespace floe::cases
