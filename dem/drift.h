#pragma once
// The ice's drift along +x against time: at rest at t = 0, its speed rising smoothly to the
// drift speed over a start-up ramp, then constant. A sheet set moving at full speed meets the
// structure with an impact, a stress wave of about rho c v (60 kPa at 0.2 m/s in the study's
// ice, twice its bond strength) that cracks it far from the structure before any bending
// failure; a basin's carriage and a field's ice come up to speed instead. The ramp's speed
// v (1 - cos(pi t / T)) / 2 has no jump in speed or acceleration. DriftRamp applies it to a
// running system: the driven particles' drift and a current that follows the ice.
#include "dem/water/water.h"

#include <cmath>
#include <optional>
#include <string>

namespace floe::dem
{
  class System;

  struct DriftSchedule
  {
    double speed     = 0.0; ///< v, after the ramp [m/s], >= 0
    double ramp_time = 0.0; ///< T [s], >= 0; 0: the ice drifts at v from t = 0

    /// Throws InputError naming the parameter (as @p section/...) on a negative speed or ramp.
    void check(const std::string &section) const;

    /// The speed at time @p t [s]: v (1 - cos(pi t / T)) / 2 before T, v after [m/s].
    double speed_at(double t) const;
    /// The distance drifted from t = 0 to @p t, the integral of speed_at() [m].
    double drift_at(double t) const;
    /// The time at which the ice has drifted @p distance [m], >= 0; the speed must be positive [s].
    double time_to_drift(double distance) const;
  };

  /// Drives a system's ice by a drift schedule with a ramp: before each step through the ramp
  /// it gives every driven particle (prescribed or pushed) the step's mean drift speed along x,
  /// and the plates behind those driven by a plate (System::set_plate_speed()) the same, and,
  /// where the current follows the ice, sets the water's current to it. Once a step starts
  /// after the ramp it sets the full speed a last time (the first step of a run restarted after
  /// the ramp: the system was built with the current at rest) and then does nothing: the driven
  /// particles keep their speed on their own. A system taken back to a time before that step (an
  /// implicit exchange repeating its window) is driven again from there.
  class DriftRamp
  {
  public:
    /// @p water_following: the scene's water, whose current follows the drift; none: the
    /// current is the scene's own (or there is no water).
    DriftRamp(DriftSchedule schedule, std::optional<WaterParameters> water_following);

    /// Sets the speeds for the step from the system's time to the next. Call before each step.
    void drive(System &system);

  private:
    DriftSchedule                   schedule_;
    std::optional<WaterParameters>  water_following_;
    double                          full_speed_set_at_ = HUGE_VAL; ///< the step's time [s]

  };
} // namespace floe::dem
