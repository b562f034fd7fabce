#include "cases/analysis/lock_in.h"

#include <algorithm>
#include <cmath>

namespace floe::cases::analysis
{
  namespace
  {
    constexpr double band_fraction          = 0.1; ///< of f1: the band's half width at fine resolution
    constexpr double locked_response_share  = 0.5; ///< of the response's variance at f1
  } // namespace

  double
  band_share(const PowerSpectrum &spectrum, const double centre, const double half_width)
  {
    double in_band = 0.0, all = 0.0;
    for (std::size_t k = 1; k < spectrum.density.size(); ++k)
      {
        all += spectrum.density[k];
        if (std::abs(spectrum.frequency[k] - centre) <= half_width)
          in_band += spectrum.density[k];
      }
    return all > 0.0 ? in_band / all : 0.0;
  }

  LockInIndicator
  lock_in_indicator(std::vector<double> load, std::vector<double> velocity, const double sample_rate,
                    const std::size_t segment_length, const double natural_frequency, const double drift_speed)
  {
    const std::size_t n = std::min(load.size(), velocity.size());
    load.resize(n), velocity.resize(n);
    const PowerSpectrum load_spectrum     = welch_spectrum(load, sample_rate, segment_length);
    const PowerSpectrum response_spectrum = welch_spectrum(velocity, sample_rate, segment_length);
    LockInIndicator     r;
    if (load_spectrum.frequency.empty())
      return r;
    r.natural_frequency  = natural_frequency;
    r.resolution         = load_spectrum.resolution;
    r.band_half_width    = std::max(band_fraction * natural_frequency, r.resolution);
    r.load_frequency     = dominant_frequency(load_spectrum);
    r.response_frequency = dominant_frequency(response_spectrum);
    r.load_share         = band_share(load_spectrum, natural_frequency, r.band_half_width);
    r.response_share     = band_share(response_spectrum, natural_frequency, r.band_half_width);
    for (const double v : velocity)
      r.peak_velocity = std::max(r.peak_velocity, std::abs(v));
    r.peak_velocity_over_drift = drift_speed > 0.0 ? r.peak_velocity / drift_speed : 0.0;
    r.resolved = r.resolution <= band_fraction * natural_frequency;
    r.captured = std::abs(r.load_frequency - natural_frequency) <= r.band_half_width;
    r.locked   = r.captured && r.response_share >= locked_response_share;
    return r;
  }
} // namespace floe::cases::analysis
