#include "cases/monitors/response_analysis.h"

#include "cases/analysis/lock_in.h"
#include "cases/analysis/spectrum.h"

#include <cmath>

namespace floe::cases
{
  using nlohmann::ordered_json;

  namespace
  {
    const char *const response_names[] = {"waterline_ux_m", "waterline_vx_m_s", "top_ux_m"};

    ordered_json
    to_json(const analysis::LockInIndicator &r)
    {
      return {{"natural_frequency_Hz", r.natural_frequency},
              {"band_half_width_Hz", r.band_half_width},
              {"resolution_Hz", r.resolution},
              {"load_frequency_Hz", r.load_frequency},
              {"response_frequency_Hz", r.response_frequency},
              {"load_share_at_natural_frequency", r.load_share},
              {"response_share_at_natural_frequency", r.response_share},
              {"peak_velocity_m_per_s", r.peak_velocity},
              {"peak_velocity_over_drift_speed", r.peak_velocity_over_drift},
              {"resolved", r.resolved},
              {"captured", r.captured},
              {"locked", r.locked}};
    }
  } // namespace

  ResponseAnalysis::ResponseAnalysis(const Simulation &simulation, const LoadAnalysis &load,
                                     const structure::ConeGeometry &cone, const double drift_speed,
                                     std::filesystem::path folder)
    : simulation_(simulation)
    , structure_(*simulation.flexible_structure())
    , load_(load)
    , probes_(find_response_probes(structure_, cone))
    , drift_speed_(drift_speed)
    , folder_(std::move(folder))
  {}

  void
  ResponseAnalysis::sample()
  {
    // the structure moves only when it steps: sample each of its states once
    if (structure_.time() == sampled_time_)
      return;
    sampled_time_                        = structure_.time();
    const std::optional<std::size_t> bin = load_.bin_of(simulation_.system->time());
    if (!bin)
      return;
    if (*bin >= bins_.size())
      bins_.resize(*bin + 1);
    structure_.surface_motion(displacement_, velocity_);
    bins_[*bin][0].add(displacement_[probes_.at_waterline].x());
    bins_[*bin][1].add(velocity_[probes_.at_waterline].x());
    bins_[*bin][2].add(displacement_[probes_.at_top].x());
  }

  void
  ResponseAnalysis::archive_state(dem::StateArchive &archive)
  {
    archive(sampled_time_), archive(bins_);
  }

  std::vector<double>
  ResponseAnalysis::bin_means(const int k) const
  {
    // as the load's: the complete bins only, and a bin no structural step fell in (exchange
    // intervals longer than a bin) takes the previous one's value
    std::vector<double> means;
    for (std::size_t i = 0; i + 1 < bins_.size(); ++i)
      means.push_back(bins_[i][k].n > 0 ? bins_[i][k].mean() : (means.empty() ? 0.0 : means.back()));
    return means;
  }

  ordered_json
  ResponseAnalysis::spectra(const std::vector<std::vector<double>> &series)
  {
    // the load's segment length, so that response_spectrum.csv shares spectrum.csv's frequencies
    const AnalysisParameters &p    = load_.parameters();
    const double              rate = 1.0 / p.bin_interval;
    const std::size_t         n    = load_.bin_means(0).size() / p.segments;
    std::vector<std::vector<double>> columns;
    ordered_json                     j;
    for (int k = 0; k < 3; ++k)
      {
        const analysis::PowerSpectrum s = analysis::welch_spectrum(series[k], rate, n);
        if (s.frequency.empty())
          return {{"note", "the window is too short for a spectrum"}};
        if (columns.empty())
          columns.push_back(s.frequency);
        columns.push_back(s.density);
        j[response_names[k]] = {{"dominant_frequency_Hz", analysis::dominant_frequency(s)}};
        if (k == 1)
          {
            // the acceleration's: a derivative multiplies the spectrum by (2 pi f)^2
            std::vector<double> acceleration;
            for (std::size_t i = 0; i < s.density.size(); ++i)
              acceleration.push_back(std::pow(2.0 * M_PI * s.frequency[i], 2) * s.density[i]);
            columns.push_back(acceleration);
          }
        if (k == 0)
          j["resolution_Hz"] = s.resolution;
      }
    write_csv(folder_ / "response_spectrum.csv",
              "f_Hz,waterline_ux_m2_per_Hz,waterline_vx_m2_s2_per_Hz,waterline_ax_m2_s4_per_Hz,top_ux_m2_per_Hz",
              columns);
    j["file"] = "response_spectrum.csv";
    return j;
  }

  ordered_json
  ResponseAnalysis::amplification(const std::vector<double> &waterline_ux) const
  {
    const auto statistics = [](const std::vector<double> &x) {
      analysis::StepSums sums;
      for (const double v : x)
        sums.add(v);
      return sums;
    };
    const analysis::StepSums u = statistics(waterline_ux), f = statistics(load_.bin_means(0));
    if (!(u.mean() > 0.0) || !(f.mean() > 0.0) || !(f.standard_deviation() > 0.0))
      return {{"note", "the load or the waterline's mean displacement is not positive: no quasi-static stiffness"}};
    const double k = f.mean() / u.mean();
    return {{"quasi_static_stiffness_N_per_m", k},
            {"response", u.standard_deviation() * k / f.standard_deviation()},
            {"definition", "std(u_x) / (std(F_x) / k), k = mean(F_x) / mean(u_x), over the bins' means"}};
  }

  void
  ResponseAnalysis::finish(ordered_json &summary)
  {
    ordered_json &r = summary["analysis"]["response"];
    const std::vector<dem::Vec3> &vertices = structure_.surface_vertices();
    r["probes_m"] = {{"waterline", {vertices[probes_.at_waterline].x(), vertices[probes_.at_waterline].y(),
                                    vertices[probes_.at_waterline].z()}},
                     {"top", {vertices[probes_.at_top].x(), vertices[probes_.at_top].y(), vertices[probes_.at_top].z()}}};
    const std::vector<double> frequencies = structure_.natural_frequencies();
    r["natural_frequency_Hz"]              = frequencies.empty() ? ordered_json() : ordered_json(frequencies.front());
    if (bins_.size() < 2)
      {
        r["note"] = "the run ended before the analysis window opened";
        return;
      }
    std::vector<std::vector<double>> series;
    std::array<analysis::SeriesStatistics, 3> statistics;
    const int batches = load_.parameters().batches;
    for (int k = 0; k < 3; ++k)
      {
        series.push_back(bin_means(k));
        std::vector<analysis::StepSums> component;
        for (const ResponseSums &b : bins_)
          component.push_back(b[k]);
        statistics[k]         = analysis::batch_statistics(component, batches);
        r[response_names[k]]  = to_json(statistics[k]);
      }
    r["spectra"]               = spectra(series);
    r["dynamic_amplification"] = amplification(series[0]);
    if (frequencies.empty())
      return;
    // one segment over the whole window: the finest resolution, which f1 / 10 needs
    const analysis::LockInIndicator lock_in = analysis::lock_in_indicator(
      load_.bin_means(0), series[1], 1.0 / load_.parameters().bin_interval, series[1].size(), frequencies.front(),
      drift_speed_);
    r["lock_in"] = lock_in.resolution > 0.0 ? to_json(lock_in)
                                            : ordered_json{{"note", "the window is too short for a spectrum"}};
  }
} // namespace floe::cases
