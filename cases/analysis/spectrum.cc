#include "cases/analysis/spectrum.h"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <memory>

namespace floe::cases::analysis
{
  namespace
  {
    /// One real-to-complex transform of n samples, with its buffers (FFTW's own allocation).
    class RealTransform
    {
    public:
      explicit RealTransform(const std::size_t n)
        : in_(fftw_alloc_real(n), fftw_free)
        , out_(fftw_alloc_complex(n / 2 + 1), fftw_free)
        , plan_(fftw_plan_dft_r2c_1d(static_cast<int>(n), in_.get(), out_.get(), FFTW_ESTIMATE), fftw_destroy_plan)
      {}
      double *input() { return in_.get(); }
      /// |X_k|^2 of the transform of input(), k = 0 .. n/2.
      double
      power(const std::size_t k) const
      {
        return out_.get()[k][0] * out_.get()[k][0] + out_.get()[k][1] * out_.get()[k][1];
      }
      void execute() { fftw_execute(plan_.get()); }

    private:
      std::unique_ptr<double, decltype(&fftw_free)>                in_;
      std::unique_ptr<fftw_complex, decltype(&fftw_free)>          out_;
      std::unique_ptr<fftw_plan_s, decltype(&fftw_destroy_plan)>   plan_;
    };
  } // namespace

  PowerSpectrum
  welch_spectrum(const std::vector<double> &signal, const double sample_rate, const std::size_t segment_length)
  {
    PowerSpectrum     spectrum;
    const std::size_t n = segment_length;
    if (n < 4 || n > signal.size() || !(sample_rate > 0.0))
      return spectrum;

    std::vector<double> window(n);
    double              window_power = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      {
        window[i] = 0.5 - 0.5 * std::cos(2.0 * M_PI * i / n); // periodic Hann
        window_power += window[i] * window[i];
      }

    RealTransform     transform(n);
    const std::size_t n_bins = n / 2 + 1, hop = n / 2;
    spectrum.density.assign(n_bins, 0.0);
    for (std::size_t begin = 0; begin + n <= signal.size(); begin += hop, ++spectrum.n_segments)
      {
        double mean = 0.0;
        for (std::size_t i = 0; i < n; ++i)
          mean += signal[begin + i] / n;
        for (std::size_t i = 0; i < n; ++i)
          transform.input()[i] = (signal[begin + i] - mean) * window[i];
        transform.execute();
        for (std::size_t k = 0; k < n_bins; ++k)
          spectrum.density[k] += transform.power(k);
      }

    spectrum.resolution = sample_rate / n;
    for (std::size_t k = 0; k < n_bins; ++k)
      {
        // one-sided: every bin but 0 and the Nyquist bin (n even) holds its negative twin too
        const double side = (k == 0 || (n % 2 == 0 && k == n / 2)) ? 1.0 : 2.0;
        spectrum.density[k] *= side / (sample_rate * window_power * spectrum.n_segments);
        spectrum.frequency.push_back(k * spectrum.resolution);
      }
    return spectrum;
  }

  double
  dominant_frequency(const PowerSpectrum &spectrum)
  {
    const std::vector<double> &p = spectrum.density;
    if (p.size() < 4)
      return 0.0;
    std::size_t peak = 2;
    for (std::size_t k = 2; k < p.size(); ++k)
      if (p[k] > p[peak])
        peak = k;
    // refined only at a local maximum, where the parabola's vertex lies within half a bin
    double shift = 0.0;
    if (peak + 1 < p.size() && p[peak - 1] <= p[peak] && p[peak + 1] <= p[peak])
      {
        const double curvature = p[peak - 1] - 2.0 * p[peak] + p[peak + 1];
        if (curvature < 0.0)
          shift = 0.5 * (p[peak - 1] - p[peak + 1]) / curvature;
      }
    return (peak + shift) * spectrum.resolution;
  }
} // namespace floe::cases::analysis
