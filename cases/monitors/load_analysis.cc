#include "cases/monitors/load_analysis.h"

#include "cases/analysis/spectrum.h"
#include "dem/output/vtk_writer.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace floe::cases
{
  using nlohmann::ordered_json;
  using analysis::Estimate;

  namespace
  {
    const char *const component_names[] = {"Fx", "Fy", "Fz"};

    /// ISO 19906's ratio of horizontal to vertical load on a cone of @p angle_degrees from the
    /// horizontal with ice friction @p mu: xi = tan(a + atan mu).
    double
    iso_ratio(const double angle_degrees, const double mu)
    {
      return std::tan(angle_degrees * M_PI / 180.0 + std::atan(mu));
    }

    /// @p a / @p b with the uncertainty of independent errors.
    Estimate
    ratio(const Estimate &a, const Estimate &b)
    {
      const double r = a.value / b.value;
      return {r, std::abs(r) * std::hypot(a.uncertainty / a.value, b.uncertainty / b.value)};
    }
  } // namespace

  ordered_json
  to_json(const Estimate &e)
  {
    return {{"value", e.value}, {"uncertainty", e.uncertainty}};
  }

  ordered_json
  to_json(const analysis::SeriesStatistics &s)
  {
    return {{"max", to_json(s.max)},   {"min", to_json(s.min)},         {"mean", to_json(s.mean)},
            {"std", to_json(s.standard_deviation)}, {"steps", s.n_steps}, {"batches", s.n_batches}};
  }

  void
  write_csv(const std::filesystem::path &path, const std::string &header,
            const std::vector<std::vector<double>> &columns)
  {
    std::ofstream out(path);
    out << header << '\n' << std::setprecision(10);
    const std::size_t n = columns.empty() ? 0 : columns.front().size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t c = 0; c < columns.size(); ++c)
        out << columns[c][i] << (c + 1 < columns.size() ? ',' : '\n');
    if (!out.flush())
      throw std::runtime_error("cannot write '" + path.string() + "'");
  }

  double
  settling_time(const AnalysisParameters &parameters, const structure::ConeGeometry &cone,
                const dem::DriftSchedule &drift, const double contact)
  {
    if (parameters.settling_time >= 0.0)
      return parameters.settling_time;
    if (drift.speed <= 0.0)
      return 0.0;
    const double face = cone.neck_depth / std::sin(cone.cone_angle_degrees * M_PI / 180.0);
    return drift.time_to_drift(drift.drift_at(contact) + face) - contact;
  }

  LoadAnalysis::LoadAnalysis(const Simulation &simulation, const AnalysisParameters &parameters,
                             const structure::ConeGeometry &cone, const dem::DriftSchedule &drift, const double friction,
                             std::filesystem::path folder)
    : simulation_(simulation)
    , parameters_(parameters)
    , cone_(cone)
    , drift_(drift)
    , friction_(friction)
    , folder_(std::move(folder))
    , rest_vertices_(simulation.wall().vertices())
    , profiles_(rest_vertices_, simulation.wall().triangles(),
                dem::Vec3(cone.centre.x(), cone.centre.y(), 0.0), parameters.depth_bin_height,
                parameters.sector_width)
    , start_(parameters.start_time)
  {}

  void
  LoadAnalysis::sample()
  {
    const dem::TriangleMeshWall &wall = simulation_.wall();
    const double                 t    = simulation_.system->time();
    if (first_contact_ < 0.0 && wall.n_contacts() > 0)
      {
        first_contact_ = t;
        if (start_ < 0.0)
          start_ = t + settling_time(parameters_, cone_, drift_, t);
      }
    const std::optional<std::size_t> in = bin_of(t);
    if (!in)
      return;
    const std::size_t bin = *in;
    if (bin >= bins_.size())
      bins_.resize(bin + 1);
    const dem::Vec3 f = wall.total_force();
    for (int k = 0; k < 3; ++k)
      bins_[bin][k].add(f[k]);
    profiles_.add_step(wall.triangle_forces(), wall.loaded_triangles());
  }

  std::optional<std::size_t>
  LoadAnalysis::bin_of(const double t) const
  {
    if (start_ < 0.0 || t < start_ - 1e-12)
      return std::nullopt;
    return static_cast<std::size_t>(std::max(0.0, (t - start_) / parameters_.bin_interval));
  }

  void
  LoadAnalysis::archive_state(dem::StateArchive &archive)
  {
    archive(first_contact_), archive(start_), archive(bins_);
    profiles_.archive_state(archive);
  }

  std::vector<double>
  LoadAnalysis::bin_means(const int k) const
  {
    // the last bin is complete only when the run ended on its boundary: leave it out
    std::vector<double> means;
    for (std::size_t i = 0; i + 1 < bins_.size(); ++i)
      means.push_back(bins_[i][k].mean());
    return means;
  }

  ordered_json
  LoadAnalysis::window() const
  {
    const bool   contact  = first_contact_ >= 0.0;
    const double settling = settling_time(parameters_, cone_, drift_, contact ? first_contact_ : drift_.ramp_time);
    return {{"drift_speed_m_per_s", drift_.speed},
            {"drift_ramp_s", drift_.ramp_time},
            {"first_contact_s", contact ? ordered_json(first_contact_) : ordered_json()},
            {"settling_s", settling},
            {"start_s", start_ >= 0.0 ? ordered_json(start_) : ordered_json()},
            {"end_s", simulation_.system->time()},
            {"bin_interval_s", parameters_.bin_interval},
            {"bins", bins_.size()}};
  }

  ordered_json
  LoadAnalysis::spectra()
  {
    const double                     rate = 1.0 / parameters_.bin_interval;
    std::vector<std::vector<double>> columns;
    ordered_json                     j;
    for (int k = 0; k < 3; ++k)
      {
        const std::vector<double>       series = bin_means(k);
        const analysis::PowerSpectrum s = analysis::welch_spectrum(series, rate, series.size() / parameters_.segments);
        if (s.frequency.empty())
          return {{"note", "the window is too short for a spectrum"}};
        if (columns.empty())
          columns.push_back(s.frequency);
        columns.push_back(s.density);
        j[component_names[k]] = {{"dominant_frequency_Hz", analysis::dominant_frequency(s)}};
        if (k == 2)
          j["resolution_Hz"] = s.resolution, j["segments"] = s.n_segments;
      }
    write_csv(folder_ / "spectrum.csv", "f_Hz,Fx_N2_per_Hz,Fy_N2_per_Hz,Fz_N2_per_Hz", columns);
    j["file"] = "spectrum.csv";
    return j;
  }

  ordered_json
  LoadAnalysis::breaking_events(const double fx_standard_deviation)
  {
    const std::vector<double> fx = bin_means(0);
    std::vector<double>       times;
    for (std::size_t i = 0; i < fx.size(); ++i)
      times.push_back(start_ + (i + 0.5) * parameters_.bin_interval);
    const double                   prominence = parameters_.peak_prominence * fx_standard_deviation;
    events_                                   = analysis::find_breaking_events(times, fx, prominence);
    const analysis::BreakingEvents &events    = events_;
    const std::vector<double>       fz        = bin_means(2);
    std::vector<double>             fz_at_events;
    for (const std::size_t i : events.indices)
      fz_at_events.push_back(fz[i]);
    write_csv(folder_ / "breaking_events.csv", "t_s,Fx_N,Fz_N", {events.times, events.loads, fz_at_events});
    ordered_json j = {{"file", "breaking_events.csv"}, {"prominence_N", prominence}, {"count", events.times.size()}};
    if (events.times.size() < 2)
      return j;
    const Estimate &p        = events.period;
    j["mean_period_s"]       = to_json(p);
    j["frequency_Hz"]        = to_json(Estimate{1.0 / p.value, p.uncertainty / (p.value * p.value)});
    return j;
  }

  ordered_json
  LoadAnalysis::horizontal_to_vertical(const analysis::SeriesStatistics &fx,
                                       const analysis::SeriesStatistics &fz) const
  {
    // the slope of Fx against Fz through the origin, over the bins; and Fx / Fz at the peaks
    const std::vector<double> x = bin_means(0), z = bin_means(2);
    double                    xz = 0.0, zz = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      xz += x[i] * z[i], zz += z[i] * z[i];
    std::vector<double> at_peaks;
    for (const std::size_t i : events_.indices)
      if (z[i] > 0.0)
        at_peaks.push_back(x[i] / z[i]);
    return {{"of_means", to_json(ratio(fx.mean, fz.mean))},
            {"of_maxima", to_json(ratio(fx.max, fz.max))},
            {"slope", zz > 0.0 ? ordered_json(xz / zz) : ordered_json()},
            {"at_breaking_events", at_peaks.empty() ? ordered_json() : to_json(analysis::mean_and_error(at_peaks))},
            {"iso_19906_mu_0.1", iso_ratio(cone_.cone_angle_degrees, 0.1)},
            {"iso_19906_scene_mu", iso_ratio(cone_.cone_angle_degrees, friction_)},
            {"scene_mu", friction_}};
  }

  ordered_json
  LoadAnalysis::profiles() const
  {
    const double n = std::max<double>(1.0, profiles_.n_steps());
    const auto   write = [&](const char *file, const char *coordinate, const analysis::Bins &bins,
                           const analysis::ProfileSums &sums) {
      std::vector<std::vector<double>> c(6);
      for (int k = 0; k < bins.n; ++k)
        {
          c[0].push_back(bins.centre(k));
          for (int d = 0; d < 3; ++d)
            c[1 + d].push_back(sums.force_sum[k][d] / n);
          c[4].push_back(sums.magnitude_sum[k] / n);
          c[5].push_back(sums.magnitude_max[k]);
        }
      write_csv(folder_ / file, std::string(coordinate) + ",Fx_mean_N,Fy_mean_N,Fz_mean_N,F_mean_N,F_max_N", c);
    };
    write("profile_depth.csv", "z_m", profiles_.depth_bins(), profiles_.depth());
    write("profile_polar.csv", "angle_deg", profiles_.polar_bins(), profiles_.polar());

    std::vector<double> mean_pressure;
    for (const double p : profiles_.pressure_sum())
      mean_pressure.push_back(p / n);
    const dem::TriangleMeshWall &wall = simulation_.wall();
    dem::write_mesh_fields(folder_ / "pressure_map.vtp", rest_vertices_, wall.triangles(),
                           {{{"pressure_mean_Pa", mean_pressure}, {"pressure_max_Pa", profiles_.pressure_max()}}, {}});
    return {{"depth", "profile_depth.csv"},
            {"polar", "profile_polar.csv"},
            {"pressure_map", "pressure_map.vtp"},
            {"steps", profiles_.n_steps()},
            {"depth_bin_height_m", parameters_.depth_bin_height},
            {"sector_width_deg", parameters_.sector_width},
            {"axis_m", {cone_.centre.x(), cone_.centre.y()}},
            {"waterline_diameter_m", cone_.waterline_diameter},
            {"neck_depth_m", cone_.neck_depth},
            {"cone_angle_deg", cone_.cone_angle_degrees}};
  }

  void
  LoadAnalysis::finish(ordered_json &summary)
  {
    ordered_json &a = summary["analysis"];
    a["window"]     = window();
    if (bins_.empty())
      {
        a["note"]          = "the run ended before the analysis window opened";
        summary["forces"]  = nullptr;
        return;
      }
    std::array<analysis::SeriesStatistics, 3> statistics;
    for (int k = 0; k < 3; ++k)
      {
        std::vector<analysis::StepSums> component;
        for (const ComponentSums &b : bins_)
          component.push_back(b[k]);
        statistics[k]                       = analysis::batch_statistics(component, parameters_.batches);
        summary["forces"][component_names[k]] = to_json(statistics[k]);
      }
    a["spectra"]                = spectra();
    a["breaking_events"]        = breaking_events(statistics[0].standard_deviation.value);
    a["horizontal_to_vertical"] = horizontal_to_vertical(statistics[0], statistics[2]);
    a["profiles"]               = profiles();
  }
} // namespace floe::cases
