#include "cases/parameters/analysis_parameters.h"

#include "cases/parameters/entries.h"
#include "dem/input_error.h"

#include <cstdlib>

namespace floe::cases
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  namespace
  {
    /// "auto" as a negative number; else the value, which must be >= 0.
    double
    auto_or_time(dealii::ParameterHandler &prm, const std::string &key)
    {
      const std::string text = prm.get(key);
      if (text == "auto")
        return -1.0;
      char        *end   = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0')
        throw dem::InputError("'Analysis/" + key + "' = '" + text + "' is neither 'auto' nor a time in s");
      dem::require_non_negative("Analysis/" + key, value, "s");
      return value;
    }
  } // namespace

  void
  AnalysisParameters::declare(dealii::ParameterHandler &prm)
  {
    const AnalysisParameters d;
    prm.enter_subsection("Analysis");
    prm.declare_entry("start time", "auto", Anything(),
                      "start of the statistics' window [s], or auto: the first contact plus the settling time");
    prm.declare_entry("settling time", "auto", Anything(),
                      "after the first contact [s], or auto: the cone's submerged face length over the drift speed");
    prm.declare_entry("bin interval", default_text(d.bin_interval), Double(0),
                      "the load series' sample interval for the spectra and batches [s] (the mean of each "
                      "interval's steps)");
    prm.declare_entry("batches", std::to_string(d.batches), Integer(2, 1000), "batch means: number of batches");
    prm.declare_entry("spectral segments", std::to_string(d.segments), Integer(1, 1000),
                      "Welch: the segment is the window over this (2n-1 segments overlapping by half)");
    prm.declare_entry("peak prominence", default_text(d.peak_prominence), Double(0),
                      "a breaking event is a peak of Fx standing out by this many standard deviations of Fx");
    prm.declare_entry("depth bin height", default_text(d.depth_bin_height), Double(0), "depth profile [m]");
    prm.declare_entry("sector width", default_text(d.sector_width), Double(0, 360), "polar profile [degrees]");
    prm.leave_subsection();
  }

  void
  AnalysisParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Analysis");
    start_time       = auto_or_time(prm, "start time");
    settling_time    = auto_or_time(prm, "settling time");
    bin_interval     = prm.get_double("bin interval");
    batches          = prm.get_integer("batches");
    segments         = prm.get_integer("spectral segments");
    peak_prominence  = prm.get_double("peak prominence");
    depth_bin_height = prm.get_double("depth bin height");
    sector_width     = prm.get_double("sector width");
    prm.leave_subsection();
    dem::require_positive("Analysis/bin interval", bin_interval, "s");
    dem::require_positive("Analysis/depth bin height", depth_bin_height, "m");
    dem::require_positive("Analysis/sector width", sector_width, "degrees");
  }
} // namespace floe::cases
