#pragma once
// The four-point bending test's formulas (cases.md section 1, oracles.md "Bending of a beam")
// and what a run's curve gives through them: the flexural stress of a pin load, the peak
// flexural strength, and the apparent modulus of two points on the curve's linear part. Plain
// functions of numbers, no DEM: the tests check them on closed-form curves.
#include <cstddef>
#include <vector>

namespace floe::cases::bending
{
  /// The test's geometry as the formulas see it (SI units).
  struct FourPointGeometry
  {
    double span;        ///< L, between the supports [m]
    double pin_spacing; ///< L_i, between the two loading pins [m]
    double width;       ///< b [m]
    double height;      ///< h [m]

    /// c = (L - L_i) / 2, a support to its nearer pin [m].
    double shear_span() const { return 0.5 * (span - pin_spacing); }
  };

  /// sigma_f = 3 F (L - L_i) / (2 b h^2) [Pa] under the total pin force @p total_pin_force [N].
  double flexural_stress(const FourPointGeometry &g, double total_pin_force);

  /// The Euler–Bernoulli mid-span deflection under the total pin force P [N] of a beam of
  /// modulus @p youngs_modulus [Pa]: (P/2) c (3 L^2 - 4 c^2) / (24 E I), I = b h^3 / 12 [m].
  double elastic_midspan_deflection(const FourPointGeometry &g, double youngs_modulus, double total_pin_force);

  /// E = (3 L^2 - 4 c^2) / (12 h) (sigma_B - sigma_A) / (delta_B - delta_A) [Pa], from two
  /// points (deflection [m], flexural stress [Pa]) of the curve.
  double apparent_modulus(const FourPointGeometry &g, double deflection_a, double stress_a, double deflection_b,
                          double stress_b);

  /// One row of a run's curve.
  struct BendingSample
  {
    double      time;               ///< t [s]
    double      pin_displacement;   ///< how far the pins have moved down [m]
    double      midspan_deflection; ///< of the beam at mid-span, relative to the supports, down > 0 [m]
    double      pin_force;          ///< total on both pins, the beam pushing them up > 0 [N]
    double      flexural_stress;    ///< flexural_stress() of pin_force [Pa]
    std::size_t broken_bonds;
  };

  /// The highest flexural stress of a curve's quasi-static part, where it is.
  struct BendingPeak
  {
    std::size_t index = 0;   ///< of the sample
    double      stress = 0;  ///< the peak flexural strength sigma_f [Pa]
    double      time = 0;    ///< [s]
    double      deflection = 0; ///< mid-span [m]
  };

  /// The peak flexural strength: the highest stress the curve reaches no faster than twice the
  /// beam's elastic loading rate. That rate is the largest secant flexural stress / pin
  /// displacement before the first bond breaks; a new highest stress reached faster than twice it
  /// from the one before is the dynamics of breaking, not strength (a rebound overshooting after
  /// a bond breaks, or the broken beam's pieces jamming against the pins in the sample of its
  /// collapse, which reached 1.7 times the quasi-static peak in a three-layer beam), and is
  /// passed over. A curve without pin displacement has no rate: its highest stress.
  BendingPeak find_peak(const std::vector<BendingSample> &curve);

  /// How much faster than the beam's elastic loading rate a new highest stress may be reached.
  constexpr double quasi_static_rise_factor = 2.0;

  /// The highest flexural stress before the first bond broke: the beam's first crack. A beam
  /// of few layers may carry more after it (the peak), the broken bonds' pairs still pressing.
  BendingPeak find_first_break(const std::vector<BendingSample> &curve);

  /// The apparent modulus from the two points of the rising curve where the flexural stress
  /// first reaches fraction_a and fraction_b of the peak (deflections interpolated linearly
  /// between samples).
  struct ModulusFit
  {
    double fraction_a, fraction_b;     ///< of the peak [-]
    double deflection_a, deflection_b; ///< [m]
    double stress_a, stress_b;         ///< [Pa]
    double modulus;                    ///< [Pa]; NaN when the curve has no peak above zero
  };

  /// The two points of the apparent modulus, as fractions of the peak [-]: past the seating of
  /// the rollers at the start, and below where the first bonds break before the peak.
  constexpr double modulus_fraction_a = 0.2;
  constexpr double modulus_fraction_b = 0.5;

  ModulusFit two_point_modulus(const std::vector<BendingSample> &curve, const FourPointGeometry &g,
                               double fraction_a, double fraction_b);
} // namespace floe::cases::bending
