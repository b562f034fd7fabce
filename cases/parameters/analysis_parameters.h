#pragma once
// The analysis of the ice load (section "Analysis"): the window its statistics cover, how the
// series is binned for the spectra and the uncertainties, how breaking events are told from
// noise, and the bins of the load profiles. cases/monitors/load_analysis.h says what each means.
#include <deal.II/base/parameter_handler.h>

namespace floe::cases
{
  struct AnalysisParameters
  {
    /// The start of the window [s]; below 0 ("auto"): the first contact plus the settling time.
    double start_time      = -1.0;
    /// After the first contact [s]; below 0 ("auto"): the time the ice needs to advance the
    /// length of the cone's submerged face at the drift speed (see load_analysis.h).
    double settling_time   = -1.0;
    double bin_interval    = 1.0e-3; ///< the series' sample interval for spectra and batches [s]
    int    batches         = 8;      ///< for the batch-means uncertainties [-]
    int    segments        = 4;      ///< Welch: segment length = window / this [-]
    double peak_prominence = 1.0;    ///< a breaking event stands out by this many std of Fx [-]
    double depth_bin_height = 5.0e-3; ///< depth profile [m]
    double sector_width     = 10.0;   ///< polar profile [degrees]

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };
} // namespace floe::cases
