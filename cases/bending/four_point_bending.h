#pragma once
// The four-point bending test of cases.md section 1 as a DEM scene: an HCP beam of bonded
// spheres on two supports, bent by two pins that move down at a constant slow speed, its curve
// (pin force and mid-span deflection against time) sampled into BendingSamples. It is
// quasi-static because the pins move slowly against the beam's first bending period (the scenes
// take about 60 periods to the peak; halving the speed changes the peak by less than 0.01 %).
// Cundall's local damping (Run/local damping) is off by default: the cone runs whose bond
// strength the test calibrates have none, and with it (0.7) the beam carries more after its first
// broken bonds, the damping taking up the energy that each break releases. Gravity is off: the study's test is in situ, on a beam floating in the sheet, whose
// weight the water carries and not the supports, and the flexural formula counts the pin load
// alone; so there is no water either. Supports and pins are steel cylinders (dem::CylinderWall)
// across the beam, the supports touching its bottom under the end columns, the pins its top.
// It runs and measures; writing the outputs is the caller's (bending_command.h).
#include "cases/bending/bending_curve.h"
#include "cases/bending/bending_parameters.h"
#include "dem/system.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace floe::cases::bending
{
  class FourPointBending
  {
  public:
    /// Builds the beam, its bonds and the four rollers, and initializes the DEM (the time step
    /// checked). Throws dem::InputError for a scene that cannot run.
    explicit FourPointBending(const BendingParameters &parameters);

    const dem::System       &system() const { return *system_; }
    /// L and L_i from the loading; b the width of sheet the beam's rows stand for (rows x d
    /// sqrt(3)/2, as a strip of the cone scenes' sheet), h = d (1 + (layers - 1) sqrt(2/3)).
    const FourPointGeometry &geometry() const { return geometry_; }

    /// Steps until the pins reach their maximum displacement or the beam has failed (a bond
    /// broken and the stress below stop fraction of its peak). Every sample interval (the first
    /// at t = 0) it samples the curve, hands the sample to @p on_sample (when given) and keeps
    /// it; returns the samples.
    std::vector<BendingSample> run(const std::function<void(const BendingSample &)> &on_sample = {});

  private:
    void          add_rollers();
    BendingSample sample() const;
    bool          failed(const BendingSample &now, double peak_stress) const;
    double        mean_height(const std::vector<std::uint32_t> &ids) const;
    double        total_pin_force() const;

    BendingParameters            parameters_;
    std::unique_ptr<dem::System> system_;
    FourPointGeometry            geometry_;
    std::vector<std::uint32_t>   midspan_ids_; ///< particles within d/2 of mid-span
    std::vector<std::uint32_t>   support_ids_; ///< particles within d/2 of a support's axis
    double                       midspan_height_0_ = 0.0; ///< their mean z at t = 0 [m]
    double                       support_height_0_ = 0.0;
  };
} // namespace floe::cases::bending
