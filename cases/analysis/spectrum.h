#pragma once
// The power spectral density of a load series by Welch's method, and its dominant frequency: the
// series is cut into segments of equal length overlapping by half, each detrended by its mean,
// tapered by a Hann window and transformed (FFTW3); the periodograms are averaged. Averaging
// trades resolution (1 / segment duration) for a less noisy estimate; with K segment lengths in
// the series there are 2K - 1 segments. The density is one-sided, in units^2 / Hz, normalised
// so that its integral over frequency is the series' variance (as scipy.signal.welch's
// "density" scaling).
#include <cstddef>
#include <vector>

namespace floe::cases::analysis
{
  struct PowerSpectrum
  {
    std::vector<double> frequency; ///< [Hz], 0 to the Nyquist frequency in steps of resolution
    std::vector<double> density;   ///< [unit^2 / Hz]
    double              resolution = 0.0; ///< the frequency step, 1 / segment duration [Hz]
    std::size_t         n_segments = 0;
  };

  /// Welch's estimate of @p signal sampled at @p sample_rate [Hz] with segments of
  /// @p segment_length samples (at least 4, at most the signal's length; otherwise the spectrum
  /// is empty).
  PowerSpectrum welch_spectrum(const std::vector<double> &signal, double sample_rate, std::size_t segment_length);

  /// The frequency [Hz] of the highest density above the lowest non-zero frequency bin (0 and
  /// the first bin hold the mean and the trend that detrending leaves), refined by a parabola
  /// through the peak and its neighbours; 0 for a spectrum too short to have one.
  double dominant_frequency(const PowerSpectrum &spectrum);
} // namespace floe::cases::analysis
