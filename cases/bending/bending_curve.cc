#include "cases/bending/bending_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floe::cases::bending
{
  namespace
  {
    /// The mid-span deflection [m] where the rising curve first reaches @p stress [Pa], the
    /// deflection interpolated linearly between the two samples around it.
    double
    deflection_at(const std::vector<BendingSample> &curve, const std::size_t peak, const double stress)
    {
      for (std::size_t k = 1; k <= peak; ++k)
        if (curve[k].flexural_stress >= stress)
          {
            const BendingSample &a = curve[k - 1], &b = curve[k];
            const double         w = (stress - a.flexural_stress) / (b.flexural_stress - a.flexural_stress);
            return a.midspan_deflection + w * (b.midspan_deflection - a.midspan_deflection);
          }
      return curve[peak].midspan_deflection;
    }

    /// The largest secant flexural stress / pin displacement [Pa/m] of the samples before the
    /// first broken bond: the beam's elastic loading rate; 0 when no sample has moved the pins.
    double
    elastic_loading_rate(const std::vector<BendingSample> &curve)
    {
      double rate = 0.0;
      for (const BendingSample &s : curve)
        {
          if (s.broken_bonds > 0)
            break;
          if (s.pin_displacement > 0.0)
            rate = std::max(rate, s.flexural_stress / s.pin_displacement);
        }
      return rate;
    }
  } // namespace

  double
  flexural_stress(const FourPointGeometry &g, const double total_pin_force)
  {
    return 3.0 * total_pin_force * (g.span - g.pin_spacing) / (2.0 * g.width * g.height * g.height);
  }

  double
  elastic_midspan_deflection(const FourPointGeometry &g, const double youngs_modulus, const double total_pin_force)
  {
    const double c       = g.shear_span();
    const double inertia = g.width * g.height * g.height * g.height / 12.0;
    return 0.5 * total_pin_force * c * (3.0 * g.span * g.span - 4.0 * c * c) / (24.0 * youngs_modulus * inertia);
  }

  double
  apparent_modulus(const FourPointGeometry &g, const double deflection_a, const double stress_a,
                   const double deflection_b, const double stress_b)
  {
    const double c = g.shear_span();
    return (3.0 * g.span * g.span - 4.0 * c * c) / (12.0 * g.height) * (stress_b - stress_a) /
           (deflection_b - deflection_a);
  }

  BendingPeak
  find_peak(const std::vector<BendingSample> &curve)
  {
    const double rate = elastic_loading_rate(curve);
    BendingPeak  peak;
    for (std::size_t k = 0; k < curve.size(); ++k)
      {
        const BendingSample &s = curve[k];
        if (!(s.flexural_stress > peak.stress))
          continue;
        const double pin_travel = k > 0 ? s.pin_displacement - curve[k - 1].pin_displacement : 0.0;
        const bool   jolt = rate > 0.0 && peak.stress > 0.0 &&
                          s.flexural_stress - peak.stress > quasi_static_rise_factor * rate * pin_travel;
        if (!jolt)
          peak = {k, s.flexural_stress, s.time, s.midspan_deflection};
      }
    return peak;
  }

  BendingPeak
  find_first_break(const std::vector<BendingSample> &curve)
  {
    const auto first_broken = std::find_if(curve.begin(), curve.end(),
                                           [](const BendingSample &s) { return s.broken_bonds > 0; });
    return find_peak(std::vector<BendingSample>(curve.begin(), first_broken));
  }

  ModulusFit
  two_point_modulus(const std::vector<BendingSample> &curve, const FourPointGeometry &g, const double fraction_a,
                    const double fraction_b)
  {
    const BendingPeak peak = find_peak(curve);
    ModulusFit        fit{fraction_a, fraction_b, 0.0, 0.0, fraction_a * peak.stress, fraction_b * peak.stress,
                   std::numeric_limits<double>::quiet_NaN()};
    if (!(peak.stress > 0.0))
      return fit;
    fit.deflection_a = deflection_at(curve, peak.index, fit.stress_a);
    fit.deflection_b = deflection_at(curve, peak.index, fit.stress_b);
    fit.modulus      = apparent_modulus(g, fit.deflection_a, fit.stress_a, fit.deflection_b, fit.stress_b);
    return fit;
  }
} // namespace floe::cases::bending
