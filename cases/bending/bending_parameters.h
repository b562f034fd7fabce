#pragma once
// The parameters of a four-point bending scene (`scene = four-point bending`, cases.md section
// 1), by section: the beam (section "Beam": its HCP lattice, material, contact and bonds), the
// loading (section "Loading": supports, pins and how they move) and the run (section "Run").
// The defaults are the study's Baltic beam. read() declares exactly these entries, so a scene
// file that names anything else is refused; only this unit's .cc speaks to ParameterHandler.
#include "dem/bond/parallel_bond.h"
#include "dem/contact/contact_law.h"
#include "dem/material.h"

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace floe::cases::bending
{
  /// The beam: HCP layers of bonded spheres, built as dem::HcpBeamParameters does (SI units).
  struct BeamParameters
  {
    double       length            = 4.0;   ///< extent of the particle centres along x [m]
    double       width             = 0.5;   ///< extent of the particle centres along y [m]
    double       particle_diameter = 0.152; ///< d [m]
    unsigned int n_layers          = 3;     ///< HCP layers along z [-]
    dem::Material              material{"ice", 4.15e9, 0.3, 900.0};
    dem::InteractionProperties interaction; ///< ice on ice and on the rollers: e, mu, mu_r
    dem::ContactLaw            contact_law;
    /// E and nu are the material's; sigma_max = tau_max = 0.375 MPa, the study's Baltic beam
    dem::ParallelBondParameters bonds{4.15e9, 0.3, 1.0, 0.375e6, 0.375e6};
  };

  /// The two supports under the beam's ends and the two pins on its top, rigid steel cylinders
  /// across the beam (along y); the pins move down at a constant speed (SI units).
  struct LoadingParameters
  {
    double span                 = 4.0;    ///< L, support axis to support axis [m]
    double pin_spacing          = 1.0;    ///< L_i, pin axis to pin axis, centred [m]
    double roller_radius        = 0.05;   ///< of the supports and the pins [m]
    double pin_speed            = 5.0e-4; ///< downwards [m/s]
    double max_pin_displacement = 4.0e-3; ///< the run ends when the pins have gone this far [m]
  };

  /// How the test runs (SI units).
  struct TestRunParameters
  {
    double time_step       = 0.0; ///< [s]; 0 picks the recommended step
    /// Cundall's local damping alpha [-] (dem::SystemParameters). None by default: the test is
    /// quasi-static without it, and the cone runs that its bond strength is for have none
    double local_damping   = 0.0;
    double sample_interval = 0.0; ///< between rows of bending.csv [s]; 0: 1/2000 of the loading time
    /// After a bond broke, the run ends when the flexural stress falls below this fraction of
    /// its peak [-]: the beam has failed
    double stop_fraction   = 0.5;

    /// sample_interval, or the default for @p loading.
    double interval(const LoadingParameters &loading) const;
  };

  struct BendingParameters
  {
    BeamParameters    beam;
    LoadingParameters loading;
    TestRunParameters run;

    /// Declares the scene kind and every entry of a four-point bending scene in @p prm.
    static void declare(dealii::ParameterHandler &prm);

    /// Declares the scene kind and every entry in @p prm, reads @p file (none when empty), then
    /// the "section/key=value" @p overrides. Throws dem::InputError naming the parameter (as in
    /// the scene file: "Loading/span") with its value and valid range.
    static BendingParameters read(const std::string &file, const std::vector<std::string> &overrides,
                                  dealii::ParameterHandler &prm);

    /// The checks that relate parameters to each other (a span within the beam, pins within the
    /// span, ...); read() calls it. Throws dem::InputError as read() does.
    void check() const;
  };
} // namespace floe::cases::bending
